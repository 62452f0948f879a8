#include "ompl_pushr/ablation/LocalController.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "ompl_pushr/validity/Collision2D.h"
#include "ompl_pushr/validity/Footprint.h"

namespace ompl_pushr
{
    namespace
    {
        void require(bool ok, const std::string &message)
        {
            if (!ok)
                throw std::invalid_argument("LocalController: " + message);
        }

        bool positive(double value)
        {
            return std::isfinite(value) && value > 0.0;
        }

        /** Where a car holding \e control for \e time seconds is. */
        Pose2 holdControl(const Pose2 &pose, const CarControl &control, double time, double wheelbase)
        {
            return advanceAlongArc(pose, std::tan(control.steering) / wheelbase, control.speed * time);
        }
    }  // namespace

    const char *toString(LocalPhase phase)
    {
        switch (phase)
        {
            case LocalPhase::ToPreGoal:
                return "to-pre-goal";
            case LocalPhase::ToBlock:
                return "to-block";
            case LocalPhase::Push:
                return "push";
            case LocalPhase::Release:
                return "release";
            case LocalPhase::Done:
                return "done";
        }
        return "?";
    }

    LocalController::LocalController(LocalControllerParameters parameters, PushingPhysics physics,
                                     Environment environment, std::vector<Block> allBlocks, std::vector<int> blocks)
        : parameters_(std::move(parameters)),
          physics_(std::move(physics)),
          environment_(std::move(environment)),
          allBlocks_(std::move(allBlocks))
    {
        const LocalControllerParameters &p = parameters_;
        require(positive(p.speed) && !p.speedFractions.empty(), "speed and speedFractions must be positive");
        for (double fraction : p.speedFractions)
            require(positive(fraction) && fraction <= 1.0, "speedFractions must lie in (0, 1]");
        require(p.steeringSamples >= 1, "steeringSamples must be at least 1");
        require(std::isfinite(p.reverseFraction) && p.reverseFraction >= 0.0 && p.reverseFraction <= 1.0,
                "reverseFraction must lie in [0, 1]");
        require(std::isfinite(p.yieldFactor) && p.yieldFactor >= 0.0, "yieldFactor must be non-negative");
        require(std::isfinite(p.recoveryTime) && p.recoveryTime >= 0.0, "recoveryTime must be non-negative");
        require(positive(p.freeSteeringLimit) && p.freeSteeringLimit < M_PI_2,
                "freeSteeringLimit must be in (0, pi/2)");
        require(positive(p.goalHorizon) && positive(p.maxTimeToCollision) && positive(p.predictionStep),
                "goalHorizon, maxTimeToCollision and predictionStep must be positive");
        require(p.goalHorizon / p.predictionStep <= 1e4 && p.maxTimeToCollision / p.predictionStep <= 1e4,
                "too many prediction steps");
        require(positive(p.waypointTolerance) && positive(p.contactTolerance) && positive(p.goalTolerance) &&
                    positive(p.lostDistance),
                "tolerances must be positive");
        for (int block : blocks)
        {
            require(block >= 0 && static_cast<std::size_t>(block) < allBlocks_.size(),
                    "block index " + std::to_string(block) + " out of range");
            // A block already on its goal needs no robot.
            if (!isAtGoal(allBlocks_[block]))
                blocks_.push_back(block);
        }
        phase_ = blocks_.empty() ? LocalPhase::Done : LocalPhase::ToPreGoal;
    }

