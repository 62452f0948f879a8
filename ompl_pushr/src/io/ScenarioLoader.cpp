#include "ompl_pushr/io/ScenarioLoader.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "detail/YamlReading.h"
#include "ompl_pushr/io/InputError.h"
#include "ompl_pushr/io/InputFile.h"
#include "ompl_pushr/io/ResourceLimits.h"
#include "ompl_pushr/assignment/GridMap.h"
#include "ompl_pushr/validity/Collision2D.h"
#include "ompl_pushr/validity/Footprint.h"

namespace ompl_pushr
{
    namespace
    {
        using namespace detail;

        /** Poses exactly on the border are legal (the original's starts are); rounding must not reject them. */
        constexpr double kBoundsTolerance = 1e-9;
        /** Counts beyond this are typos, and looping up to them would be slow. */
        constexpr double kMaxCount = 1e6;
        /** Walls farther out than this are no arena of a pushing problem. */
        constexpr double kMaxArenaMargin = 10.0;
        /** Coulomb coefficients above this are not friction between a bumper, a block and a floor. */
        constexpr double kMaxFriction = 5.0;

        const std::set<std::string> kHeaderKeys = {
            "num_agent", "num_task",   "num_waypoint", "scale",     "minx",         "miny",   "maxx",
            "maxy",      "randomness", "block_size",   "obstacles", "arena_margin", "physics"};

        /** The key name if it is carK / taskK with K >= 1 written canonically, else nothing. */
        std::optional<std::size_t> numberedKey(const std::string &key, const std::string &prefix)
        {
            if (key.size() <= prefix.size() || key.size() > prefix.size() + 7 ||
                key.compare(0, prefix.size(), prefix) != 0)
                return std::nullopt;
            const std::string digits = key.substr(prefix.size());
            if (!std::all_of(digits.begin(), digits.end(), [](unsigned char c) { return std::isdigit(c) != 0; }) ||
                digits[0] == '0')
                return std::nullopt;
            return static_cast<std::size_t>(std::stoul(digits));
        }

        /** Yaw in [-pi, pi) for OMPL's SO(2) bounds; values already there stay bit-identical (the
            arithmetic of a wrap would turn 1.5708 into 1.5708000000000002). */
        double wrappedYaw(double yaw)
        {
            return yaw >= -M_PI && yaw < M_PI ? yaw : normalizeAngle(yaw);
        }

        bool pointInsideBox(const OrientedBox &box, double x, double y)
        {
            const double dx = x - box.centerX;
            const double dy = y - box.centerY;
            const double along = dx * std::cos(box.yaw) + dy * std::sin(box.yaw);
            const double across = -dx * std::sin(box.yaw) + dy * std::cos(box.yaw);
            return std::abs(along) < box.halfLength && std::abs(across) < box.halfWidth;
        }

        /** The innermost '[' or '{' that is never closed, outside quotes and comments: yaml-cpp reports
            where it noticed the missing bracket (often the end of the file), not where it was opened. */
        std::optional<std::pair<int, int>> unclosedBracket(const std::string &text)
        {
            struct Open
            {
                char bracket;
                int line;
                int column;
            };
            std::vector<Open> open;
            int line = 1;
            int column = 0;
            char quote = 0;
            bool comment = false;
            char previous = '\n';
            for (std::size_t i = 0; i < text.size(); ++i)
            {
                const char c = text[i];
                ++column;
                if (c == '\n')
                {
                    ++line;
                    column = 0;
                    comment = false;
                    previous = c;
                    continue;
                }
                if (comment)
                    continue;
                if (quote != 0)
                {
                    if (quote == '"' && c == '\\')
                    {
                        ++i;
                        ++column;
                    }
                    else if (c == quote)
                        quote = 0;
                }
                else if (c == '#' && std::isspace(static_cast<unsigned char>(previous)))
                    comment = true;
                else if (c == '"' || c == '\'')
                    quote = c;
                else if (c == '[' || c == '{')
                    open.push_back({c, line, column});
                else if ((c == ']' || c == '}') && !open.empty() && (open.back().bracket == '[') == (c == ']'))
                    open.pop_back();
                previous = c;
            }
            if (open.empty())
                return std::nullopt;
            return std::make_pair(open.back().line, open.back().column);
        }

