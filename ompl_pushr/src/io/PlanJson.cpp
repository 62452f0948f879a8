#include "ompl_pushr/io/PlanJson.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "ompl_pushr/io/AtomicFileWriter.h"
#include "ompl_pushr/io/InputError.h"
#include "ompl_pushr/io/InputFile.h"

namespace ompl_pushr
{
    namespace
    {
        using nlohmann::json;

        json finiteOrNull(double value)
        {
            return std::isfinite(value) ? json(value) : json(nullptr);
        }

        json poseJson(const Pose2 &pose)
        {
            return {{"x", pose.x}, {"y", pose.y}, {"yaw", pose.yaw}};
        }

        json boxJson(const OrientedBox &box)
        {
            return {{"x", box.centerX},
                    {"y", box.centerY},
                    {"yaw", box.yaw},
                    {"half_length", box.halfLength},
                    {"half_width", box.halfWidth}};
        }

        const char *boundsPolicyName(BoundsPolicy policy)
        {
            return policy == BoundsPolicy::FootprintInside ? "footprint-inside" : "reference-point-only";
        }

        /** Reads JSON with the key path of every value, so that errors point at the culprit. */
        class Reader
        {
        public:
            explicit Reader(std::string source) : source_(std::move(source)) {}

            [[noreturn]] void fail(const std::string &path, const std::string &problem, const json &value) const
            {
                std::string shown = value.is_null() ? std::string() : value.dump();
                if (shown.size() > 40)
                    shown = shown.substr(0, 37) + "...";
                throw InputError(source_, path, problem, shown);
            }

            const json &field(const json &object, const std::string &key, const std::string &path) const
            {
                if (!object.is_object())
                    fail(path, "must be an object", object);
                const auto found = object.find(key);
                if (found == object.end())
                    throw InputError(source_, join(path, key), "is missing");
                return *found;
            }

            double number(const json &object, const std::string &key, const std::string &path,
                          bool nullIsInfinity = false) const
            {
                const json &value = field(object, key, path);
                if (nullIsInfinity && value.is_null())
                    return std::numeric_limits<double>::infinity();
                if (!value.is_number())
                    fail(join(path, key), "must be a number", value);
                const double result = value.get<double>();
                if (!std::isfinite(result))
                    fail(join(path, key), "must be finite", value);
                return result;
            }

            std::string string(const json &object, const std::string &key, const std::string &path) const
            {
                const json &value = field(object, key, path);
                if (!value.is_string())
                    fail(join(path, key), "must be a string", value);
                return value.get<std::string>();
            }

            bool boolean(const json &object, const std::string &key, const std::string &path) const
            {
                const json &value = field(object, key, path);
                if (!value.is_boolean())
                    fail(join(path, key), "must be true or false", value);
                return value.get<bool>();
            }

            const json &array(const json &object, const std::string &key, const std::string &path) const
            {
                const json &value = field(object, key, path);
                if (!value.is_array())
                    fail(join(path, key), "must be a list", value);
                return value;
            }

            Pose2 pose(const json &value, const std::string &path) const
            {
                return {number(value, "x", path), number(value, "y", path), number(value, "yaw", path)};
            }

            std::vector<int> integers(const json &value, const std::string &path) const
            {
                if (!value.is_array())
                    fail(path, "must be a list", value);
                std::vector<int> result;
                for (std::size_t k = 0; k < value.size(); ++k)
                {
                    if (!value[k].is_number_integer())
                        fail(index(path, k), "must be an integer", value[k]);
                    result.push_back(value[k].get<int>());
                }
                return result;
            }

            template <typename Enum, std::size_t N>
            Enum choice(const json &object, const std::string &key, const std::string &path,
                        const std::pair<const char *, Enum> (&options)[N]) const
            {
                const std::string text = string(object, key, path);
                for (const auto &option : options)
                    if (text == option.first)
                        return option.second;
                std::string expected;
                for (const auto &option : options)
                    expected += std::string(expected.empty() ? "" : ", ") + option.first;
                fail(join(path, key), "must be one of " + expected, field(object, key, path));
            }

            static std::string join(const std::string &path, const std::string &key)
            {
                return path.empty() ? key : path + "." + key;
            }

            static std::string index(const std::string &path, std::size_t k)
            {
                return path + "[" + std::to_string(k) + "]";
            }

        private:
            std::string source_;
        };