    void LocalController::updatePhase(const Simulator &world, const Pose2 &pose)
    {
        for (int transitions = 0; transitions < 5 && phase_ != LocalPhase::Done; ++transitions)
        {
            const int block = blocks_[next_];
            const Block &target = allBlocks_[block];
            const Pose2 &where = world.blockPose(block);
            // The block is on the bumper when its near face touches the bumper within its width.
            const Pose2 inCar = relativePose(pose, where);
            const double gap = inCar.x - physics_.car.bumperAhead - 0.5 * target.size;
            const double onBumper = std::fabs(inCar.y) <= physics_.car.halfWidth ? std::fabs(gap) : INFINITY;
            approach_ = physics_.car.standoffPose(where, target.size);
            double along, lateral;
            axisOffsets(pose, along, lateral);
            const bool onAxis = std::fabs(lateral) <= parameters_.corridorHalfWidth &&
                                std::fabs(angleDifference(pose.yaw, approach_.yaw)) <= parameters_.headingTolerance &&
                                along <= 0.0 &&
                                along >= -(parameters_.preGoalDistance + 2.0 * parameters_.waypointTolerance);
            pushSteering_ = physics_.stableSteeringLimit(target.size);
            const LocalPhase before = phase_;
            switch (phase_)
            {
                case LocalPhase::ToPreGoal:
                {
                    // A car at lateral offset e from the axis merges onto it along two opposite arcs of the
                    // turning radius R within sqrt(4 R e - e^2) (2 R beyond e = 2 R): the pre-goal lies at
                    // least that far behind, so that it stays reachable from the side.
                    const double radius = physics_.car.wheelbase / std::tan(parameters_.freeSteeringLimit);
                    const double e = std::min(std::fabs(lateral), 2.0 * radius);
                    const double merge = std::sqrt(std::max(0.0, 4.0 * radius * e - e * e));
                    goal_ = offsetAlongHeading(approach_, -std::max(parameters_.preGoalDistance, merge));
                    if (onBumper <= parameters_.contactTolerance)
                        phase_ = LocalPhase::Push;
                    else if (distanceXY(pose, goal_) <= parameters_.waypointTolerance || onAxis)
                        phase_ = LocalPhase::ToBlock;
                    break;
                }
                case LocalPhase::ToBlock:
                    // Slightly beyond the contact pose, so that the car closes the gap to the block.
                    goal_ =
                        offsetAlongHeading(physics_.car.contactPose(where, target.size), parameters_.contactTolerance);
                    if (onBumper <= parameters_.contactTolerance)
                        phase_ = LocalPhase::Push;
                    else if (distanceXY(pose, goal_) >
                             parameters_.preGoalDistance + 3.0 * parameters_.waypointTolerance)
                        phase_ = LocalPhase::ToPreGoal;
                    break;
                case LocalPhase::Push:
                {
                    goal_ = target.goal;
                    const double error = distanceXY(where, target.goal);
                    // Passed the goal (within a centimetre): pushing on cannot bring the block nearer.
                    const bool passed = (target.goal.x - where.x) * std::cos(pose.yaw) +
                                            (target.goal.y - where.y) * std::sin(pose.yaw) <=
                                        0.01;
                    if (error <= parameters_.goalTolerance || (passed && error <= kBlockGoalTolerance))
                    {
                        phase_ = LocalPhase::Release;
                        releaseStart_ = pose;
                    }
                    else if (onBumper > parameters_.lostDistance)
                        phase_ = LocalPhase::ToPreGoal;
                    break;
                }
                case LocalPhase::Release:
                    if (distanceXY(pose, releaseStart_) >= parameters_.releaseDistance)
                    {
                        ++next_;
                        phase_ = next_ < blocks_.size() ? LocalPhase::ToPreGoal : LocalPhase::Done;
                    }
                    break;
                case LocalPhase::Done:
                    break;
            }
            if (phase_ == before)
                return;
        }
    }

    CarControl LocalController::computeControl(const Simulator &world, std::size_t robot, double /*scheduleTime*/,
                                               const std::vector<OtherRobotState> &others)
    {
        const CarControl control = chooseControl(world, robot, others);
        lastTime_ = world.time();
        if (control.speed != 0.0)
            stillSince_ = -1.0;
        else if (stillSince_ < 0.0)
            stillSince_ = lastTime_;
        return control;
    }

    std::vector<CarControl> LocalController::sampleControls(double limit, bool forward, bool reverse) const
    {
        const LocalControllerParameters &p = parameters_;
        std::vector<double> speeds;
        if (forward)
            for (double fraction : p.speedFractions)
                speeds.push_back(fraction * p.speed);
        if (reverse && p.reverseFraction > 0.0)
            speeds.push_back(-p.reverseFraction * p.speed);
        const unsigned samples = p.steeringSamples;
        std::vector<CarControl> controls;
        for (double speed : speeds)
            for (unsigned k = 0; k < samples; ++k)
                controls.push_back({speed, samples == 1 ? 0.0
                                                        : -limit + 2.0 * limit * static_cast<double>(k) /
                                                                       static_cast<double>(samples - 1)});
        return controls;
    }