        std::string lineOf(const std::string &text, int zeroBasedLine)
        {
            std::istringstream in(text);
            std::string line;
            for (int i = 0; i <= zeroBasedLine; ++i)
                if (!std::getline(in, line))
                    return "";
            const auto first = line.find_first_not_of(" \t\r");
            if (first == std::string::npos)
                return "";
            line = line.substr(first, line.find_last_not_of(" \t\r") - first + 1);
            return line.size() > kMaxQuotedChars ? line.substr(0, kMaxQuotedChars) + "..." : line;
        }

        /** Where a block's poses came from, for messages. */
        struct BlockOrigin
        {
            std::string startKey;
            std::string goalKey;
            YAML::Node startNode;
            YAML::Node goalNode;
        };

        class ScenarioParser
        {
        public:
            ScenarioParser(std::string source, std::vector<std::string> *warnings)
                : source_(std::move(source)), warnings_(warnings)
            {
            }

            Scenario parse(const std::string &text)
            {
                const YAML::Node root = parseYaml(text);
                try
                {
                    return read(root);
                }
                catch (const YAML::Exception &e)
                {
                    // The reads below check each node's type first; this is a net for yaml-cpp surprises.
                    fail("", std::string("cannot be read as a scenario: ") + e.what());
                }
            }

        private:
            [[noreturn]] void fail(const std::string &key, const std::string &problem,
                                   const std::string &value = "") const
            {
                throw InputError(source_, key, problem, value);
            }

            void warn(const std::string &key, const std::string &message) const
            {
                if (warnings_ != nullptr)
                    warnings_->push_back(key.empty() ? message : key + ": " + message);
            }

            YAML::Node parseYaml(const std::string &text) const
            {
                if (text.find_first_not_of(" \t\r\n") == std::string::npos)
                    fail("", "the file is empty; expected a PuSHR scenario (num_agent, scale, minx, ..., car1, ...)");
                if (text.find('\0') != std::string::npos)
                    fail("", "not a YAML text file (it contains NUL bytes)");
                try
                {
                    return YAML::Load(text);
                }
                catch (const YAML::ParserException &e)
                {
                    std::string problem = "not valid YAML: line " + std::to_string(e.mark.line + 1) + ", column " +
                                          std::to_string(e.mark.column + 1) + ": " + e.msg;
                    if (e.msg.find("flow") != std::string::npos)
                        if (const auto bracket = unclosedBracket(text))
                            problem += " (the bracket opened at line " + std::to_string(bracket->first) + ", column " +
                                       std::to_string(bracket->second) + " is never closed)";
                    fail("", problem, lineOf(text, e.mark.line));
                }
                catch (const YAML::Exception &e)
                {
                    fail("", std::string("not valid YAML: ") + e.what());
                }
            }

            Scenario read(const YAML::Node &root)
            {
                if (root.IsNull())
                    fail("",
                         "the file holds no keys; expected a PuSHR scenario (num_agent, scale, minx, ..., car1, ...)");
                if (!root.IsMap())
                    fail("",
                         "not a PuSHR scenario: expected a YAML mapping of keys (num_agent, scale, minx, ..., car1, "
                         "...)",
                         describeNode(root));
                checkUniqueKeys(root, "");

                Scenario scenario;
                readHeader(root, scenario);
                classifyKeys(root);
                const std::size_t robotCount = count(required(root, "num_agent", ""), "num_agent");
                if (robotCount == 0)
                    fail("num_agent", "must be at least 1: a scenario needs robots", "0");
                if (robotCount > limits::kMaxRobots)
                    fail("num_agent", "is more than the limit of " + std::to_string(limits::kMaxRobots) + " robots",
                         std::to_string(robotCount));
                if (robotCount > cars_.size())
                    fail("num_agent",
                         "is larger than the number of car entries given (" + std::to_string(cars_.size()) + ")",
                         std::to_string(robotCount));
                for (const auto &[index, key] : cars_)
                    if (index > robotCount)
                        warn(key, "ignored: num_agent is " + std::to_string(robotCount));
                for (std::size_t k = 1; k <= robotCount; ++k)
                    if (cars_.count(k) == 0)
                        fail("car" + std::to_string(k),
                             "missing key (num_agent is " + std::to_string(robotCount) + ")");

                const YAML::Node firstCar = root["car1"];
                if (firstCar.IsMap())
                    readPerCarWaypoints(root, robotCount, scenario);
                else if (firstCar.IsSequence())
                    readCarsAndTasks(root, robotCount, scenario);
                else
                    fail("car1", "expected {start: [x, y, yaw], waypoints: [...]} (format A) or [x, y, yaw] (format B)",
                         describeNode(firstCar));

                readObstacles(root, scenario);
                checkPlacement(scenario);
                checkGridWorkload(scenario);
                return scenario;
            }

