#include "SpaceTimeAStar.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <ompl/base/spaces/ReedsSheppStateSpace.h>

#include "ompl_pushr/state_spaces/DubinsCurve.h"
#include "SteeringSteps.h"

namespace ob = ompl::base;

namespace ompl_pushr::detail
{
    namespace
    {
        // Buffers larger than this are handed back to the allocator after a search.
        constexpr std::size_t kKeptNodes = 1 << 18;

        /** Heap order "a after b": a min-heap on f; ties go to the deeper node (larger g), then to the
            older one, so the search is deterministic. */
        template <typename Entry>
        bool openAfter(const Entry &a, const Entry &b)
        {
            if (a.f != b.f)
                return a.f > b.f;
            if (a.g != b.g)
                return a.g < b.g;
            return a.node > b.node;
        }

        void setSE2(ob::State *state, double x, double y, double yaw)
        {
            auto *se2 = state->as<ob::SE2StateSpace::StateType>();
            se2->setXY(x, y);
            se2->setYaw(yaw);
        }
    }  // namespace

    SpaceTimeAStar::SpaceTimeAStar(const SearchSettings &settings)
        : settings_(settings), stateAllocator_(std::make_shared<ob::SE2StateSpace>())
    {
        from_ = stateAllocator_->allocState();
        to_ = stateAllocator_->allocState();
    }

    SpaceTimeAStar::~SpaceTimeAStar()
    {
        stateAllocator_->freeState(from_);
        stateAllocator_->freeState(to_);
    }

    std::uint64_t SpaceTimeAStar::keyOf(double x, double y, double yaw, int time) const
    {
        const RobotPlanningModel &robot = *query_->robot;
        const double maxX = static_cast<double>(settings_.keyCellsX - 1);
        const double maxY = static_cast<double>(settings_.keyCellsY - 1);
        const auto cx = static_cast<std::uint64_t>(
            std::clamp(std::floor((x - settings_.keyOriginX) / settings_.xyResolution), 0.0, maxX));
        const auto cy = static_cast<std::uint64_t>(
            std::clamp(std::floor((y - settings_.keyOriginY) / settings_.xyResolution), 0.0, maxY));
        const auto cyaw = static_cast<std::uint64_t>(
            std::clamp(std::floor((yaw + M_PI) / robot.yawResolution), 0.0, static_cast<double>(robot.yawBins - 1)));
        const auto layer = static_cast<std::uint64_t>(std::min(time, staticFrom_));
        return ((layer * robot.yawBins + cyaw) * settings_.keyCellsY + cy) * settings_.keyCellsX + cx;
    }

    double SpaceTimeAStar::stepCost(double length, int turn, int gear, int lastTurn, int lastGear) const
    {
        return motionCost(settings_.parameters, length, turn, gear, lastTurn, lastGear);
    }

    void SpaceTimeAStar::prepare(const LowLevelQuery &query)
    {
        query_ = &query;
        const RobotPlanningModel &robot = *query.robot;
        const ConstraintTable &constraints = *query.constraints;
        const MovingObstacles &moving = *query.moving;
        const bool between = settings_.parameters.checkBetweenSteps;

        // Parked at the goal from arrival T on, the robot must not meet anything at any instant >= T.
        lastGoalBlocked_ = -1;
        goalBlockedForever_ = false;
        const SweptFootprint goalBody = robot.robotSweep(query.goal, {});
        const BoxFrame goalBox = frameAt(goalBody, 0.0, 0.0);
        for (const Constraint &c : constraints.all())
            if (!boundingCirclesDisjoint(goalBox, c.box) && overlaps(goalBox, c.box))
                lastGoalBlocked_ = std::max(lastGoalBlocked_, c.to);
        for (int step = 0; step < moving.horizon(); ++step)
        {
            if (between)
            {
                for (const SweptFootprint &body : moving.sweepsAt(step))
                    if (sweptOverlap(body, goalBox))
                    {
                        lastGoalBlocked_ = std::max(lastGoalBlocked_, step + 1);
                        break;
                    }
            }
            else
                for (const BoxFrame &frame : moving.framesAt(step))
                    if (!boundingCirclesDisjoint(goalBox, frame) && overlaps(goalBox, frame))
                    {
                        lastGoalBlocked_ = std::max(lastGoalBlocked_, step);
                        break;
                    }
        }
        for (const BoxFrame &frame : moving.parkedFrames())
            if (!boundingCirclesDisjoint(goalBox, frame) && overlaps(goalBox, frame))
                goalBlockedForever_ = true;

        staticFrom_ = std::max(constraints.lastStep(), moving.horizon()) + 1;
        staticFrom_ = std::max(staticFrom_, lastGoalBlocked_ + 1);

        setSE2(to_, query.goal.x, query.goal.y, query.goal.yaw);
    }

