#include "PlanningContext.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <queue>

#include <ompl/base/spaces/ReedsSheppStateSpace.h>
#include <ompl/util/Exception.h>

namespace ompl_pushr::detail
{
    namespace
    {
        bool finitePose(const Pose2 &pose)
        {
            return std::isfinite(pose.x) && std::isfinite(pose.y) && std::isfinite(pose.yaw);
        }

        std::string describe(const Pose2 &pose)
        {
            char buffer[96];
            std::snprintf(buffer, sizeof(buffer), "(%.3f, %.3f, %.3f)", pose.x, pose.y, pose.yaw);
            return buffer;
        }

        /** Least gap (metres) kept between two robots besides CLCBSParameters::footprintInflation: the
            exact swept checks call a touch at zero distance clear up to rounding, while the plan
            validator counts bodies closer than its contact tolerance (0.1 mm) as touching, so plans of
            cars passing corner to corner on mirror-image arcs were rejected. */
        constexpr double kRobotClearance = 1e-3;

        /** A least gap between a robot and an obstacle, twice the plan validator's contact tolerance
            (PlanValidatorOptions::contactTolerance, 0.1 mm): a car that passed an obstacle disc at a
            distance of rounding size was rejected for the same reason (CSDO's
            map100by100/agents25/obstacle ex3, robot 22). The search's obstacles are grown by it. */
        constexpr double kObstacleClearance = 2e-4;  // 0.2 mm: the message of checkFeasible() says so

        /** \e environment with every obstacle grown by kObstacleClearance (boxes as rectangles). */
        Environment grownByClearance(Environment environment)
        {
            for (Circle &disc : environment.circleObstacles)
                disc.radius += kObstacleClearance;
            for (OrientedBox &box : environment.boxObstacles)
            {
                box.halfLength += kObstacleClearance;
                box.halfWidth += kObstacleClearance;
            }
            return environment;
        }

        /** What a footprint that collides at a pose hits: the workspace's edge, or the obstacle by its
            index and geometry. */
        std::string describeContact(const CollisionResult &contact, const Environment &environment)
        {
            char buffer[160];
            switch (contact.contact)
            {
                case CollisionResult::Contact::CircleObstacle:
                {
                    const Circle &disc = environment.circleObstacles[contact.obstacleIndex];
                    std::snprintf(buffer, sizeof(buffer), "overlaps obstacle %zu, the disc at (%.3f, %.3f) radius %.3f",
                                  contact.obstacleIndex, disc.centerX, disc.centerY, disc.radius);
                    return buffer;
                }
                case CollisionResult::Contact::BoxObstacle:
                {
                    const OrientedBox &box = environment.boxObstacles[contact.obstacleIndex];
                    std::snprintf(buffer, sizeof(buffer),
                                  "overlaps box obstacle %zu, centred at (%.3f, %.3f) with half extents %.3f x %.3f",
                                  contact.obstacleIndex, box.centerX, box.centerY, box.halfLength, box.halfWidth);
                    return buffer;
                }
                default:
                    return "leaves the workspace";
            }
        }

        /** One OMPL Reeds-Shepp space per turning radius, shared by the robots that have them:
            OMPL lists every live state space globally and each destructor searches that list, so a space
            per robot made 10,000 agents take half a minute to tear down. */
        using SteeringSpaces = std::map<double, std::shared_ptr<ompl::base::ReedsSheppStateSpace>>;

