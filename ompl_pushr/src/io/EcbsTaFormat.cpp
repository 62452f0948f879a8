#include "ompl_pushr/io/EcbsTaFormat.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "detail/YamlReading.h"
#include "ompl_pushr/io/AtomicFileWriter.h"
#include "ompl_pushr/io/InputError.h"
#include "ompl_pushr/io/InputFile.h"
#include "ompl_pushr/io/ResourceLimits.h"

namespace ompl_pushr
{
    namespace
    {
        /** Larger sides than this are typos; the area is limited by limits::kMaxGridCells. */
        constexpr int kMaxDimension = 1 << 12;

        class Reader
        {
        public:
            explicit Reader(std::string file) : file_(std::move(file)) {}

            [[noreturn]] void error(const std::string &key, const std::string &problem, const YAML::Node &node) const
            {
                throw InputError(file_, key, problem, describe(node));
            }

            [[noreturn]] void error(const std::string &key, const std::string &problem, const std::string &value) const
            {
                throw InputError(file_, key, problem, value);
            }

            [[noreturn]] void error(const std::string &key, const std::string &problem) const
            {
                throw InputError(file_, key, problem);
            }

            static std::string describe(const YAML::Node &node)
            {
                if (!node.IsDefined() || node.IsNull())
                    return "null";
                if (node.IsScalar())
                    return node.Scalar().substr(0, 60);
                return node.IsMap() ? "a mapping" : "a list of " + std::to_string(node.size());
            }

            const YAML::Node &requireMap(const YAML::Node &node, const std::string &key) const
            {
                if (!node.IsMap())
                    error(key, "must be a mapping", node);
                return node;
            }

            void rejectUnknownKeys(const YAML::Node &map, const std::string &prefix,
                                   const std::set<std::string> &known) const
            {
                for (const auto &item : map)
                {
                    const std::string key = item.first.IsScalar() ? item.first.Scalar() : "?";
                    if (!known.count(key))
                        error(detail::memberKey(prefix, key), "unknown key");
                }
            }

            YAML::Node require(const YAML::Node &map, const std::string &name, const std::string &prefix) const
            {
                const YAML::Node value = map[name];
                if (!value.IsDefined())
                    error(detail::memberKey(prefix, name), "missing");
                return value;
            }

            int integer(const YAML::Node &node, const std::string &key) const
            {
                if (!node.IsScalar())
                    error(key, "must be an integer", node);
                double value = 0.0;
                try
                {
                    value = node.as<double>();
                }
                catch (const YAML::Exception &)
                {
                    error(key, "must be an integer", node);
                }
                if (!std::isfinite(value) || value != std::floor(value) || std::abs(value) > 1e9)
                    error(key, "must be an integer", node);
                return static_cast<int>(value);
            }

            GridCell cell(const YAML::Node &node, const std::string &key) const
            {
                if (!node.IsSequence() || node.size() != 2)
                    error(key, "must be a cell [x, y]", node);
                return {integer(node[0], key + "[0]"), integer(node[1], key + "[1]")};
            }

            void requireInside(const GridCell &cell, int width, int height, const std::string &key) const
            {
                if (cell.x < 0 || cell.y < 0 || cell.x >= width || cell.y >= height)
                    error(key, "lies outside the " + std::to_string(width) + " x " + std::to_string(height) + " map",
                          toString(cell));
            }

            const std::string &file() const { return file_; }

        private:
            std::string file_;
        };

        /** ECBS-TA keeps a distance table of the whole map per goal and a cost per agent and goal. */
        void checkWorkload(const EcbsTaInstance &instance, const Reader &reader)
        {
            const std::size_t goals = instance.goals().size();
            if (goals > limits::kMaxBlocks)
                reader.error("agents", "name more than the limit of " + std::to_string(limits::kMaxBlocks) + " goals",
                             std::to_string(goals) + " goals");
            std::size_t pairs = 0;
            for (const EcbsTaAgent &agent : instance.agents)
                pairs += agent.potentialGoals.size();
            if (pairs > limits::kMaxAssignmentPairs)
                reader.error("agents",
                             "offer " + std::to_string(pairs) +
                                 " agent-goal pairs to the assignment, more than the limit of " +
                                 std::to_string(limits::kMaxAssignmentPairs),
                             std::to_string(pairs) + " pairs");
            const std::size_t cells = static_cast<std::size_t>(instance.width) * instance.height;
            if (cells * goals > limits::kMaxGridWorkload)
                reader.error("agents",
                             std::to_string(goals) + " goals on a map of " + std::to_string(cells) +
                                 " cells need more than the limit of " + std::to_string(limits::kMaxGridWorkload) +
                                 " cells of distance tables",
                             std::to_string(goals) + " goals");
        }

