#include "ompl_pushr/io/ClcbsInstanceFormat.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <set>

#include <yaml-cpp/yaml.h>

#include "detail/YamlReading.h"
#include "ompl_pushr/io/AtomicFileWriter.h"
#include "ompl_pushr/io/InputError.h"
#include "ompl_pushr/io/InputFile.h"
#include "ompl_pushr/io/ResourceLimits.h"

namespace ompl_pushr
{
    RobotModel ClcbsOriginalCar::robotModel()
    {
        RobotModel model;
        model.wheelbase = kWheelbase;
        model.maxSteering = steeringForRadius(kWheelbase, kTurningRadius);
        model.allowReverse = true;
        model.footprint = {kFront, kBack, 0.5 * kWidth};
        return model;
    }

    namespace
    {
        using namespace detail;

        constexpr double kBoundsTolerance = 1e-9;

        /** The yaw of the format in our counter-clockwise convention, and back (an involution). */
        double ourYaw(double yaw, ClcbsFormat format)
        {
            return normalizeAngle(format == ClcbsFormat::Clcbs ? -yaw : yaw);
        }

        class InstanceReader
        {
        public:
            InstanceReader(std::string path, ClcbsFormat format) : path_(std::move(path)), format_(format) {}

            ClcbsInstance read()
            {
                const YAML::Node root = load();
                if (!root.IsMap())
                    fail("", "expected a mapping with 'map' and 'agents'", describeNode(root));
                requireOnlyKeys(root, "", {"map", "agents"});

                ClcbsInstance instance;
                instance.path = path_;
                readMap(require(root, "map", ""), instance);
                instance.format = format_;
                readAgents(require(root, "agents", ""), instance);

                MultiRobotProblem &problem = instance.problem;
                problem.speed = ClcbsOriginalCar::kStepLength / ClcbsOriginalCar::kStepDuration;
                problem.stepDuration = ClcbsOriginalCar::kStepDuration;
                problem.robots.assign(problem.starts.size(), ClcbsOriginalCar::robotModel());

                instance.parameters = CLCBSParameters::originalBenchmark();
                return instance;
            }

        private:
            [[noreturn]] void fail(const std::string &key, const std::string &problem,
                                   const std::string &value = "") const
            {
                throw InputError(path_, key, problem, value);
            }

            YAML::Node load() const
            {
                const std::string text = readInputFile(path_, "a CL-CBS instance");
                try
                {
                    return YAML::Load(text);
                }
                catch (const YAML::Exception &e)
                {
                    fail("", "malformed YAML at line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
                }
            }

            YAML::Node require(const YAML::Node &parent, const std::string &name, const std::string &parentKey) const
            {
                const YAML::Node child = parent[name];
                if (!child.IsDefined())
                    fail(memberKey(parentKey, name), "missing");
                return child;
            }

            void requireOnlyKeys(const YAML::Node &node, const std::string &key,
                                 const std::set<std::string> &allowed) const
            {
                for (const auto &item : node)
                {
                    const std::string name = item.first.IsScalar() ? item.first.Scalar() : describeNode(item.first);
                    if (allowed.count(name) == 0)
                    {
                        std::string expected;
                        for (const auto &candidate : allowed)
                            expected += (expected.empty() ? "" : ", ") + candidate;
                        fail(memberKey(key, name), "unknown key (expected " + expected + ")");
                    }
                }
            }

            double number(const YAML::Node &node, const std::string &key) const
            {
                if (!node.IsScalar())
                    fail(key, "expected a number", describeNode(node));
                const std::string &text = node.Scalar();
                errno = 0;
                char *end = nullptr;
                const double value = std::strtod(text.c_str(), &end);
                if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE)
                    fail(key, "expected a number", describeNode(node));
                if (!std::isfinite(value))
                    fail(key, "expected a finite number", describeNode(node));
                return value;
            }

            std::vector<double> numbers(const YAML::Node &node, const std::string &key, std::size_t count) const
            {
                if (!node.IsSequence() || node.size() != count)
                    fail(key, "expected a list of " + std::to_string(count) + " numbers", describeNode(node));
                std::vector<double> values;
                for (std::size_t i = 0; i < count; ++i)
                    values.push_back(number(node[i], elementKey(key, i)));
                return values;
            }