    CarControl LocalController::bestControl(const Simulator &world, const Pose2 &pose, double limit,
                                            const std::vector<OtherRobotState> &others, double collisionWeight) const
    {
        CarControl best;
        double bestCost = score(world, pose, best, others, collisionWeight, INFINITY);
        for (const CarControl &control : sampleControls(limit, true, true))
        {
            const double penalty = control.speed < 0.0 ? parameters_.reverseWeight : 0.0;
            const double value = score(world, pose, control, others, collisionWeight, bestCost - penalty) + penalty;
            if (value < bestCost)
            {
                bestCost = value;
                best = control;
            }
        }
        return best;
    }

    CarControl LocalController::chooseControl(const Simulator &world, std::size_t robot,
                                              const std::vector<OtherRobotState> &others)
    {
        const LocalControllerParameters &p = parameters_;
        const Pose2 &pose = world.carPose(robot);
        const LocalPhase before = phase_;
        updatePhase(world, pose);
        if (phase_ != before)
            recoveryEnd_ = -1.0;
        if (phase_ == LocalPhase::Done)
            return {};
        if (phase_ == LocalPhase::Release)
            return {-0.5 * p.speed, 0.0};

        const double limit = phase_ == LocalPhase::ToPreGoal ? p.freeSteeringLimit : pushSteering_;
        const double collisionWeight = p.collisionWeight * (1.0 + p.yieldFactor * static_cast<double>(robot));
        const double now = world.time();
        const double radius = physics_.car.wheelbase / std::tan(limit);
        const double margin = p.waypointTolerance;
        if (recoveryEnd_ <= now)
        {
            const CarControl best = bestControl(world, pose, limit, others, collisionWeight);
            if (best.speed != 0.0 || phase_ == LocalPhase::Push || p.recoveryTime <= 0.0 ||
                turningClearance(pose, radius) >= margin)
                return best;
            // Standing still wins with the waypoint inside the turning circle, where no forward arc reaches it
            // and straight-line progress stays put for good. If standing still wins without the other robots
            // too, the robot waits for nothing: back out.
            if (bestControl(world, pose, limit, {}, collisionWeight).speed != 0.0)
                return best;
            recoveryEnd_ = now + p.recoveryTime;
        }
        // Backing out: the free reverse arc that brings the waypoint furthest out of the turning circle, until
        // it is out by the waypoint tolerance.
        if (turningClearance(pose, radius) < margin)
        {
            CarControl reverse;
            double clearance = -INFINITY;
            for (const CarControl &control : sampleControls(limit, false, true))
            {
                if (timeToCollision(world, pose, control, others) <= p.goalHorizon)
                    continue;
                const double value =
                    turningClearance(holdControl(pose, control, p.goalHorizon, physics_.car.wheelbase), radius);
                if (value > clearance)
                {
                    clearance = value;
                    reverse = control;
                }
            }
            if (clearance > -INFINITY)
                return reverse;
        }
        recoveryEnd_ = -1.0;
        return bestControl(world, pose, limit, others, collisionWeight);
    }

    double LocalController::turningClearance(const Pose2 &pose, double radius) const
    {
        const Pose2 inCar = relativePose(pose, goal_);
        const double side = inCar.y >= 0.0 ? radius : -radius;
        return std::hypot(inCar.x, inCar.y - side) - radius;
    }