            void checkUniqueKeys(const YAML::Node &map, const std::string &path) const
            {
                std::set<std::string> seen;
                for (const auto &item : map)
                {
                    if (!item.first.IsScalar())
                        fail(path.empty() ? "<top level>" : path, "keys must be plain names", describeNode(item.first));
                    if (!seen.insert(item.first.Scalar()).second)
                        fail(memberKey(path, item.first.Scalar()), "duplicate key (YAML would silently keep only one)");
                }
            }

            YAML::Node required(const YAML::Node &map, const std::string &key, const std::string &path) const
            {
                const YAML::Node node = map[key];
                if (!node.IsDefined())
                    fail(memberKey(path, key), "missing key");
                return node;
            }

            double number(const YAML::Node &node, const std::string &path) const
            {
                if (!node.IsDefined() || node.IsNull())
                    fail(path, "has no value; expected a number");
                if (!node.IsScalar())
                    fail(path, "expected a number", describeNode(node));
                const std::optional<double> value = parseYamlNumber(node.Scalar());
                if (!value)
                    fail(path, "expected a number", describeNode(node));
                if (!std::isfinite(*value))
                    fail(path, "must be a finite number", describeNode(node));
                return *value;
            }

            double positiveNumber(const YAML::Node &node, const std::string &path) const
            {
                const double value = number(node, path);
                if (value <= 0.0)
                    fail(path, "must be positive", describeNode(node));
                return value;
            }

            std::size_t count(const YAML::Node &node, const std::string &path) const
            {
                const double value = number(node, path);
                if (value < 0.0 || value != std::floor(value))
                    fail(path, "must be a whole number >= 0", describeNode(node));
                if (value > kMaxCount)
                    fail(path, "is implausibly large", describeNode(node));
                return static_cast<std::size_t>(value);
            }

            /** [x, y, yaw] with finite numbers; the yaw normalised for OMPL's SO(2) bounds. */
            Pose2 pose(const YAML::Node &node, const std::string &path) const
            {
                if (!node.IsSequence() || node.size() != 3)
                    fail(path, "expected a pose [x, y, yaw]", describeNode(node));
                Pose2 result{number(node[0], elementKey(path, 0)), number(node[1], elementKey(path, 1)),
                             number(node[2], elementKey(path, 2))};
                result.yaw = wrappedYaw(result.yaw);
                requireInside(result.x, result.y, node, path);
                return result;
            }

            void requireInside(double x, double y, const YAML::Node &node, const std::string &path) const
            {
                if (x < bounds_.minX - kBoundsTolerance || x > bounds_.maxX + kBoundsTolerance ||
                    y < bounds_.minY - kBoundsTolerance || y > bounds_.maxY + kBoundsTolerance)
                    fail(path,
                         "lies outside the workspace x in [" + formatNumber(bounds_.minX) + ", " +
                             formatNumber(bounds_.maxX) + "], y in [" + formatNumber(bounds_.minY) + ", " +
                             formatNumber(bounds_.maxY) + "]",
                         describeNode(node));
            }