            void readMap(const YAML::Node &map, ClcbsInstance &instance)
            {
                if (!map.IsMap())
                    fail("map", "expected a mapping with 'dimensions' and 'obstacles'", describeNode(map));
                requireOnlyKeys(map, "map", {"dimensions", "obstacles"});
                const std::vector<double> dimensions = numbers(require(map, "dimensions", "map"), "map.dimensions", 2);
                for (std::size_t i = 0; i < 2; ++i)
                {
                    if (!(dimensions[i] > 0.0))
                        fail(elementKey("map.dimensions", i), "must be positive", formatNumber(dimensions[i]));
                    if (dimensions[i] > limits::kMaxCoordinate)
                        fail(elementKey("map.dimensions", i),
                             "is beyond the coordinate limit of " + formatNumber(limits::kMaxCoordinate) + " m",
                             formatNumber(dimensions[i]));
                }
                instance.width = dimensions[0];
                instance.height = dimensions[1];

                Environment &environment = instance.problem.environment;
                environment.bounds = {0.0, 0.0, instance.width, instance.height};
                environment.boundsPolicy = BoundsPolicy::ReferencePointOnly;
                environment.boundsMargin = 0.0;

                const YAML::Node obstacles = map["obstacles"];
                const bool listed = obstacles.IsDefined() && !obstacles.IsNull();
                if (listed && !obstacles.IsSequence())
                    fail("map.obstacles", "expected a list of [x, y] or [x, y, r] obstacles", describeNode(obstacles));
                const std::size_t count = listed ? obstacles.size() : 0;
                if (format_ == ClcbsFormat::Auto)
                    format_ = count > 0 && obstacles[0].IsSequence() && obstacles[0].size() == 2 ? ClcbsFormat::Clcbs
                                                                                                 : ClcbsFormat::Csdo;
                const std::size_t arity = format_ == ClcbsFormat::Clcbs ? 2 : 3;
                for (std::size_t i = 0; i < count; ++i)
                {
                    const std::string key = elementKey("map.obstacles", i);
                    const std::vector<double> values = numbers(obstacles[i], key, arity);
                    // The generators pad empty maps with [-1, -1]; the original inserts it as an
                    // obstacle that lies outside the map and never matters.
                    if (values[0] == -1.0 && values[1] == -1.0)
                        continue;
                    const double radius = arity == 3 ? values[2] : ClcbsOriginalCar::kObstacleRadius;
                    if (!(radius > 0.0))
                        fail(elementKey(key, 2), "the radius must be positive", formatNumber(radius));
                    environment.circleObstacles.push_back({values[0], values[1], radius});
                }
            }

            /** CL-CBS keeps a 2-D heuristic grid of the map, one cell per step length, per agent. */
            void checkWorkload(const ClcbsInstance &instance, std::size_t agents) const
            {
                const double cells = std::ceil(instance.width / ClcbsOriginalCar::kStepLength) *
                                     std::ceil(instance.height / ClcbsOriginalCar::kStepLength);
                if (cells * static_cast<double>(agents) > static_cast<double>(limits::kMaxGridWorkload))
                    fail("agents",
                         "with a map of " + formatNumber(cells) + " cells of " +
                             formatNumber(ClcbsOriginalCar::kStepLength) + " m, " + std::to_string(agents) +
                             " agents need more than the limit of " + std::to_string(limits::kMaxGridWorkload) +
                             " heuristic cells",
                         std::to_string(agents) + " agents");
            }

            Pose2 pose(const YAML::Node &node, const std::string &key, const ClcbsInstance &instance) const
            {
                const std::vector<double> values = numbers(node, key, 3);
                if (values[0] < -kBoundsTolerance || values[0] > instance.width + kBoundsTolerance)
                    fail(elementKey(key, 0), "x outside the map [0, " + formatNumber(instance.width) + "]",
                         formatNumber(values[0]));
                if (values[1] < -kBoundsTolerance || values[1] > instance.height + kBoundsTolerance)
                    fail(elementKey(key, 1), "y outside the map [0, " + formatNumber(instance.height) + "]",
                         formatNumber(values[1]));
                return {values[0], values[1], ourYaw(values[2], format_)};
            }

            void readAgents(const YAML::Node &agents, ClcbsInstance &instance) const
            {
                if (!agents.IsSequence())
                    fail("agents", "expected a list of {name, start, goal}", describeNode(agents));
                if (agents.size() == 0)
                    fail("agents", "no agents");
                if (agents.size() > limits::kMaxRobots)
                    fail("agents", "more than the limit of " + std::to_string(limits::kMaxRobots) + " agents",
                         std::to_string(agents.size()) + " agents");
                checkWorkload(instance, agents.size());
                std::set<std::string> names;
                for (std::size_t i = 0; i < agents.size(); ++i)
                {
                    const YAML::Node agent = agents[i];
                    const std::string key = elementKey("agents", i);
                    if (!agent.IsMap())
                        fail(key, "expected a mapping {name, start, goal}", describeNode(agent));
                    requireOnlyKeys(agent, key, {"name", "start", "goal"});
                    std::string name = "agent" + std::to_string(i);
                    if (agent["name"].IsDefined())
                    {
                        if (!agent["name"].IsScalar() || agent["name"].Scalar().empty())
                            fail(memberKey(key, "name"), "expected a name", describeNode(agent["name"]));
                        name = agent["name"].Scalar();
                    }
                    if (!names.insert(name).second)
                        fail(memberKey(key, "name"), "duplicate agent name", name);
                    instance.agentNames.push_back(name);
                    instance.problem.starts.push_back(
                        pose(require(agent, "start", key), memberKey(key, "start"), instance));
                    instance.problem.goals.push_back(
                        pose(require(agent, "goal", key), memberKey(key, "goal"), instance));
                }
            }