    double LocalController::score(const Simulator &world, const Pose2 &pose, const CarControl &control,
                                  const std::vector<OtherRobotState> &others, double collisionWeight,
                                  double bound) const
    {
        const LocalControllerParameters &p = parameters_;
        const bool pushing = phase_ == LocalPhase::Push;
        const double blockSize = allBlocks_[blocks_[next_]].size;
        const double wheelbase = physics_.car.wheelbase;
        double progress = std::numeric_limits<double>::infinity();
        const auto steps = static_cast<unsigned>(std::ceil(p.goalHorizon / p.predictionStep - 1e-9));
        for (unsigned k = 0; k <= steps; ++k)
        {
            const double time = std::min(p.goalHorizon, k * p.predictionStep);
            const Pose2 at = holdControl(pose, control, time, wheelbase);
            const Pose2 point = pushing ? physics_.car.blockOnBumper(at, blockSize) : at;
            const double distance = distanceXY(point, goal_);
            double cost = distance + p.timeWeight * time;
            if (phase_ == LocalPhase::ToBlock)
            {
                double along, lateral;
                axisOffsets(at, along, lateral);
                cost += p.lateralWeight * std::fabs(lateral);
            }
            if (!pushing)
                cost += p.headingWeight * (1.0 - std::cos(angleDifference(at.yaw, goal_.yaw))) *
                        std::max(0.0, 1.0 - distance / p.headingRange);
            progress = std::min(progress, cost);
            if (control.speed == 0.0)
                break;
        }
        // The collision term is never negative: an arc whose progress alone loses needs no prediction.
        if (progress >= bound)
            return progress;
        const double ttc = timeToCollision(world, pose, control, others);
        const double collision =
            ttc < p.maxTimeToCollision
                ? collisionWeight * (1.0 / std::max(ttc, p.predictionStep) - 1.0 / p.maxTimeToCollision)
                : 0.0;
        return progress + collision;
    }

    void LocalController::axisOffsets(const Pose2 &pose, double &along, double &lateral) const
    {
        const double c = std::cos(approach_.yaw), s = std::sin(approach_.yaw);
        const double dx = pose.x - approach_.x, dy = pose.y - approach_.y;
        along = dx * c + dy * s;
        lateral = -dx * s + dy * c;
    }

    double LocalController::timeToCollision(const Simulator &world, const Pose2 &pose, const CarControl &control,
                                            const std::vector<OtherRobotState> &others) const
    {
        const LocalControllerParameters &p = parameters_;
        const CarGeometry &car = physics_.car;
        const double centreAhead = 0.5 * (car.bumperAhead - car.rearOverhang);
        const double robotThreshold = 2.0 * p.robotRadius + p.safetyRadius;
        const bool pushing = phase_ == LocalPhase::Push;
        const int own = blocks_[next_];
        const double ownSize = allBlocks_[own].size;
        // The block approached or carried is no obstacle, except on the way to the pre-goal.
        const int exempt = phase_ == LocalPhase::ToPreGoal ? -1 : own;
        const Footprint footprint = pushing ? Footprint::carrying(ownSize, car) : Footprint::planning(car);

        std::vector<double> previous(others.size());
        const Pose2 centre = offsetAlongHeading(pose, centreAhead);
        for (std::size_t o = 0; o < others.size(); ++o)
            previous[o] = distanceXY(centre, offsetAlongHeading(others[o].pose, centreAhead));
        const auto steps = static_cast<unsigned>(std::ceil(p.maxTimeToCollision / p.predictionStep - 1e-9));
        for (unsigned k = 1; k <= steps; ++k)
        {
            const double time = std::min(p.maxTimeToCollision, k * p.predictionStep);
            const Pose2 at = holdControl(pose, control, time, car.wheelbase);
            const Pose2 body = offsetAlongHeading(at, centreAhead);
            for (std::size_t o = 0; o < others.size(); ++o)
            {
                const Pose2 other = advanceAlongArc(others[o].pose, 0.0, others[o].speed * time);
                const double distance = distanceXY(body, offsetAlongHeading(other, centreAhead));
                // Robots already close only count while they keep closing in, so that a robot can back out.
                if (distance < robotThreshold && distance < previous[o])
                    return time;
                previous[o] = distance;
            }
            const Pose2 carried = car.blockOnBumper(at, ownSize);
            for (std::size_t j = 0; j < allBlocks_.size(); ++j)
            {
                if (static_cast<int>(j) == exempt)
                    continue;
                const Pose2 &block = world.blockPose(j);
                const double blockRadius = std::sqrt(0.5) * allBlocks_[j].size;
                if (distanceXY(body, block) < p.robotRadius + blockRadius ||
                    (pushing && distanceXY(carried, block) < blockRadius + std::sqrt(0.5) * ownSize))
                    return time;
            }
            if (footprintCollides(footprint, at, environment_))
                return time;
        }
        return std::numeric_limits<double>::infinity();
    }
}  // namespace ompl_pushr