        std::string stemOf(const std::string &path)
        {
            return std::filesystem::path(path).stem().string();
        }
    }  // namespace

    std::vector<GridCell> EcbsTaInstance::goals() const
    {
        std::vector<GridCell> goals;
        std::set<GridCell> seen;
        for (const auto &agent : agents)
            for (const auto &goal : agent.potentialGoals)
                if (seen.insert(goal).second)
                    goals.push_back(goal);
        return goals;
    }

    TaskAssignmentProblem EcbsTaInstance::toProblem(bool goalWaitsFree) const
    {
        auto grid = std::make_shared<GridMap>(width, height);
        for (const auto &obstacle : obstacles)
            grid->setBlocked(obstacle);
        TaskAssignmentProblem problem;
        problem.grid = grid;
        const std::vector<GridCell> goalList = goals();
        std::map<GridCell, std::size_t> taskOfGoal;
        for (std::size_t j = 0; j < goalList.size(); ++j)
        {
            taskOfGoal[goalList[j]] = j;
            problem.tasks.push_back({goalList[j]});
        }
        bool everyoneEverything = true;
        problem.eligible.assign(agents.size(), std::vector<bool>(goalList.size(), false));
        for (std::size_t i = 0; i < agents.size(); ++i)
        {
            problem.starts.push_back(agents[i].start);
            for (const auto &goal : agents[i].potentialGoals)
                problem.eligible[i][taskOfGoal[goal]] = true;
            everyoneEverything = everyoneEverything && std::all_of(problem.eligible[i].begin(),
                                                                   problem.eligible[i].end(), [](bool b) { return b; });
        }
        if (everyoneEverything)
            problem.eligible.clear();
        problem.pickupBlocksCell = false;  // goals, not blocks
        problem.goalWaitsFree = goalWaitsFree;
        return problem;
    }