            std::string path_;
            ClcbsFormat format_;
        };

        /** The index of the first point from which the trajectory stands still to its end. */
        std::size_t arrivalIndex(const Trajectory &trajectory)
        {
            if (trajectory.empty())
                return 0;
            const Pose2 &last = trajectory.back().pose;
            std::size_t index = trajectory.size() - 1;
            while (index > 0)
            {
                const Pose2 &previous = trajectory[index - 1].pose;
                if (distanceXY(previous, last) > 1e-9 || std::abs(angleDifference(previous.yaw, last.yaw)) > 1e-9)
                    break;
                --index;
            }
            return index;
        }
    }  // namespace

    const char *toString(ClcbsFormat format)
    {
        switch (format)
        {
            case ClcbsFormat::Clcbs:
                return "clcbs";
            case ClcbsFormat::Csdo:
                return "csdo";
            default:
                return "auto";
        }
    }

    std::optional<ClcbsFormat> parseClcbsFormat(const std::string &name)
    {
        for (const ClcbsFormat format : {ClcbsFormat::Auto, ClcbsFormat::Clcbs, ClcbsFormat::Csdo})
            if (name == toString(format))
                return format;
        return std::nullopt;
    }

    ClcbsInstance readClcbsInstance(const std::string &path, ClcbsFormat format)
    {
        return InstanceReader(path, format).read();
    }

    std::vector<double> arrivalTimes(const std::vector<Trajectory> &trajectories)
    {
        std::vector<double> arrivals;
        arrivals.reserve(trajectories.size());
        for (const Trajectory &trajectory : trajectories)
            arrivals.push_back(trajectory.empty() ? 0.0 : trajectory[arrivalIndex(trajectory)].time);
        return arrivals;
    }

    ClcbsStatistics clcbsStatistics(const ClcbsInstance &instance, const MultiRobotSolution &solution)
    {
        ClcbsStatistics statistics;
        statistics.cost = solution.cost;
        statistics.runtime = solution.runtime;
        // The original counts every step (wait or move) as one step length.
        const double stepLengthPerSecond = instance.problem.speed;
        for (const double arrival : arrivalTimes(solution.trajectories))
        {
            statistics.makespan = std::max(statistics.makespan, arrival * stepLengthPerSecond);
            statistics.flowtime += arrival * stepLengthPerSecond;
        }
        return statistics;
    }

    void writeClcbsSolution(const std::string &path, const ClcbsInstance &instance, const MultiRobotSolution &solution)
    {
        if (solution.trajectories.size() != instance.agentNames.size())
            throw std::runtime_error(path + ": the solution has " + std::to_string(solution.trajectories.size()) +
                                     " trajectories for " + std::to_string(instance.agentNames.size()) + " agents");
        const ClcbsStatistics statistics = clcbsStatistics(instance, solution);
        YAML::Emitter out;
        out.SetDoublePrecision(12);
        out << YAML::BeginMap;
        out << YAML::Key << "statistics" << YAML::Value << YAML::BeginMap;
        out << YAML::Key << "cost" << YAML::Value << statistics.cost;
        out << YAML::Key << "makespan" << YAML::Value << statistics.makespan;
        out << YAML::Key << "flowtime" << YAML::Value << statistics.flowtime;
        out << YAML::Key << "runtime" << YAML::Value << statistics.runtime;
        out << YAML::EndMap;
        out << YAML::Key << "schedule" << YAML::Value << YAML::BeginMap;
        const double stepDuration = instance.problem.stepDuration;
        for (std::size_t agent = 0; agent < solution.trajectories.size(); ++agent)
        {
            const Trajectory &trajectory = solution.trajectories[agent];
            out << YAML::Key << instance.agentNames[agent] << YAML::Value << YAML::BeginSeq;
            const std::size_t end = trajectory.empty() ? 0 : arrivalIndex(trajectory) + 1;
            for (std::size_t i = 0; i < end; ++i)
            {
                const TrajectoryPoint &point = trajectory[i];
                out << YAML::BeginMap;
                out << YAML::Key << "x" << YAML::Value << point.pose.x;
                out << YAML::Key << "y" << YAML::Value << point.pose.y;
                out << YAML::Key << "yaw" << YAML::Value << ourYaw(point.pose.yaw, instance.format);
                const double steps = point.time / stepDuration;
                out << YAML::Key << "t" << YAML::Value;
                if (std::abs(steps - std::round(steps)) < 1e-6)
                    out << static_cast<long long>(std::llround(steps));
                else
                    out << steps;
                out << YAML::EndMap;
            }
            out << YAML::EndSeq;
        }
        out << YAML::EndMap;
        out << YAML::EndMap;
        if (!out.good())
            throw std::runtime_error(path + ": cannot format the solution: " + out.GetLastError());
        AtomicFileWriter writer(path);
        writer.stream() << out.c_str() << "\n";
        writer.commit();
    }
}  // namespace ompl_pushr