            void readHeader(const YAML::Node &root, Scenario &scenario)
            {
                scenario.scale = positiveNumber(required(root, "scale", ""), "scale");
                bounds_.minX = number(required(root, "minx", ""), "minx");
                bounds_.minY = number(required(root, "miny", ""), "miny");
                bounds_.maxX = number(required(root, "maxx", ""), "maxx");
                bounds_.maxY = number(required(root, "maxy", ""), "maxy");
                if (bounds_.maxX <= bounds_.minX)
                    fail("maxx", "must be greater than minx = " + formatNumber(bounds_.minX) + " (inverted bounds)",
                         describeNode(root["maxx"]));
                if (bounds_.maxY <= bounds_.minY)
                    fail("maxy", "must be greater than miny = " + formatNumber(bounds_.minY) + " (inverted bounds)",
                         describeNode(root["maxy"]));
                scenario.bounds = bounds_;
                checkWorkspaceSize(root, scenario.scale);

                if (const YAML::Node randomness = root["randomness"]; randomness.IsDefined())
                {
                    if (!randomness.IsSequence() || randomness.size() != 3)
                        fail("randomness", "expected 3 numbers [dx, dy, dyaw]", describeNode(randomness));
                    double amplitudes[3];
                    for (std::size_t i = 0; i < 3; ++i)
                    {
                        amplitudes[i] = number(randomness[i], elementKey("randomness", i));
                        if (amplitudes[i] < 0.0)
                            fail(elementKey("randomness", i), "must not be negative", describeNode(randomness[i]));
                    }
                    scenario.randomness = {amplitudes[0], amplitudes[1], amplitudes[2]};
                }
                if (const YAML::Node size = root["block_size"]; size.IsDefined())
                    blockSize_ = positiveNumber(size, "block_size");
                if (const YAML::Node waypoints = root["num_waypoint"]; waypoints.IsDefined())
                    waypointCount_ = count(waypoints, "num_waypoint");
                if (const YAML::Node margin = root["arena_margin"]; margin.IsDefined())
                {
                    scenario.arenaMargin = number(margin, "arena_margin");
                    if (scenario.arenaMargin < 0.0 || scenario.arenaMargin > kMaxArenaMargin)
                        fail("arena_margin", "must lie in [0, " + formatNumber(kMaxArenaMargin) + "] m",
                             describeNode(margin));
                }
                if (const YAML::Node physics = root["physics"]; physics.IsDefined())
                    readPhysics(physics, scenario.physics.contact);
            }

            /** The optional `physics:` map: the contact model's overrides. */
            void readPhysics(const YAML::Node &physics, ContactModel &contact) const
            {
                if (!physics.IsMap())
                    fail("physics", "expected a map {bumper_friction, floor_friction, support}", describeNode(physics));
                warnUnknownMembers(physics, "physics", {"bumper_friction", "floor_friction", "support"});
                if (const YAML::Node mu = physics["bumper_friction"]; mu.IsDefined())
                {
                    contact.bumperFriction = positiveNumber(mu, "physics.bumper_friction");
                    if (contact.bumperFriction > kMaxFriction)
                        fail("physics.bumper_friction", "must be at most " + formatNumber(kMaxFriction),
                             describeNode(mu));
                }
                if (const YAML::Node mu = physics["floor_friction"]; mu.IsDefined())
                {
                    contact.floorFriction = positiveNumber(mu, "physics.floor_friction");
                    if (contact.floorFriction > kMaxFriction)
                        fail("physics.floor_friction", "must be at most " + formatNumber(kMaxFriction),
                             describeNode(mu));
                }
                if (const YAML::Node support = physics["support"]; support.IsDefined())
                {
                    const std::string name = support.IsScalar() ? support.Scalar() : std::string();
                    if (name == "uniform_disc")
                        contact.pressure = SupportPressure::UniformDisc;
                    else if (name == "uniform_square")
                        contact.pressure = SupportPressure::UniformSquare;
                    else
                        fail("physics.support", "expected uniform_disc or uniform_square", describeNode(support));
                }
            }

            /** The coordinate limit, the scale range and the size of the grid the planners build. */
            void checkWorkspaceSize(const YAML::Node &root, double scale) const
            {
                for (const char *key : {"minx", "miny", "maxx", "maxy"})
                {
                    const double value = number(root[key], key);
                    if (std::abs(value) > limits::kMaxCoordinate)
                        fail(key,
                             "lies beyond the coordinate limit of +-" + formatNumber(limits::kMaxCoordinate) + " m",
                             describeNode(root[key]));
                }
                if (scale < limits::kMinScale || scale > limits::kMaxScale)
                    fail("scale",
                         "must lie in [" + formatNumber(limits::kMinScale) + ", " + formatNumber(limits::kMaxScale) +
                             "] (grid cells per metre and CL-CBS steps per second)",
                         describeNode(root["scale"]));
                if (const std::string problem = gridLimitProblem(bounds_, 1.0 / scale, 0, 0); !problem.empty())
                    fail("scale", problem + "; use a smaller scale or workspace", describeNode(root["scale"]));
            }