    bool SpaceTimeAStar::motionValid(const PoseFrame &from, const ArcMotion &motion, int step) const
    {
        return staticClear(from, motion) && dynamicClear(from, motion, step);
    }

    bool SpaceTimeAStar::staticClear(const PoseFrame &from, const ArcMotion &motion) const
    {
        return motion.isStill() || !query_->obstacles->collides(query_->robot->staticSweep(from, motion));
    }

    bool SpaceTimeAStar::dynamicClear(const PoseFrame &from, const ArcMotion &motion, int step) const
    {
        const RobotPlanningModel &robot = *query_->robot;
        const double resolution = settings_.sweepResolution;
        const ConstraintTable &constraints = *query_->constraints;
        const MovingObstacles &moving = *query_->moving;
        if (constraints.empty() && moving.empty())
            return true;
        if (settings_.parameters.checkBetweenSteps)
        {
            const SweptFootprint body = robot.robotSweep(from, motion);
            for (std::uint32_t i : constraints.activeAt(step))
                if (sweptOverlap(body, constraints[i].box))
                    return false;
            for (std::uint32_t i : constraints.activeAt(step + 1))
                if (constraints[i].from == step + 1 && sweptOverlap(body, constraints[i].box))
                    return false;
            for (const SweptFootprint &other : moving.sweepsAt(step))
                if (sweptOverlap(body, other, resolution))
                    return false;
            return true;
        }
        const SweptFootprint body = robot.robotSweep(from, motion);
        const BoxFrame end = frameAt(body, 1.0, 0.0);
        for (std::uint32_t i : constraints.activeAt(step + 1))
            if (!boundingCirclesDisjoint(end, constraints[i].box) && overlaps(end, constraints[i].box))
                return false;
        for (const BoxFrame &other : moving.framesAt(step + 1))
            if (!boundingCirclesDisjoint(end, other) && overlaps(end, other))
                return false;
        return true;
    }

    bool SpaceTimeAStar::startValid() const
    {
        // The motions check everything from the start on, except the start instant in the
        // instant-only mode.
        if (settings_.parameters.checkBetweenSteps)
            return true;
        const RobotPlanningModel &robot = *query_->robot;
        const BoxFrame start = frameAt(robot.robotSweep(query_->start, {}), 0.0, 0.0);
        for (std::uint32_t i : query_->constraints->activeAt(0))
            if (overlaps(start, (*query_->constraints)[i].box))
                return false;
        for (const BoxFrame &other : query_->moving->framesAt(0))
            if (!boundingCirclesDisjoint(start, other) && overlaps(start, other))
                return false;
        return true;
    }

    double SpaceTimeAStar::cheapHeuristic(double x, double y, int time) const
    {
        const LowLevelQuery &query = *query_;
        const double dx = query.goal.x - x;
        const double dy = query.goal.y - y;
        double estimate = std::sqrt(dx * dx + dy * dy);
        if (query.holonomic != nullptr)
            estimate = std::max(estimate, query.holonomic->costToGo(x, y));  // +inf: cut off
        // Parking is only allowed after the goal's last blocked instant: that many steps remain, and
        // every step (a wait included) costs at least one step length.
        if (time <= lastGoalBlocked_)
            estimate = std::max(estimate, (lastGoalBlocked_ + 1 - time) * settings_.stepLength);
        return estimate;
    }