        const std::pair<const char *, Direction> kDirections[] = {
            {"forward", Direction::Forward}, {"reverse", Direction::Reverse}, {"stopped", Direction::Stopped}};
        const std::pair<const char *, Phase> kPhases[] = {
            {"approach", Phase::Approach}, {"push", Phase::Push}, {"backoff", Phase::BackOff}, {"wait", Phase::Wait}};
        const std::pair<const char *, PlanningStatus> kStatuses[] = {{"solved", PlanningStatus::Solved},
                                                                     {"approximate", PlanningStatus::Approximate},
                                                                     {"timeout", PlanningStatus::Timeout},
                                                                     {"infeasible", PlanningStatus::Infeasible}};
        const std::pair<const char *, SegmentKind> kSegmentKinds[] = {{"approach", SegmentKind::Approach},
                                                                      {"final-approach", SegmentKind::FinalApproach},
                                                                      {"push", SegmentKind::Push},
                                                                      {"final-push", SegmentKind::FinalPush},
                                                                      {"release", SegmentKind::Release}};
        const std::pair<const char *, BoundsPolicy> kBoundsPolicies[] = {
            {"footprint-inside", BoundsPolicy::FootprintInside},
            {"reference-point-only", BoundsPolicy::ReferencePointOnly}};

        const std::pair<const char *, SupportPressure> kSupports[] = {
            {"uniform_disc", SupportPressure::UniformDisc}, {"uniform_square", SupportPressure::UniformSquare}};

        /** The physics a plan states it was made for (version 2 on). */
        void readPhysics(const Reader &reader, const json &physics, Plan &plan)
        {
            ContactModel &contact = plan.physics.contact;
            contact.bumperFriction = reader.number(physics, "bumper_friction", "physics");
            contact.floorFriction = reader.number(physics, "floor_friction", "physics");
            if (!(contact.bumperFriction > 0.0) || !(contact.floorFriction > 0.0))
                reader.fail("physics", "frictions must be positive", physics);
            contact.pressure = reader.choice(physics, "support", "physics", kSupports);
            const auto &steering = reader.array(physics, "push_steering_rad", "physics");
            for (std::size_t b = 0; b < steering.size(); ++b)
            {
                if (!steering[b].is_number() || !(steering[b].get<double>() > 0.0) ||
                    !(steering[b].get<double>() < 0.5 * M_PI))
                    reader.fail(Reader::index("physics.push_steering_rad", b), "must lie in (0, pi/2) rad",
                                steering[b]);
                plan.pushSteering.push_back(steering[b].get<double>());
            }
        }

        Trajectory readTrajectory(const Reader &reader, const json &value, const std::string &path)
        {
            if (!value.is_array())
                reader.fail(path, "must be a list of points", value);
            Trajectory trajectory;
            for (std::size_t k = 0; k < value.size(); ++k)
            {
                const std::string at = Reader::index(path, k);
                TrajectoryPoint point;
                point.time = reader.number(value[k], "t", at);
                point.pose = reader.pose(value[k], at);
                point.direction = reader.choice(value[k], "direction", at, kDirections);
                point.phase = reader.choice(value[k], "phase", at, kPhases);
                trajectory.push_back(point);
            }
            return trajectory;
        }

        MultiRobotProblem readProblem(const Reader &reader, const json &value, const std::string &path)
        {
            MultiRobotProblem problem;
            const std::string environmentPath = Reader::join(path, "environment");
            const json &environment = reader.field(value, "environment", path);
            const std::string boundsPath = Reader::join(environmentPath, "bounds");
            const json &bounds = reader.field(environment, "bounds", environmentPath);
            problem.environment.bounds = {
                reader.number(bounds, "min_x", boundsPath), reader.number(bounds, "min_y", boundsPath),
                reader.number(bounds, "max_x", boundsPath), reader.number(bounds, "max_y", boundsPath)};
            problem.environment.boundsPolicy =
                reader.choice(environment, "bounds_policy", environmentPath, kBoundsPolicies);
            problem.environment.boundsMargin = reader.number(environment, "bounds_margin", environmentPath);
            const json &boxes = reader.array(environment, "boxes", environmentPath);
            for (std::size_t k = 0; k < boxes.size(); ++k)
            {
                const std::string at = Reader::index(Reader::join(environmentPath, "boxes"), k);
                problem.environment.boxObstacles.push_back(
                    {reader.number(boxes[k], "x", at), reader.number(boxes[k], "y", at),
                     reader.number(boxes[k], "yaw", at), reader.number(boxes[k], "half_length", at),
                     reader.number(boxes[k], "half_width", at)});
            }
            const json &circles = reader.array(environment, "circles", environmentPath);
            for (std::size_t k = 0; k < circles.size(); ++k)
            {
                const std::string at = Reader::index(Reader::join(environmentPath, "circles"), k);
                problem.environment.circleObstacles.push_back({reader.number(circles[k], "x", at),
                                                               reader.number(circles[k], "y", at),
                                                               reader.number(circles[k], "radius", at)});
            }

            const json &robots = reader.array(value, "robots", path);
            for (std::size_t k = 0; k < robots.size(); ++k)
            {
                const std::string at = Reader::index(Reader::join(path, "robots"), k);
                RobotModel robot;
                robot.wheelbase = reader.number(robots[k], "wheelbase", at);
                robot.maxSteering = reader.number(robots[k], "max_steering", at);
                robot.allowReverse = reader.boolean(robots[k], "allow_reverse", at);
                const std::string footprintPath = Reader::join(at, "footprint");
                const json &footprint = reader.field(robots[k], "footprint", at);
                robot.footprint = {reader.number(footprint, "front", footprintPath),
                                   reader.number(footprint, "back", footprintPath),
                                   reader.number(footprint, "half_width", footprintPath)};
                problem.robots.push_back(robot);
            }
            for (const char *key : {"starts", "goals"})
            {
                const json &poses = reader.array(value, key, path);
                std::vector<Pose2> &target = std::string(key) == "starts" ? problem.starts : problem.goals;
                for (std::size_t k = 0; k < poses.size(); ++k)
                    target.push_back(reader.pose(poses[k], Reader::index(Reader::join(path, key), k)));
                if (target.size() != problem.robots.size())
                    reader.fail(Reader::join(path, key), "must have one pose per robot", poses);
            }
            problem.speed = reader.number(value, "speed", path);
            problem.stepDuration = reader.number(value, "step_duration", path);
            problem.goalPositionTolerance = reader.number(value, "goal_position_tolerance", path);
            problem.goalYawTolerance = reader.number(value, "goal_yaw_tolerance", path);
            return problem;
        }
    }  // namespace