        RobotPlanningModel makeRobotModel(const RobotModel &model, const SearchSettings &settings,
                                          SteeringSpaces &steeringSpaces)
        {
            const CLCBSParameters &parameters = settings.parameters;
            RobotPlanningModel robot;
            robot.model = model;
            robot.turningRadius = model.minTurningRadius();
            const double step = settings.stepLength;
            robot.headingStep = step / robot.turningRadius;
            robot.yawResolution =
                parameters.closedSetYawResolution > 0.0 ? parameters.closedSetYawResolution : robot.headingStep;
            robot.yawBins = std::max(1, static_cast<int>(std::ceil(2.0 * M_PI / robot.yawResolution - 1e-9)));
            for (const int gear : {1, -1})
            {
                if (gear < 0 && !model.allowReverse)
                    break;
                for (const int turn : {0, 1, -1})
                {
                    Primitive primitive;
                    primitive.motion = {turn / robot.turningRadius, gear * step};
                    const Pose2 end = poseAlongArc({0.0, 0.0, 0.0}, primitive.motion, 1.0);
                    primitive.dx = end.x;
                    primitive.dy = end.y;
                    primitive.dyaw = primitive.motion.curvature * primitive.motion.length;
                    primitive.baseCost = step;
                    primitive.turn = turn;
                    primitive.gear = gear;
                    robot.primitives.push_back(primitive);
                }
            }
            const Footprint &footprint = model.footprint;
            robot.innerRadius = std::max(0.0, std::min({footprint.front, footprint.back, footprint.halfWidth}));
            robot.robotInflation = parameters.footprintInflation + 0.5 * kRobotClearance;
            robot.shotRadius = parameters.analyticExpansionFactor * footprint.length();
            robot.steeringHeuristicRange = parameters.steeringHeuristicRange * robot.turningRadius;
            robot.reedsShepp = model.allowReverse;
            // Forward-only robots steer with shortestDubinsCurve(): OMPL 1.5.2's Dubins solver aborts
            // on nearly straight pairs.
            if (robot.reedsShepp)
            {
                std::shared_ptr<ompl::base::ReedsSheppStateSpace> &steering = steeringSpaces[robot.turningRadius];
                if (!steering)
                    steering = std::make_shared<ompl::base::ReedsSheppStateSpace>(robot.turningRadius);
                robot.steering = steering;
            }
            return robot;
        }

        /** Strongly connected components (Tarjan), in an arbitrary but deterministic order. */
        std::vector<std::vector<int>> stronglyConnected(const std::vector<std::vector<int>> &edges)
        {
            const int n = static_cast<int>(edges.size());
            std::vector<int> index(n, -1), low(n, 0), stack;
            std::vector<char> onStack(n, 0);
            std::vector<std::vector<int>> components;
            int counter = 0;
            std::function<void(int)> visit = [&](int v)
            {
                index[v] = low[v] = counter++;
                stack.push_back(v);
                onStack[v] = 1;
                for (const int w : edges[v])
                {
                    if (index[w] < 0)
                    {
                        visit(w);
                        low[v] = std::min(low[v], low[w]);
                    }
                    else if (onStack[w])
                        low[v] = std::min(low[v], index[w]);
                }
                if (low[v] == index[v])
                {
                    std::vector<int> component;
                    int w;
                    do
                    {
                        w = stack.back();
                        stack.pop_back();
                        onStack[w] = 0;
                        component.push_back(w);
                    } while (w != v);
                    std::sort(component.begin(), component.end());
                    components.push_back(component);
                }
            };
            for (int v = 0; v < n; ++v)
                if (index[v] < 0)
                    visit(v);
            return components;
        }
    }  // namespace

    void checkProblem(const MultiRobotProblem &problem, const char *who)
    {
        const std::size_t n = problem.robotCount();
        if (n == 0)
            throw ompl::Exception(who, "the problem has no robots");
        if (problem.starts.size() != n || problem.goals.size() != n)
            throw ompl::Exception(who, "the problem has " + std::to_string(n) + " robots but " +
                                           std::to_string(problem.starts.size()) + " starts and " +
                                           std::to_string(problem.goals.size()) + " goals");
        if (!(problem.speed > 0.0) || !std::isfinite(problem.speed) || !(problem.stepDuration > 0.0) ||
            !std::isfinite(problem.stepDuration))
            throw ompl::Exception(who, "speed and step duration must be positive and finite");
        if (!(problem.goalPositionTolerance >= 0.0) || !(problem.goalYawTolerance >= 0.0))
            throw ompl::Exception(who, "goal tolerances must be non-negative");
        const WorkspaceBounds &bounds = problem.environment.bounds;
        if (!(bounds.maxX > bounds.minX) || !(bounds.maxY > bounds.minY) || !std::isfinite(bounds.width()) ||
            !std::isfinite(bounds.height()))
            throw ompl::Exception(who, "the workspace bounds are empty or not finite");
        for (std::size_t i = 0; i < n; ++i)
        {
            const RobotModel &robot = problem.robots[i];
            const std::string name = "robot " + std::to_string(i);
            if (!finitePose(problem.starts[i]) || !finitePose(problem.goals[i]))
                throw ompl::Exception(who, name + ": start or goal is not finite");
            if (!(robot.wheelbase > 0.0) || !std::isfinite(robot.wheelbase))
                throw ompl::Exception(who, name + ": wheelbase must be positive");
            if (!(robot.maxSteering > 0.0 && robot.maxSteering < 0.5 * M_PI))
                throw ompl::Exception(who, name + ": steering limit must lie in (0, pi/2)");
            const Footprint &footprint = robot.footprint;
            if (!(footprint.length() > 0.0) || !(footprint.halfWidth > 0.0) || !std::isfinite(footprint.length()) ||
                !std::isfinite(footprint.halfWidth))
                throw ompl::Exception(who, name + ": the footprint is empty or not finite");
        }
    }