            /** Sorts the top-level keys into header keys, numbered cars and tasks, and unknown keys. */
            void classifyKeys(const YAML::Node &root)
            {
                for (const auto &item : root)
                {
                    const std::string &key = item.first.Scalar();
                    if (kHeaderKeys.count(key) != 0)
                        continue;
                    if (const auto car = numberedKey(key, "car"))
                        cars_[*car] = key;
                    else if (const auto task = numberedKey(key, "task"))
                        tasks_[*task] = key;
                    else
                        warn(key, "unknown key, ignored");
                }
            }

            void warnUnknownMembers(const YAML::Node &map, const std::string &path,
                                    const std::set<std::string> &known) const
            {
                for (const auto &item : map)
                    if (known.count(item.first.Scalar()) == 0)
                        warn(memberKey(path, item.first.Scalar()), "unknown key, ignored");
            }

            void addBlock(Scenario &scenario, const YAML::Node &poses, std::size_t first, const std::string &path,
                          std::string name)
            {
                Block block;
                block.start = pose(poses[first], elementKey(path, first));
                block.goal = pose(poses[first + 1], elementKey(path, first + 1));
                block.size = blockSize_;
                block.name = std::move(name);
                scenario.blocks.push_back(block);
                origins_.push_back(
                    {elementKey(path, first), elementKey(path, first + 1), poses[first], poses[first + 1]});
            }

            void readPerCarWaypoints(const YAML::Node &root, std::size_t robotCount, Scenario &scenario)
            {
                scenario.format = ScenarioFormat::PerCarWaypoints;
                if (waypointCount_ && (*waypointCount_ == 0 || *waypointCount_ % 2 != 0))
                    fail("num_waypoint",
                         "must be a positive even number: waypoints come in [block start, block goal] pairs",
                         std::to_string(*waypointCount_));
                if (root["num_task"].IsDefined())
                    warn("num_task", "ignored: in format A the blocks are the cars' waypoints");
                for (const auto &[index, key] : tasks_)
                    warn(key, "ignored: in format A the blocks are the cars' waypoints");

                std::vector<std::vector<int>> assignment;
                for (std::size_t k = 1; k <= robotCount; ++k)
                {
                    const std::string key = "car" + std::to_string(k);
                    const YAML::Node car = root[key];
                    if (!car.IsMap())
                        fail(key, "expected {start: [x, y, yaw], waypoints: [...]} as for car1 (format A)",
                             describeNode(car));
                    checkUniqueKeys(car, key);
                    warnUnknownMembers(car, key, {"start", "waypoints"});
                    scenario.robots.push_back({key, pose(required(car, "start", key), memberKey(key, "start"))});

                    const std::string path = memberKey(key, "waypoints");
                    const YAML::Node waypoints = required(car, "waypoints", key);
                    if (!waypoints.IsSequence())
                        fail(path, "expected a list of poses [[block start], [block goal], ...]",
                             describeNode(waypoints));
                    const std::size_t poseCount = waypoints.size();
                    if (poseCount == 1)
                        fail(path, "has 1 pose; a block needs a start and a goal pose", describeNode(waypoints));
                    if (poseCount % 2 != 0)
                        fail(path,
                             "has an odd number of poses (" + std::to_string(poseCount) +
                                 "); waypoints come in [block start, block goal] pairs",
                             describeNode(waypoints));
                    if (waypointCount_ && poseCount != *waypointCount_)
                        fail(path,
                             "has " + std::to_string(poseCount) + " poses but num_waypoint is " +
                                 std::to_string(*waypointCount_),
                             describeNode(waypoints));
                    if (scenario.blocks.size() + poseCount / 2 > limits::kMaxBlocks)
                        fail(path, "brings the blocks to more than the limit of " + std::to_string(limits::kMaxBlocks),
                             std::to_string(scenario.blocks.size() + poseCount / 2) + " blocks");
                    std::vector<int> pushed;
                    for (std::size_t i = 0; i < poseCount; i += 2)
                    {
                        pushed.push_back(static_cast<int>(scenario.blocks.size()));
                        addBlock(scenario, waypoints, i, path, "block" + std::to_string(scenario.blocks.size() + 1));
                    }
                    assignment.push_back(pushed);
                }
                if (scenario.blocks.empty())
                    fail("car1.waypoints", "no car has waypoints: a scenario needs blocks", "[]");
                scenario.givenAssignment = assignment;
            }