    double SpaceTimeAStar::steeringDistance(double x, double y, double yaw, PoseCache::Entry *cached) const
    {
        // Far from the goal the Euclidean term is within a few turning radii of the steering distance,
        // and OMPL's Reeds-Shepp distance costs ~9 us (48 candidate words).
        const double dx = query_->goal.x - x, dy = query_->goal.y - y;
        const double range = query_->robot->steeringHeuristicRange;
        if (dx * dx + dy * dy > range * range)
            return 0.0;
        if (cached != nullptr && !std::isnan(cached->steeringDistance))
            return cached->steeringDistance;
        const RobotPlanningModel &robot = *query_->robot;
        double distance;
        if (robot.reedsShepp)
        {
            setSE2(from_, x, y, yaw);
            distance = robot.steering->distance(from_, to_);
        }
        else
            distance =
                robot.turningRadius * shortestDubinsCurve({x, y, yaw}, query_->goal, robot.turningRadius).length();
        if (cached != nullptr)
            cached->steeringDistance = distance;
        return distance;
    }

    bool SpaceTimeAStar::tryShot(std::uint32_t nodeIndex, PoseCache::Entry *cached, AgentPath &path)
    {
        // A shot the static world blocks stays blocked: known from an earlier replan, it costs nothing.
        const bool staticKnown = cached != nullptr && (cached->known & PoseCache::kShotBit) != 0;
        if (staticKnown && (cached->clear & PoseCache::kShotBit) == 0)
            return false;
        const Node node = nodes_[nodeIndex];
        const RobotPlanningModel &robot = *query_->robot;
        setSE2(from_, node.x, node.y, node.yaw);
        ShotSegment segments[5];
        const int segmentCount = collectSegments(robot, from_, to_, segments);
        if (segmentCount < 0)
            return false;

        // Steps of at most one step length, whole segments each (so every step is one arc or one
        // straight, which is what a trajectory point promises).
        splitIntoSteps(segments, segmentCount, settings_.stepLength, {node.x, node.y, node.yaw}, shotPoses_,
                       shotMotions_);
        const int time = node.time + static_cast<int>(shotMotions_.size());
        int lastTurn = node.lastTurn;
        int lastGear = node.lastGear;
        double cost = node.g;
        for (const ArcMotion &motion : shotMotions_)
        {
            const int turn = motion.curvature > 0.0 ? 1 : (motion.curvature < 0.0 ? -1 : 0);
            const int gear = motion.length < 0.0 ? -1 : 1;
            cost += stepCost(motion.length, turn, gear, lastTurn, lastGear);
            lastTurn = turn;
            lastGear = gear;
        }
        if (time <= lastGoalBlocked_)
            return false;
        // The static world first (cached per pose), then the constraints and earlier robots.
        if (!staticKnown)
        {
            bool clear = true;
            for (std::size_t k = 0; clear && k < shotPoses_.size(); ++k)
                clear = staticClear(PoseFrame(shotPoses_[k]), shotMotions_[k]);
            if (cached != nullptr)
            {
                cached->known |= PoseCache::kShotBit;
                if (clear)
                    cached->clear |= PoseCache::kShotBit;
            }
            if (!clear)
                return false;
        }
        for (std::size_t k = 0; k < shotPoses_.size(); ++k)
            if (!dynamicClear(PoseFrame(shotPoses_[k]), shotMotions_[k], node.time + static_cast<int>(k)))
                return false;

        path = tracePath(nodeIndex);
        // tracePath ends with the node's pose; the shot continues from it.
        path.poses.pop_back();
        path.poses.insert(path.poses.end(), shotPoses_.begin(), shotPoses_.end());
        path.poses.push_back(query_->goal);
        path.motions.insert(path.motions.end(), shotMotions_.begin(), shotMotions_.end());
        path.cost = cost;
        return true;
    }