    PlanningContext::PlanningContext(const MultiRobotProblem &problem, const CLCBSParameters &parameters,
                                     const char *who)
        : problem_(problem)
    {
        checkProblem(problem, who);
        const std::string invalid = parameters.validate();
        if (!invalid.empty())
            throw ompl::Exception(who, invalid);

        settings_.parameters = parameters;
        settings_.stepLength = problem.stepLength();
        settings_.xyResolution =
            parameters.closedSetXYResolution > 0.0 ? parameters.closedSetXYResolution : settings_.stepLength;
        settings_.goalPositionTolerance = problem.goalPositionTolerance;
        settings_.goalYawTolerance = problem.goalYawTolerance;
        double shortest = INFINITY;
        for (const RobotModel &robot : problem.robots)
            shortest = std::min(shortest, robot.footprint.length());
        settings_.sweepResolution = parameters.sweepTolerance > 0.0 ? parameters.sweepTolerance : 1e-3 * shortest;

        const Environment &environment = problem.environment;
        const WorkspaceBounds &bounds = environment.bounds;
        const double grow = environment.boundsPolicy == BoundsPolicy::FootprintInside ? environment.boundsMargin : 0.0;
        settings_.keyOriginX = bounds.minX - grow - settings_.xyResolution;
        settings_.keyOriginY = bounds.minY - grow - settings_.xyResolution;
        settings_.keyCellsX =
            static_cast<std::uint64_t>(std::ceil((bounds.width() + 2.0 * grow) / settings_.xyResolution)) + 3;
        settings_.keyCellsY =
            static_cast<std::uint64_t>(std::ceil((bounds.height() + 2.0 * grow) / settings_.xyResolution)) + 3;

        SteeringSpaces steeringSpaces;
        for (const RobotModel &model : problem.robots)
        {
            robots_.push_back(makeRobotModel(model, settings_, steeringSpaces));
            queryReach_ = std::max(queryReach_, settings_.stepLength + bodyRadius(model.footprint, 0.0));
        }
        obstacles_ = std::make_unique<StaticObstacleIndex>(grownByClearance(environment), queryReach_);
        holonomic_.resize(robots_.size());
        // About 64 MB of pose caches in all (40 bytes a pose), at most 10 MB a robot.
        const std::size_t cacheSlots = std::min<std::size_t>(1 << 18, (std::size_t(64) << 20) / 40 / robots_.size());
        for (std::size_t i = 0; i < robots_.size(); ++i)
            poseCaches_.push_back(std::make_unique<PoseCache>(cacheSlots));
        lowLevel_ = std::make_unique<SpaceTimeAStar>(settings_);
    }

    namespace
    {
        /** Cells of one robot's holonomic grid at most (4 bytes each, one grid per robot). */
        constexpr double kMaxHolonomicCells = 4.0e5;
    }  // namespace

    const HolonomicHeuristic *PlanningContext::holonomic(int robot)
    {
        // Around point obstacles and inside a convex workspace the grid adds nothing to the
        // Euclidean distance; it pays off around box obstacles and walls.
        if (problem_.environment.obstacleCount() == 0)
            return nullptr;
        if (!holonomic_[robot])
        {
            // A cell is blocked only when one obstacle, grown by the inner radius, covers all of it, so
            // cells must be a fraction of the smallest grown obstacle: walls made of rows of small discs
            // (CSDO's rooms) then block a continuous band, where cells of a step length block nothing.
            const Environment &environment = problem_.environment;
            const double inner = robots_[robot].innerRadius;
            double smallest = INFINITY;
            for (const Circle &disc : environment.circleObstacles)
                smallest = std::min(smallest, disc.radius + inner);
            for (const OrientedBox &box : environment.boxObstacles)
                smallest = std::min(smallest, std::min(box.halfLength, box.halfWidth) + inner);
            const WorkspaceBounds &bounds = environment.bounds;
            const double finest = std::sqrt(bounds.width() * bounds.height() / kMaxHolonomicCells);
            const double resolution = std::max(finest, std::min(settings_.xyResolution, smallest / 3.0));
            holonomic_[robot] = std::make_unique<HolonomicHeuristic>(environment, inner, problem_.goals[robot],
                                                                     resolution, 5.0 * settings_.xyResolution);
        }
        return holonomic_[robot]->informative() ? holonomic_[robot].get() : nullptr;
    }