    nlohmann::json toJson(const Trajectory &trajectory)
    {
        json points = json::array();
        for (const TrajectoryPoint &point : trajectory)
            points.push_back({{"t", point.time},
                              {"x", point.pose.x},
                              {"y", point.pose.y},
                              {"yaw", point.pose.yaw},
                              {"direction", toString(point.direction)},
                              {"phase", toString(point.phase)}});
        return points;
    }

    nlohmann::json toJson(const MultiRobotProblem &problem)
    {
        const Environment &environment = problem.environment;
        json boxes = json::array();
        for (const OrientedBox &box : environment.boxObstacles)
            boxes.push_back(boxJson(box));
        json circles = json::array();
        for (const Circle &circle : environment.circleObstacles)
            circles.push_back({{"x", circle.centerX}, {"y", circle.centerY}, {"radius", circle.radius}});
        json robots = json::array();
        for (const RobotModel &robot : problem.robots)
            robots.push_back({{"wheelbase", robot.wheelbase},
                              {"max_steering", robot.maxSteering},
                              {"allow_reverse", robot.allowReverse},
                              {"footprint",
                               {{"front", robot.footprint.front},
                                {"back", robot.footprint.back},
                                {"half_width", robot.footprint.halfWidth}}}});
        json starts = json::array();
        for (const Pose2 &pose : problem.starts)
            starts.push_back(poseJson(pose));
        json goals = json::array();
        for (const Pose2 &pose : problem.goals)
            goals.push_back(poseJson(pose));
        return {{"environment",
                 {{"bounds",
                   {{"min_x", environment.bounds.minX},
                    {"min_y", environment.bounds.minY},
                    {"max_x", environment.bounds.maxX},
                    {"max_y", environment.bounds.maxY}}},
                  {"bounds_policy", boundsPolicyName(environment.boundsPolicy)},
                  {"bounds_margin", environment.boundsMargin},
                  {"boxes", boxes},
                  {"circles", circles}}},
                {"robots", robots},
                {"starts", starts},
                {"goals", goals},
                {"speed", problem.speed},
                {"step_duration", problem.stepDuration},
                {"goal_position_tolerance", problem.goalPositionTolerance},
                {"goal_yaw_tolerance", problem.goalYawTolerance}};
    }

    nlohmann::json toJson(const Plan &plan)
    {
        json robots = json::array();
        for (const Trajectory &trajectory : plan.trajectories)
            robots.push_back({{"trajectory", toJson(trajectory)}});
        json segments = json::array();
        for (const PlanSegment &segment : plan.segments)
            segments.push_back({{"kind", toString(segment.kind)},
                                {"round", segment.round},
                                {"start_time_s", segment.startTime},
                                {"duration_s", segment.duration},
                                {"planner", segment.planner},
                                {"problem", toJson(segment.problem)}});
        return {{"format", kPlanJsonFormat},
                {"version", kPlanJsonVersion},
                {"scenario", plan.scenarioName},
                {"status", toString(plan.status)},
                {"message", plan.message},
                {"planning_time_s", plan.planningTime},
                {"assignment_time_s", plan.assignmentTime},
                {"makespan_s", plan.makespan},
                {"valid", plan.valid},
                {"violations", plan.violations},
                {"min_robot_distance_m", finiteOrNull(plan.minRobotDistance)},
                {"assignment",
                 {{"source", plan.assignmentSource}, {"rounds", plan.rounds}, {"blocks_of_robot", plan.blocksOfRobot}}},
                {"physics",
                 {{"bumper_friction", plan.physics.contact.bumperFriction},
                  {"floor_friction", plan.physics.contact.floorFriction},
                  {"support", toString(plan.physics.contact.pressure)},
                  {"push_steering_rad", plan.pushSteering}}},
                {"robots", robots},
                {"segments", segments}};
    }