    EcbsTaInstance parseEcbsTaInstance(const std::string &yamlText, const std::string &sourceName)
    {
        const Reader reader(sourceName);
        YAML::Node root;
        try
        {
            root = YAML::Load(yamlText);
        }
        catch (const YAML::Exception &e)
        {
            reader.error("", "invalid YAML at line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
        }
        if (!root.IsMap())
            reader.error("", "an ECBS-TA instance must be a mapping with `map` and `agents`", root);
        reader.rejectUnknownKeys(root, "", {"map", "agents"});

        EcbsTaInstance instance;
        instance.sourcePath = sourceName;
        instance.name = stemOf(sourceName);

        const YAML::Node map = reader.requireMap(reader.require(root, "map", ""), "map");
        reader.rejectUnknownKeys(map, "map", {"dimensions", "obstacles"});
        const YAML::Node dimensions = reader.require(map, "dimensions", "map");
        if (!dimensions.IsSequence() || dimensions.size() != 2)
            reader.error("map.dimensions", "must be [width, height]", dimensions);
        instance.width = reader.integer(dimensions[0], "map.dimensions[0]");
        instance.height = reader.integer(dimensions[1], "map.dimensions[1]");
        if (instance.width < 1 || instance.height < 1 || instance.width > kMaxDimension ||
            instance.height > kMaxDimension)
            reader.error("map.dimensions", "must be between 1 and " + std::to_string(kMaxDimension), dimensions);
        if (static_cast<std::size_t>(instance.width) * static_cast<std::size_t>(instance.height) >
            limits::kMaxGridCells)
            reader.error("map.dimensions",
                         "make " + std::to_string(static_cast<std::size_t>(instance.width) * instance.height) +
                             " cells, more than the limit of " + std::to_string(limits::kMaxGridCells),
                         dimensions);
        const YAML::Node obstacles = map["obstacles"];
        if (obstacles.IsDefined() && !obstacles.IsNull())
        {
            if (!obstacles.IsSequence())
                reader.error("map.obstacles", "must be a list of cells", obstacles);
            for (std::size_t k = 0; k < obstacles.size(); ++k)
            {
                const std::string key = "map.obstacles[" + std::to_string(k) + "]";
                const GridCell cell = reader.cell(obstacles[k], key);
                reader.requireInside(cell, instance.width, instance.height, key);
                instance.obstacles.push_back(cell);
            }
        }

        const YAML::Node agents = reader.require(root, "agents", "");
        if (!agents.IsSequence() || agents.size() == 0)
            reader.error("agents", "must be a non-empty list", agents);
        if (agents.size() > limits::kMaxRobots)
            reader.error("agents", "more than the limit of " + std::to_string(limits::kMaxRobots) + " agents",
                         std::to_string(agents.size()) + " agents");
        std::map<GridCell, std::size_t> agentAtStart;
        for (std::size_t i = 0; i < agents.size(); ++i)
        {
            const std::string prefix = "agents[" + std::to_string(i) + "]";
            const YAML::Node node = reader.requireMap(agents[i], prefix);
            reader.rejectUnknownKeys(node, prefix, {"name", "start", "potentialGoals", "goal"});
            EcbsTaAgent agent;
            const YAML::Node name = node["name"];
            agent.name = name.IsDefined() && name.IsScalar() ? name.Scalar() : "agent" + std::to_string(i);
            agent.start = reader.cell(reader.require(node, "start", prefix), prefix + ".start");
            reader.requireInside(agent.start, instance.width, instance.height, prefix + ".start");
            const auto [other, fresh] = agentAtStart.emplace(agent.start, i);
            if (!fresh)
                reader.error(prefix + ".start", "is also the start of agents[" + std::to_string(other->second) + "]",
                             toString(agent.start));

            const YAML::Node potentialGoals = node["potentialGoals"];
            const YAML::Node goal = node["goal"];
            if (potentialGoals.IsDefined() == goal.IsDefined())
                reader.error(prefix, "needs exactly one of `potentialGoals` and `goal`");
            if (goal.IsDefined())
            {
                agent.potentialGoals.push_back(reader.cell(goal, prefix + ".goal"));
                reader.requireInside(agent.potentialGoals.back(), instance.width, instance.height, prefix + ".goal");
            }
            else
            {
                if (!potentialGoals.IsSequence() || potentialGoals.size() == 0)
                    reader.error(prefix + ".potentialGoals", "must be a non-empty list of cells", potentialGoals);
                std::set<GridCell> seen;
                for (std::size_t k = 0; k < potentialGoals.size(); ++k)
                {
                    const std::string key = prefix + ".potentialGoals[" + std::to_string(k) + "]";
                    const GridCell cell = reader.cell(potentialGoals[k], key);
                    reader.requireInside(cell, instance.width, instance.height, key);
                    if (seen.insert(cell).second)
                        agent.potentialGoals.push_back(cell);
                }
            }
            instance.agents.push_back(std::move(agent));
        }
        checkWorkload(instance, reader);
        return instance;
    }

    EcbsTaInstance loadEcbsTaInstance(const std::string &path)
    {
        return parseEcbsTaInstance(readInputFile(path, "an ECBS-TA instance"), path);
    }

    bool looksLikeEcbsTaInstance(const std::string &yamlText)
    {
        try
        {
            const YAML::Node root = YAML::Load(yamlText);
            return root.IsMap() && root["map"].IsDefined() && root["agents"].IsDefined();
        }
        catch (const YAML::Exception &)
        {
            return false;
        }
    }

    std::string formatEcbsTaOutput(const TaskAssignmentSolution &solution)
    {
        std::ostringstream out;
        out << "statistics:\n"
            << "  cost: " << solution.cost << "\n"
            << "  makespan: " << solution.makespan() << "\n"
            << "  runtime: " << solution.runtime << "\n"
            << "  highLevelExpanded: " << solution.highLevelExpansions << "\n"
            << "  lowLevelExpanded: " << solution.lowLevelExpansions << "\n"
            << "  numTaskAssignments: " << solution.assignmentsOpened << "\n"
            << "schedule:\n";
        for (std::size_t i = 0; i < solution.paths.size(); ++i)
        {
            out << "  agent" << i << ":\n";
            for (std::size_t t = 0; t < solution.paths[i].size(); ++t)
                out << "    - x: " << solution.paths[i][t].x << "\n"
                    << "      y: " << solution.paths[i][t].y << "\n"
                    << "      t: " << t << "\n";
        }
        return out.str();
    }

    void writeEcbsTaOutput(const std::string &path, const TaskAssignmentSolution &solution)
    {
        writeFileAtomically(path, formatEcbsTaOutput(solution));
    }
}  // namespace ompl_pushr