    bool PlanningContext::checkFeasible(InfeasibilityReason &reason, std::string &message)
    {
        const int n = robotCount();
        const Environment &environment = problem_.environment;
        for (int i = 0; i < n; ++i)
        {
            const Footprint &footprint = problem_.robots[i].footprint;
            for (const bool start : {true, false})
            {
                const Pose2 &pose = start ? problem_.starts[i] : problem_.goals[i];
                const std::string which =
                    "robot " + std::to_string(i) + ": " + (start ? "start " : "goal ") + describe(pose) + " ";
                const CollisionResult contact = collide(footprint, pose, environment);
                if (contact.collision)
                {
                    reason = start ? InfeasibilityReason::InvalidStart : InfeasibilityReason::InvalidGoal;
                    message = which + describeContact(contact, environment);
                    return false;
                }
                // Clear, but closer than the search keeps to obstacles: not infeasible, not plannable
                // here either (reason None: the caller reports it as giving up).
                const CollisionResult near = collide(footprint, pose, grownByClearance(environment));
                if (near.contact == CollisionResult::Contact::CircleObstacle ||
                    near.contact == CollisionResult::Contact::BoxObstacle)
                {
                    reason = InfeasibilityReason::None;
                    message = which + "comes within 0.2 mm of an obstacle, closer than the search keeps (" +
                              describeContact(near, environment).substr(std::string("overlaps ").size()) +
                              "); not planned";
                    return false;
                }
            }
        }
        const double inflation = settings_.parameters.footprintInflation;
        for (int i = 0; i < n; ++i)
            for (int j = i + 1; j < n; ++j)
            {
                const Footprint a = problem_.robots[i].footprint.inflated(inflation);
                const Footprint b = problem_.robots[j].footprint.inflated(inflation);
                if (footprintsOverlap(a, problem_.starts[i], b, problem_.starts[j]))
                {
                    reason = InfeasibilityReason::InvalidStart;
                    message = "robots " + std::to_string(i) + " and " + std::to_string(j) + ": starts overlap";
                    return false;
                }
                if (footprintsOverlap(a, problem_.goals[i], b, problem_.goals[j]))
                {
                    reason = InfeasibilityReason::InvalidGoal;
                    message = "robots " + std::to_string(i) + " and " + std::to_string(j) +
                              ": goals overlap (both park there for good)";
                    return false;
                }
            }
        for (int i = 0; i < n; ++i)
        {
            const HolonomicHeuristic *grid = holonomic(i);
            if (grid != nullptr && !grid->reachable(problem_.starts[i].x, problem_.starts[i].y))
            {
                reason = InfeasibilityReason::Unreachable;
                message = "robot " + std::to_string(i) + ": the obstacles separate its start from its goal";
                return false;
            }
        }
        reason = InfeasibilityReason::None;
        return true;
    }

    std::vector<std::vector<int>> PlanningContext::planningGroups(unsigned groupSize, bool keepCyclesTogether) const
    {
        const int n = robotCount();
        std::vector<std::vector<int>> groups;
        if (groupSize == 0 || groupSize >= static_cast<unsigned>(n))
        {
            groups.emplace_back();
            for (int i = 0; i < n; ++i)
                groups.back().push_back(i);
            return groups;
        }
        // i -> j: i must go before j (i's start overlaps j's goal).
        const double inflation = settings_.parameters.footprintInflation;
        std::vector<std::vector<int>> before(n);
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j)
                if (i != j && footprintsOverlap(problem_.robots[i].footprint.inflated(inflation), problem_.starts[i],
                                                problem_.robots[j].footprint.inflated(inflation), problem_.goals[j]))
                    before[i].push_back(j);