    Plan planFromJson(const nlohmann::json &document, const std::string &sourceName)
    {
        const Reader reader(sourceName);
        if (reader.string(document, "format", "") != kPlanJsonFormat)
            reader.fail("format", std::string("must be \"") + kPlanJsonFormat + "\"", document.at("format"));
        const json &version = reader.field(document, "version", "");
        if (!version.is_number_integer() || version.get<int>() < 1 || version.get<int>() > kPlanJsonVersion)
            reader.fail("version", "must be an integer from 1 to " + std::to_string(kPlanJsonVersion), version);

        Plan plan;
        plan.scenarioName = reader.string(document, "scenario", "");
        plan.status = reader.choice(document, "status", "", kStatuses);
        plan.message = reader.string(document, "message", "");
        plan.planningTime = reader.number(document, "planning_time_s", "");
        plan.assignmentTime = reader.number(document, "assignment_time_s", "");
        plan.makespan = reader.number(document, "makespan_s", "");
        plan.valid = reader.boolean(document, "valid", "");
        const auto &violations = reader.array(document, "violations", "");
        for (std::size_t k = 0; k < violations.size(); ++k)
        {
            if (!violations[k].is_string())
                reader.fail(Reader::index("violations", k), "must be a string", violations[k]);
            plan.violations.push_back(violations[k].get<std::string>());
        }
        plan.minRobotDistance = reader.number(document, "min_robot_distance_m", "", true);

        const auto &assignment = reader.field(document, "assignment", "");
        plan.assignmentSource = reader.string(assignment, "source", "assignment");
        const auto &rounds = reader.array(assignment, "rounds", "assignment");
        for (std::size_t r = 0; r < rounds.size(); ++r)
            plan.rounds.push_back(reader.integers(rounds[r], Reader::index("assignment.rounds", r)));
        const auto &blocksOfRobot = reader.array(assignment, "blocks_of_robot", "assignment");
        for (std::size_t i = 0; i < blocksOfRobot.size(); ++i)
            plan.blocksOfRobot.push_back(
                reader.integers(blocksOfRobot[i], Reader::index("assignment.blocks_of_robot", i)));

        if (version.get<int>() >= 2)
            readPhysics(reader, reader.field(document, "physics", ""), plan);

        const auto &robots = reader.array(document, "robots", "");
        for (std::size_t i = 0; i < robots.size(); ++i)
        {
            const std::string at = Reader::index("robots", i);
            plan.trajectories.push_back(
                readTrajectory(reader, reader.field(robots[i], "trajectory", at), Reader::join(at, "trajectory")));
        }
        const auto &segments = reader.array(document, "segments", "");
        for (std::size_t k = 0; k < segments.size(); ++k)
        {
            const std::string at = Reader::index("segments", k);
            PlanSegment segment;
            segment.kind = reader.choice(segments[k], "kind", at, kSegmentKinds);
            const auto &round = reader.field(segments[k], "round", at);
            if (!round.is_number_unsigned())
                reader.fail(Reader::join(at, "round"), "must be a non-negative integer", round);
            segment.round = round.get<unsigned>();
            segment.startTime = reader.number(segments[k], "start_time_s", at);
            segment.duration = reader.number(segments[k], "duration_s", at);
            segment.planner = reader.string(segments[k], "planner", at);
            segment.problem =
                readProblem(reader, reader.field(segments[k], "problem", at), Reader::join(at, "problem"));
            plan.segments.push_back(std::move(segment));
        }
        return plan;
    }

    void writePlanJson(const std::string &path, const Plan &plan)
    {
        AtomicFileWriter writer(path);
        writer.stream() << toJson(plan).dump(1) << "\n";
        writer.commit();
    }

    Plan readPlanJson(const std::string &path)
    {
        const std::string text = readInputFile(path, "a plan file");
        nlohmann::json json;
        try
        {
            json = nlohmann::json::parse(text);
        }
        catch (const nlohmann::json::parse_error &e)
        {
            throw InputError(path, "", std::string("is not valid JSON: ") + e.what());
        }
        return planFromJson(json, path);
    }
}  // namespace ompl_pushr