            void readCarsAndTasks(const YAML::Node &root, std::size_t robotCount, Scenario &scenario)
            {
                scenario.format = ScenarioFormat::CarsAndTasks;
                if (waypointCount_ && *waypointCount_ != 2)
                    fail("num_waypoint", "must be 2 in format B: each task is [block start, block goal]",
                         std::to_string(*waypointCount_));
                for (std::size_t k = 1; k <= robotCount; ++k)
                {
                    const std::string key = "car" + std::to_string(k);
                    const YAML::Node car = root[key];
                    if (!car.IsSequence())
                        fail(key, "expected a pose [x, y, yaw] as for car1 (format B)", describeNode(car));
                    scenario.robots.push_back({key, pose(car, key)});
                }

                const std::size_t taskCount = count(required(root, "num_task", ""), "num_task");
                if (taskCount == 0)
                    fail("num_task", "must be at least 1: a scenario needs blocks", "0");
                if (taskCount > limits::kMaxBlocks)
                    fail("num_task", "is more than the limit of " + std::to_string(limits::kMaxBlocks) + " blocks",
                         std::to_string(taskCount));
                if (taskCount > tasks_.size())
                    fail("num_task",
                         "is larger than the number of task entries given (" + std::to_string(tasks_.size()) + ")",
                         std::to_string(taskCount));
                for (const auto &[index, key] : tasks_)
                    if (index > taskCount)
                        warn(key, "ignored: num_task is " + std::to_string(taskCount));
                for (std::size_t j = 1; j <= taskCount; ++j)
                {
                    const std::string key = "task" + std::to_string(j);
                    if (tasks_.count(j) == 0)
                        fail(key, "missing key (num_task is " + std::to_string(taskCount) + ")");
                    const YAML::Node task = root[key];
                    if (!task.IsSequence())
                        fail(key, "expected [[block start x, y, yaw], [block goal x, y, yaw]]", describeNode(task));
                    if (task.size() == 1)
                        fail(key, "has 1 pose; a task needs a block start and a goal pose", describeNode(task));
                    if (task.size() != 2)
                        fail(key,
                             "has " + std::to_string(task.size()) +
                                 " poses; a task is exactly [block start, block goal]",
                             describeNode(task));
                    addBlock(scenario, task, 0, key, key);
                }
            }

            void readObstacles(const YAML::Node &root, Scenario &scenario)
            {
                const YAML::Node obstacles = root["obstacles"];
                if (!obstacles.IsDefined() || obstacles.IsNull())
                    return;
                if (!obstacles.IsSequence())
                    fail("obstacles",
                         "expected a list of {box: [x, y, yaw, length, width]} or {circle: [x, y, radius]}",
                         describeNode(obstacles));
                for (std::size_t i = 0; i < obstacles.size(); ++i)
                {
                    const std::string path = elementKey("obstacles", i);
                    const YAML::Node entry = obstacles[i];
                    if (!entry.IsMap())
                        fail(path, "expected {box: [x, y, yaw, length, width]} or {circle: [x, y, radius]}",
                             describeNode(entry));
                    checkUniqueKeys(entry, path);
                    warnUnknownMembers(entry, path, {"box", "circle"});
                    const YAML::Node box = entry["box"];
                    const YAML::Node circle = entry["circle"];
                    if (box.IsDefined() == circle.IsDefined())
                        fail(path, "needs exactly one shape, box: [x, y, yaw, length, width] or circle: [x, y, radius]",
                             describeNode(entry));
                    if (box.IsDefined())
                    {
                        const std::string key = memberKey(path, "box");
                        if (!box.IsSequence() || box.size() != 5)
                            fail(key, "expected [x, y, yaw, length, width]", describeNode(box));
                        OrientedBox shape;
                        shape.centerX = number(box[0], elementKey(key, 0));
                        shape.centerY = number(box[1], elementKey(key, 1));
                        shape.yaw = wrappedYaw(number(box[2], elementKey(key, 2)));
                        shape.halfLength = positiveNumber(box[3], elementKey(key, 3)) / 2.0;
                        shape.halfWidth = positiveNumber(box[4], elementKey(key, 4)) / 2.0;
                        requireInside(shape.centerX, shape.centerY, box, key);
                        scenario.boxObstacles.push_back(shape);
                        obstacleKeys_.push_back(path);
                    }
                    else
                    {
                        const std::string key = memberKey(path, "circle");
                        if (!circle.IsSequence() || circle.size() != 3)
                            fail(key, "expected [x, y, radius]", describeNode(circle));
                        Circle shape{number(circle[0], elementKey(key, 0)), number(circle[1], elementKey(key, 1)),
                                     positiveNumber(circle[2], elementKey(key, 2))};
                        requireInside(shape.centerX, shape.centerY, circle, key);
                        scenario.circleObstacles.push_back(shape);
                        circleKeys_.push_back(path);
                    }
                }
            }