        std::vector<std::vector<int>> components = stronglyConnected(before);
        if (!keepCyclesTogether)
        {
            std::vector<std::vector<int>> singles;
            for (const auto &component : components)
                for (const int agent : component)
                    singles.push_back({agent});
            components = std::move(singles);
        }
        const int componentCount = static_cast<int>(components.size());
        std::vector<int> componentOf(n);
        for (int c = 0; c < componentCount; ++c)
            for (const int agent : components[c])
                componentOf[agent] = c;
        std::vector<std::vector<int>> successors(componentCount);
        std::vector<int> indegree(componentCount, 0);
        for (int i = 0; i < n; ++i)
            for (const int j : before[i])
                if (componentOf[i] != componentOf[j])
                {
                    successors[componentOf[i]].push_back(componentOf[j]);
                    ++indegree[componentOf[j]];
                }
        // Kahn's algorithm, the lowest robot index first among the ready ones (input order wins
        // whenever the precedence does not decide).
        using Ready = std::pair<int, int>;  // (lowest member, component)
        std::priority_queue<Ready, std::vector<Ready>, std::greater<>> ready;
        for (int c = 0; c < componentCount; ++c)
            if (indegree[c] == 0)
                ready.push({components[c].front(), c});
        std::vector<int> order;
        std::vector<char> placed(componentCount, 0);
        while (order.size() < static_cast<std::size_t>(componentCount))
        {
            int component;
            if (!ready.empty())
            {
                component = ready.top().second;
                ready.pop();
            }
            else
            {
                // Only when cycles were split: break one at its lowest index.
                component = -1;
                for (int c = 0; c < componentCount && component < 0; ++c)
                    if (!placed[c])
                        component = c;
                indegree[component] = 0;
            }
            if (placed[component])
                continue;
            placed[component] = 1;
            order.push_back(component);
            for (const int next : successors[component])
                if (--indegree[next] == 0 && !placed[next])
                    ready.push({components[next].front(), next});
        }
        groups.emplace_back();
        for (const int component : order)
        {
            if (groups.back().size() >= groupSize)
                groups.emplace_back();
            for (const int agent : components[component])
                groups.back().push_back(agent);
        }
        return groups;
    }

    std::unique_ptr<StaticObstacleIndex> PlanningContext::obstaclesWithStarts(
        const std::vector<int> &parkedAtStart) const
    {
        Environment environment = grownByClearance(problem_.environment);
        // Both footprints are inflated in robot-robot checks; the searching robot's obstacle check
        // uses its plain footprint, so the parked one carries both margins.
        const double inflation = 2.0 * settings_.parameters.footprintInflation + kRobotClearance;
        for (const int agent : parkedAtStart)
            environment.boxObstacles.push_back(
                problem_.robots[agent].footprint.inflated(inflation).at(problem_.starts[agent]));
        return std::make_unique<StaticObstacleIndex>(std::move(environment), queryReach_);
    }

    LowLevelQuery PlanningContext::query(int robot, const StaticObstacleIndex &obstacles,
                                         const ConstraintTable &constraints, const MovingObstacles &moving)
    {
        LowLevelQuery query;
        query.robot = &robots_[robot];
        query.start = problem_.starts[robot];
        query.start.yaw = normalizeAngle(query.start.yaw);
        query.goal = problem_.goals[robot];
        query.goal.yaw = normalizeAngle(query.goal.yaw);
        query.obstacles = &obstacles;
        query.holonomic = holonomic(robot);
        query.constraints = &constraints;
        query.moving = &moving;
        query.poseCache = poseCaches_[robot].get();
        return query;
    }

    LowLevelResult PlanningContext::plan(const LowLevelQuery &query, const ompl::base::PlannerTerminationCondition &ptc)
    {
        LowLevelResult result = lowLevel_->search(query, ptc);
        statistics_.lowLevelExpansions += result.expansions;
        ++statistics_.lowLevelSearches;
        return result;
    }

    MultiRobotSolution PlanningContext::assemble(const std::vector<std::shared_ptr<const AgentPath>> &paths) const
    {
        MultiRobotSolution solution;
        solution.status = PlanningStatus::Solved;
        int makespan = 0;
        for (const auto &path : paths)
            makespan = std::max(makespan, path->arrival());
        const double dt = problem_.stepDuration;
        for (const auto &path : paths)
        {
            Trajectory trajectory;
            trajectory.reserve(static_cast<std::size_t>(makespan) + 1);
            for (int k = 0; k <= makespan; ++k)
            {
                TrajectoryPoint point;
                point.time = k * dt;
                point.pose = path->poseAt(k);
                const ArcMotion motion = path->motionAt(k);
                point.direction = motion.length > 0.0 ? Direction::Forward
                                                      : (motion.length < 0.0 ? Direction::Reverse : Direction::Stopped);
                point.phase = Phase::Wait;
                trajectory.push_back(point);
            }
            solution.trajectories.push_back(std::move(trajectory));
            solution.cost += path->cost;
            solution.flowtime += path->arrival() * dt;
        }
        solution.makespan = makespan * dt;
        solution.highLevelExpansions = statistics_.highLevelExpansions;
        solution.conflicts = statistics_.conflicts;
        solution.lowLevelExpansions = statistics_.lowLevelExpansions;
        return solution;
    }
}  // namespace ompl_pushr::detail