    AgentPath SpaceTimeAStar::tracePath(std::uint32_t nodeIndex) const
    {
        std::vector<std::uint32_t> chain;
        for (std::uint32_t i = nodeIndex;; i = nodes_[i].parent)
        {
            chain.push_back(i);
            if (nodes_[i].motion == kStart)
                break;
        }
        std::reverse(chain.begin(), chain.end());
        AgentPath path;
        path.poses.reserve(chain.size() + 8);
        path.motions.reserve(chain.size() + 8);
        const RobotPlanningModel &robot = *query_->robot;
        for (std::size_t k = 0; k < chain.size(); ++k)
        {
            const Node &node = nodes_[chain[k]];
            path.poses.push_back({node.x, node.y, node.yaw});
            if (k > 0)
                path.motions.push_back(node.motion == kWait ? ArcMotion{} : robot.primitives[node.motion].motion);
        }
        path.cost = nodes_[nodeIndex].g;
        return path;
    }

    LowLevelResult SpaceTimeAStar::search(const LowLevelQuery &query, const ob::PlannerTerminationCondition &ptc)
    {
        LowLevelResult result;
        prepare(query);
        if (goalBlockedForever_)
        {
            result.outcome = LowLevelOutcome::GoalBlocked;
            return result;
        }
        if (!startValid())
        {
            result.outcome = LowLevelOutcome::StartBlocked;
            return result;
        }

        const RobotPlanningModel &robot = *query.robot;
        const CLCBSParameters &parameters = settings_.parameters;
        const Pose2 &goal = query.goal;
        auto push = [this](double f, double g, std::uint32_t node, bool complete)
        {
            open_.push_back({f, g, node, complete});
            std::push_heap(open_.begin(), open_.end(), openAfter<OpenEntry>);
        };
        auto pop = [this]()
        {
            std::pop_heap(open_.begin(), open_.end(), openAfter<OpenEntry>);
            const OpenEntry top = open_.back();
            open_.pop_back();
            return top;
        };

        nodes_.clear();
        open_.clear();
        bins_.reset(4 * kKeptNodes);
        const double weight = parameters.heuristicWeight;
        const double startHeuristic = cheapHeuristic(query.start.x, query.start.y, 0);
        if (!std::isfinite(startHeuristic))
        {
            result.outcome = LowLevelOutcome::Exhausted;
            releaseBuffers();
            return result;
        }
        nodes_.push_back({query.start.x, query.start.y, query.start.yaw, 0.0, 0, 0, kStart, 0, 0});
        bins_[keyOf(query.start.x, query.start.y, query.start.yaw, 0)].bestCost = 0.0;
        // With weight 0 (uniform-cost search) there is no heuristic to complete.
        const bool noHeuristic = weight == 0.0;
        push(weight * startHeuristic, 0.0, 0, noHeuristic);

        const double shotRadiusSquared = robot.shotRadius * robot.shotRadius;
        const std::size_t checkInterval = std::max<std::size_t>(1, parameters.terminationCheckInterval);
        while (!open_.empty())
        {
            const OpenEntry top = pop();
            const Node node = nodes_[top.node];
            BinTable::Entry &bin = bins_[keyOf(node.x, node.y, node.yaw, node.time)];
            if (bin.closed)
                continue;
            PoseCache::Entry *cached =
                query.poseCache != nullptr ? query.poseCache->entry(node.x, node.y, node.yaw) : nullptr;
            if (!top.complete)
            {
                // Lazy heuristic: the costly steering term is computed once a node reaches the top;
                // if it raises f the node queues again (f only grows, so A*'s order is kept).
                const double full = node.g + weight * std::max((top.f - node.g) / weight,
                                                               steeringDistance(node.x, node.y, node.yaw, cached));
                if (full > top.f)
                {
                    push(full, node.g, top.node, true);
                    continue;
                }
            }
            bin.closed = true;
            ++result.expansions;
            if (result.expansions % checkInterval == 0 && ptc())
            {
                result.outcome = LowLevelOutcome::Terminated;
                break;
            }

            const double dx = goal.x - node.x;
            const double dy = goal.y - node.y;
            const double goalDistanceSquared = dx * dx + dy * dy;
            if (node.time > lastGoalBlocked_ &&
                goalDistanceSquared <= settings_.goalPositionTolerance * settings_.goalPositionTolerance &&
                std::abs(angleDifference(node.yaw, goal.yaw)) <= settings_.goalYawTolerance)
            {
                result.path = tracePath(top.node);
                result.outcome = LowLevelOutcome::Found;
                break;
            }
            if (goalDistanceSquared <= shotRadiusSquared && tryShot(top.node, cached, result.path))
            {
                result.outcome = LowLevelOutcome::Found;
                break;
            }

            const PoseFrame from(Pose2{node.x, node.y, node.yaw});
            const double c = from.cosYaw;
            const double s = from.sinYaw;
            const int nextTime = node.time + 1;
            const int primitiveCount = static_cast<int>(robot.primitives.size());
            for (int p = 0; p <= primitiveCount; ++p)
            {
                const bool wait = p == primitiveCount;
                // Once nothing depends on time, waiting only costs.
                if (wait && node.time >= staticFrom_)
                    break;
                double x = node.x, y = node.y, yaw = node.yaw, g;
                std::int8_t lastTurn = node.lastTurn, lastGear = node.lastGear;
                if (wait)
                    g = node.g + settings_.stepLength;
                else
                {
                    const Primitive &primitive = robot.primitives[p];
                    x += c * primitive.dx - s * primitive.dy;
                    y += s * primitive.dx + c * primitive.dy;
                    // |dyaw| < pi: one wrap at most (normalizeAngle's fmod is a hot spot here).
                    yaw += primitive.dyaw;
                    if (yaw >= M_PI)
                        yaw -= 2.0 * M_PI;
                    else if (yaw < -M_PI)
                        yaw += 2.0 * M_PI;
                    g = node.g + stepCost(primitive.motion.length, primitive.turn, primitive.gear, lastTurn, lastGear);
                    lastTurn = static_cast<std::int8_t>(primitive.turn);
                    lastGear = static_cast<std::int8_t>(primitive.gear);
                }
                const std::uint64_t key = keyOf(x, y, yaw, nextTime);
                const BinTable::Entry *seen = bins_.find(key);
                if (seen != nullptr && (seen->closed || seen->bestCost <= g))
                    continue;
                const ArcMotion motion = wait ? ArcMotion{} : robot.primitives[p].motion;
                if (!wait)
                {
                    const std::uint16_t bit = static_cast<std::uint16_t>(1u << p);
                    if (cached == nullptr || (cached->known & bit) == 0)
                    {
                        const bool clear = staticClear(from, motion);
                        if (cached != nullptr)
                        {
                            cached->known |= bit;
                            if (clear)
                                cached->clear |= bit;
                        }
                        if (!clear)
                            continue;
                    }
                    else if ((cached->clear & bit) == 0)
                        continue;
                }
                if (!dynamicClear(from, motion, node.time))
                    continue;
                const double h = cheapHeuristic(x, y, nextTime);
                if (!std::isfinite(h))
                    continue;
                bins_[key].bestCost = g;
                nodes_.push_back(
                    {x, y, yaw, g, top.node, nextTime, static_cast<std::int8_t>(wait ? kWait : p), lastTurn, lastGear});
                push(g + weight * h, g, static_cast<std::uint32_t>(nodes_.size() - 1), noHeuristic);
            }
            if (nodes_.size() >= parameters.lowLevelNodeLimit)
            {
                result.outcome = LowLevelOutcome::NodeLimit;
                break;
            }
        }
        releaseBuffers();
        return result;
    }

    void SpaceTimeAStar::releaseBuffers()
    {
        if (nodes_.capacity() > kKeptNodes)
            std::vector<Node>().swap(nodes_);
        if (open_.capacity() > kKeptNodes)
            std::vector<OpenEntry>().swap(open_);
        bins_.reset(4 * kKeptNodes);
    }
}  // namespace ompl_pushr::detail