            void checkGridWorkload(const Scenario &scenario) const
            {
                const std::size_t pairs = scenario.robotCount() * scenario.blockCount();
                if (pairs > limits::kMaxAssignmentPairs)
                    fail("num_agent",
                         std::to_string(scenario.robotCount()) + " robots and " +
                             std::to_string(scenario.blockCount()) + " blocks make " + std::to_string(pairs) +
                             " robot-block pairs for the task assignment, more than the limit of " +
                             std::to_string(limits::kMaxAssignmentPairs),
                         std::to_string(scenario.robotCount()));
                if (const std::string problem = gridLimitProblem(scenario.bounds, 1.0 / scenario.scale,
                                                                 scenario.robotCount(), scenario.blockCount());
                    !problem.empty())
                    fail("scale", problem + "; use a smaller scale or workspace", formatNumber(scenario.scale));
            }

            /** The obstacle a point lies in, as its key, or an empty string. */
            std::string obstacleAt(const Scenario &scenario, double x, double y) const
            {
                for (std::size_t i = 0; i < scenario.boxObstacles.size(); ++i)
                    if (pointInsideBox(scenario.boxObstacles[i], x, y))
                        return obstacleKeys_[i];
                for (std::size_t i = 0; i < scenario.circleObstacles.size(); ++i)
                {
                    const Circle &c = scenario.circleObstacles[i];
                    if (std::hypot(x - c.centerX, y - c.centerY) < c.radius)
                        return circleKeys_[i];
                }
                return "";
            }

            /** Blocks may not share a place (two cubes closer than their side overlap whatever their yaws),
                nor sit in an obstacle; nor may a car start in one. */
            void checkPlacement(const Scenario &scenario) const
            {
                const auto &blocks = scenario.blocks;
                for (std::size_t j = 0; j < blocks.size(); ++j)
                    for (std::size_t i = 0; i < j; ++i)
                    {
                        const double minimum = std::max(blocks[i].size, blocks[j].size);
                        const double starts = distanceXY(blocks[i].start, blocks[j].start);
                        if (starts < minimum)
                            fail(origins_[j].startKey,
                                 "block starts " + formatNumber(starts) + " m from " + origins_[i].startKey +
                                     ", closer than the block size " + formatNumber(minimum) + " m",
                                 describeNode(origins_[j].startNode));
                        const double goals = distanceXY(blocks[i].goal, blocks[j].goal);
                        if (goals < minimum)
                            fail(origins_[j].goalKey,
                                 "block goal is " + formatNumber(goals) + " m from " + origins_[i].goalKey +
                                     ", closer than the block size " + formatNumber(minimum) + " m",
                                 describeNode(origins_[j].goalNode));
                    }
                for (std::size_t j = 0; j < blocks.size(); ++j)
                {
                    if (const std::string obstacle = obstacleAt(scenario, blocks[j].start.x, blocks[j].start.y);
                        !obstacle.empty())
                        fail(origins_[j].startKey, "block starts inside " + obstacle,
                             describeNode(origins_[j].startNode));
                    if (const std::string obstacle = obstacleAt(scenario, blocks[j].goal.x, blocks[j].goal.y);
                        !obstacle.empty())
                        fail(origins_[j].goalKey, "block goal lies inside " + obstacle,
                             describeNode(origins_[j].goalNode));
                }
                for (std::size_t j = 0; j < blocks.size(); ++j)
                    if (isAtGoal(blocks[j]))
                        warn(origins_[j].startKey, "the block starts on its goal (within " +
                                                       formatNumber(kBlockGoalTolerance) +
                                                       " m): it counts as delivered and no robot pushes it");
                checkCarStarts(scenario);
            }

            /** No car may start overlapping an obstacle, another car or a block (its planning footprint:
                the body with the padding the planners keep). */
            void checkCarStarts(const Scenario &scenario) const
            {
                const Footprint car = Footprint::planning(scenario.physics.car);
                const auto &robots = scenario.robots;
                for (std::size_t k = 0; k < robots.size(); ++k)
                {
                    const Pose2 &start = robots[k].start;
                    if (const std::string obstacle = obstacleOverlapping(scenario, car.at(start)); !obstacle.empty())
                        fail(robots[k].name, "the car's footprint at its start overlaps " + obstacle,
                             describePose(start));
                    for (std::size_t i = 0; i < k; ++i)
                        if (footprintsOverlap(car, robots[i].start, car, start))
                            fail(robots[k].name,
                                 "the car's footprint at its start overlaps " + robots[i].name + "'s (" +
                                     formatNumber(car.length()) + " x " + formatNumber(2.0 * car.halfWidth) + " m)",
                                 describePose(start));
                    for (std::size_t j = 0; j < scenario.blocks.size(); ++j)
                        if (overlaps(car.at(start), OrientedBox::square(scenario.blocks[j].start, scenario.blocks[j].size)))
                            fail(robots[k].name, "the car starts on the block of " + origins_[j].startKey,
                                 describePose(start));
                }
            }

            static std::string describePose(const Pose2 &pose)
            {
                return "[" + formatNumber(pose.x) + ", " + formatNumber(pose.y) + ", " + formatNumber(pose.yaw) + "]";
            }

            /** The first obstacle a box overlaps, as its key, or an empty string. */
            std::string obstacleOverlapping(const Scenario &scenario, const OrientedBox &box) const
            {
                for (std::size_t i = 0; i < scenario.boxObstacles.size(); ++i)
                    if (overlaps(box, scenario.boxObstacles[i]))
                        return obstacleKeys_[i];
                for (std::size_t i = 0; i < scenario.circleObstacles.size(); ++i)
                    if (overlaps(box, scenario.circleObstacles[i]))
                        return circleKeys_[i];
                return "";
            }

            std::string source_;
            std::vector<std::string> *warnings_;
            WorkspaceBounds bounds_;
            double blockSize_{0.1};
            std::optional<std::size_t> waypointCount_;
            std::map<std::size_t, std::string> cars_;
            std::map<std::size_t, std::string> tasks_;
            std::vector<BlockOrigin> origins_;
            std::vector<std::string> obstacleKeys_;
            std::vector<std::string> circleKeys_;
        };
    }  // namespace

    Scenario parseScenario(const std::string &yamlText, const std::string &sourceName,
                           std::vector<std::string> *warnings)
    {
        std::vector<std::string> collected;
        Scenario scenario = ScenarioParser(sourceName, &collected).parse(yamlText);
        scenario.name = std::filesystem::path(sourceName).stem().string();
        scenario.sourcePath = sourceName;
        if (warnings != nullptr)
            warnings->insert(warnings->end(), collected.begin(), collected.end());
        return scenario;
    }

    std::string gridLimitProblem(const WorkspaceBounds &bounds, double cellSize, std::size_t robots, std::size_t blocks)
    {
        const double cells = GridMap::coveringCellCount(bounds, cellSize);
        const std::string grid = "makes a grid of " + detail::formatNumber(cells) + " cells of " +
                                 detail::formatNumber(cellSize) + " m over the " +
                                 detail::formatNumber(bounds.width()) + " x " + detail::formatNumber(bounds.height()) +
                                 " m workspace";
        if (!(cells <= static_cast<double>(limits::kMaxGridCells)))
            return grid + ", more than the limit of " + std::to_string(limits::kMaxGridCells);
        // ECBS-TA keeps a distance table of the whole grid per task cell, CL-CBS a heuristic grid per robot.
        const double tables = static_cast<double>(robots + 2 * blocks);
        if (cells * tables > static_cast<double>(limits::kMaxGridWorkload))
            return grid + "; for " + std::to_string(robots) + " robots and " + std::to_string(blocks) +
                   " blocks the planners would keep " + detail::formatNumber(cells * tables) +
                   " cells of tables, more than the limit of " + std::to_string(limits::kMaxGridWorkload);
        return "";
    }

    Scenario loadScenario(const std::string &path, std::vector<std::string> *warnings)
    {
        return parseScenario(readInputFile(path, "a scenario file"), path, warnings);
    }
}  // namespace ompl_pushr
