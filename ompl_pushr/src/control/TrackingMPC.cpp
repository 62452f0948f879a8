#include "ompl_pushr/control/TrackingMPC.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace ompl_pushr
{
    namespace
    {
        /** Extra arc length beyond the rollouts' reach searched for a rollout pose's nearest plan sample, so
            that poses slightly ahead of the reference still project onto the plan, not onto the window's end. */
        constexpr double kWindowSlack = 0.1;

        /** A stop the schedule has just reached still counts as ahead (metres). */
        constexpr double kStopSlack = 1e-6;

        void requireMatches(const ControlLibraryPtr &library, const ControlLibrary::Parameters &expected,
                            const char *which)
        {
            if (!library)
                throw std::invalid_argument(std::string("TrackingMPC: the ") + which + " library is missing");
            const ControlLibrary::Parameters &p = library->getParameters();
            if (p.size != expected.size || p.horizonSteps != expected.horizonSteps ||
                p.stepDuration != expected.stepDuration || p.steeringLevels != expected.steeringLevels ||
                p.steeringBlocks != expected.steeringBlocks || p.steeringLimit != expected.steeringLimit ||
                p.speed != expected.speed || p.wheelbase != expected.wheelbase)
                throw std::invalid_argument(std::string("TrackingMPC: the ") + which +
                                            " library was not made from these parameters");
        }

    }  // namespace

    const char *toString(TrackingState state)
    {
        switch (state)
        {
            case TrackingState::NoPlan:
                return "no-plan";
            case TrackingState::Tracking:
                return "tracking";
            case TrackingState::Finished:
                return "finished";
        }
        return "unknown";
    }

    ControlLibrary::Parameters TrackingMPC::libraryParameters(const MPCParameters &parameters, bool pushing)
    {
        ControlLibrary::Parameters library;
        library.size = parameters.rolloutCount;
        library.horizonSteps = parameters.horizonSteps;
        library.stepDuration = parameters.stepDuration;
        library.steeringLevels = parameters.steeringLevels;
        library.steeringBlocks = parameters.steeringBlocks;
        library.steeringLimit = parameters.steeringLimit(pushing);
        library.speed = parameters.speed;
        library.wheelbase = parameters.physics.car.wheelbase;
        return library;
    }

    ControlLibraryPtr TrackingMPC::makeLibrary(const MPCParameters &parameters, bool pushing)
    {
        parameters.validate();
        return std::make_shared<ControlLibrary>(libraryParameters(parameters, pushing));
    }

    TrackingMPC::TrackingMPC(const MPCParameters &parameters, Environment environment)
        : TrackingMPC(parameters, std::move(environment), makeLibrary(parameters, false), makeLibrary(parameters, true))
    {
    }

    TrackingMPC::TrackingMPC(const MPCParameters &parameters, Environment environment, ControlLibraryPtr freeLibrary,
                             ControlLibraryPtr pushLibrary)
        : parameters_(parameters),
          environment_(std::move(environment)),
          freeLibrary_(std::move(freeLibrary)),
          pushLibrary_(std::move(pushLibrary))
    {
        parameters_.validate();
        requireMatches(freeLibrary_, libraryParameters(parameters_, false), "free");
        requireMatches(pushLibrary_, libraryParameters(parameters_, true), "push");
        for (const OrientedBox &box : environment_.boxObstacles)
            obstacleFrames_.push_back(makeBoxFrame(box));
        const std::size_t count = parameters_.rolloutCount;
        rolloutPoses_.resize(count * parameters_.horizonSteps);
        costs_.resize(count);
        feasibleSteps_.resize(count);
        stopArcLength_.resize(parameters_.horizonSteps);
    }

    void TrackingMPC::setPlan(const Trajectory &plan)
    {
        path_ = ReferencePath(plan, parameters_.sampleSpacing);
        run_ = 0;
        progress_ = 0;
        status_ = TrackingStatus{};
        status_.state = TrackingState::Tracking;
        status_.planLength = path_.length();
        status_.reference = path_.pose(0);
        status_.gear = path_.runs().front().gear;
    }

    void TrackingMPC::clearPlan()
    {
        path_ = ReferencePath();
        run_ = 0;
        progress_ = 0;
        status_ = TrackingStatus{};
    }

    bool TrackingMPC::isFeasible(const BoxFrame &box, const Pose2 &pose) const
    {
        if (!satisfiesBoundsPolicy(box, pose, environment_))
            return false;
        if (!parameters_.avoidObstacles)
            return true;
        for (const BoxFrame &obstacle : obstacleFrames_)
            if (!boundingCirclesDisjoint(box, obstacle) && overlaps(box, obstacle))
                return false;
        for (const Circle &circle : environment_.circleObstacles)
            if (overlaps(box, circle))
                return false;
        return true;
    }

    bool TrackingMPC::meetsOther(const BoxFrame &box, unsigned step, unsigned yieldSteps, std::size_t otherCount) const
    {
        for (std::size_t o = 0; o < otherCount; ++o)
        {
            const BoxFrame &other = predictedBodies_[o * yieldSteps + step];
            if (!boundingCirclesDisjoint(box, other) && overlaps(box, other))
                return true;
        }
        return false;
    }

    void TrackingMPC::updateProgress(const Pose2 &pose)
    {
        const auto &runs = path_.runs();
        while (true)
        {
            const ReferencePath::Run &run = runs[run_];
            const double searchEnd = path_.sample(progress_).arcLength + parameters_.progressWindow;
            const std::size_t last = path_.sampleAtArcLength(searchEnd, progress_, run.last);
            progress_ = path_.nearestSample(pose.x, pose.y, progress_, last);

            const ReferencePath::Sample &end = path_.sample(run.last);
            const bool finalRun = run_ + 1 == runs.size();
            const double tolerance = finalRun ? parameters_.goalTolerance : parameters_.gearSwitchTolerance;
            // Only once the progress point has (nearly) reached the end: a path that doubles back must not
            // end the run early by passing near or "beyond" its end.
            if (end.arcLength - path_.sample(progress_).arcLength > tolerance + 2.0 * parameters_.sampleSpacing)
                return;
            const double dx = pose.x - end.x;
            const double dy = pose.y - end.y;
            const double passed = run.gear * (dx * end.cosYaw + dy * end.sinYaw);
            if (dx * dx + dy * dy > tolerance * tolerance && passed < 0.0)
                return;
            if (finalRun)
            {
                progress_ = run.last;
                status_.state = TrackingState::Finished;
                return;
            }
            ++run_;
            progress_ = runs[run_].first;
        }
    }

    bool TrackingMPC::changesGearBeforeBlockedCusp(const Pose2 &pose)
    {
        const auto &runs = path_.runs();
        if (run_ + 1 >= runs.size())
            return false;
        const ReferencePath::Sample &cusp = path_.sample(runs[run_].last);
        if (std::hypot(pose.x - cusp.x, pose.y - cusp.y) > parameters_.blockedCuspTolerance)
            return false;
        const unsigned steps = parameters_.horizonSteps;
        for (std::size_t k = 0; k < feasibleSteps_.size(); ++k)
            if (k != ControlLibrary::stopIndex() && feasibleSteps_[k] == steps)
                return false;
        ++run_;
        progress_ = runs[run_].first;
        return true;
    }

    CarControl TrackingMPC::computeControl(const Pose2 &pose, double time, const std::vector<OtherRobotState> &others)
    {
        if (status_.state != TrackingState::Tracking)
            return {};
        updateProgress(pose);
        const ReferencePath::Sample &progressSample = path_.sample(progress_);
        status_.progress = progressSample.arcLength;
        status_.offPlanDistance = std::hypot(pose.x - progressSample.x, pose.y - progressSample.y);
        status_.scheduleLag = path_.scheduledArcLength(time) - progressSample.arcLength;
        if (status_.state == TrackingState::Finished)
        {
            status_.rollout = ControlLibrary::stopIndex();
            status_.cost = 0.0;
            status_.feasible = true;
            return {};
        }

        const unsigned steps = parameters_.horizonSteps;
        const double dt = parameters_.stepDuration;
        const ReferencePath::Run &run = path_.runs()[run_];
        const int gear = run.gear;
        const double runEnd = path_.sample(run.last).arcLength;

        // Reference point. The carrying footprint is in force if the plan pushes anywhere up to it, the push
        // steering only once the push is pushSteeringLead away.
        const double referenceArc = std::min(progressSample.arcLength + parameters_.lookAheadDistance, runEnd);
        const std::size_t referenceIndex = path_.sampleAtArcLength(referenceArc, progress_, run.last);
        const ReferencePath::Sample &reference = path_.sample(referenceIndex);
        const double leadArc =
            progressSample.arcLength + std::min(parameters_.pushSteeringLead, parameters_.lookAheadDistance);
        bool pushAhead = false;
        bool pushing = false;
        for (std::size_t i = progress_; i <= referenceIndex && !pushAhead; ++i)
            if (path_.sample(i).phase == Phase::Push)
            {
                pushAhead = true;
                pushing = path_.sample(i).arcLength <= leadArc + 1e-9;
            }
        const ControlLibrary &library = pushing ? *pushLibrary_ : *freeLibrary_;
        const Footprint footprint = parameters_.footprint(pushAhead);

        // The rollouts reach at most v N dt; beyond that (and the reference) the plan is irrelevant.
        const double reach = std::max(parameters_.lookAheadDistance, parameters_.speed * steps * dt);
        const std::size_t windowLast =
            path_.sampleAtArcLength(progressSample.arcLength + reach + kWindowSlack, progress_, run.last);

        // Where a rollout stops in step j: the plan's next stop (a wait the plan has not left when the step
        // begins, a cusp or the goal), so that a robot leaves a wait only once the plan does.
        for (unsigned j = 0; j < steps; ++j)
        {
            const double stepStart = time + j * dt - parameters_.timingOffset;
            const double scheduled = std::min(path_.scheduledArcLength(stepStart), runEnd);
            stopArcLength_[j] = std::min(path_.nextStop(scheduled - kStopSlack, stepStart), runEnd);
        }

        // The others, straight along their heading at their current speed.
        const std::size_t otherCount = others.size();
        if (predictedX_.size() < otherCount * steps)
        {
            predictedX_.resize(otherCount * steps);
            predictedY_.resize(otherCount * steps);
        }
        for (std::size_t o = 0; o < otherCount; ++o)
        {
            const double vx = others[o].speed * std::cos(others[o].pose.yaw);
            const double vy = others[o].speed * std::sin(others[o].pose.yaw);
            for (unsigned j = 0; j < steps; ++j)
            {
                const double t = (j + 1) * dt;
                predictedX_[o * steps + j] = others[o].pose.x + vx * t;
                predictedY_[o * steps + j] = others[o].pose.y + vy * t;
            }
        }
        const unsigned yieldSteps = parameters_.yieldToOthers ? std::min(parameters_.yieldSteps, steps) : 0u;
        if (predictedBodies_.size() < otherCount * yieldSteps)
            predictedBodies_.resize(otherCount * yieldSteps);
        // Bodies, not the padded footprints: a plan keeps the padded footprints apart, so a robot on its plan
        // never yields.
        const Footprint body = Footprint::body(parameters_.physics.car);
        const Footprint otherBody = body.inflated(parameters_.yieldClearance);
        for (std::size_t o = 0; o < otherCount; ++o)
        {
            const double c = std::cos(others[o].pose.yaw), s = std::sin(others[o].pose.yaw);
            for (unsigned j = 0; j < yieldSteps; ++j)
                predictedBodies_[o * yieldSteps + j] =
                    makeBoxFrame(otherBody, predictedX_[o * steps + j], predictedY_[o * steps + j], c, s);
        }

        const double cosYaw = std::cos(pose.yaw);
        const double sinYaw = std::sin(pose.yaw);
        const double cutoffSquared = parameters_.collisionCutoff * parameters_.collisionCutoff;
        const bool alongPath = parameters_.crossTrackModel == CrossTrackModel::Path;

        // Lateral offset and arc length of a point in the plan's frame at its nearest sample (or on the
        // reference line). Consecutive rollout poses are near each other on the plan, so each search starts
        // where the last one ended.
        std::size_t nearestHint = progress_;
        auto project = [&](double x, double y, double &lateral, double &arc)
        {
            if (alongPath)
                nearestHint = path_.descendToNearest(x, y, nearestHint, progress_, windowLast);
            const ReferencePath::Sample &s = alongPath ? path_.sample(nearestHint) : reference;
            const double dx = x - s.x;
            const double dy = y - s.y;
            lateral = std::fabs(dy * s.cosYaw - dx * s.sinYaw);
            arc = s.arcLength + gear * (dx * s.cosYaw + dy * s.sinYaw);
        };
        double currentLateral, currentArc;
        project(pose.x, pose.y, currentLateral, currentArc);
        const std::size_t currentNearest = nearestHint;

        const std::size_t count = library.size();
        std::size_t best = ControlLibrary::stopIndex();
        double bestCost = std::numeric_limits<double>::infinity();
        unsigned bestSteps = 0;
        for (std::size_t k = 0; k < count; ++k)
        {
            double crossTrack = 0.0;
            double timing = 0.0;
            double proximity = 0.0;
            unsigned feasibleSteps = steps;
            // The rollout drives at v until it reaches the plan's next stop, where it stands (the receding
            // horizon starts it again when the schedule moves on): without this a constant-speed rollout
            // would be charged for overshooting a wait or the goal, and the robot would stop short of it.
            bool standing = false;
            nearestHint = currentNearest;
            double lastX = pose.x, lastY = pose.y, lastYaw = pose.yaw, lastLateral = currentLateral,
                   lastArc = currentArc;
            for (unsigned j = 0; j < steps; ++j)
            {
                if (!standing)
                {
                    // The library's forward rollout from the origin, mirrored for reverse, placed at the pose.
                    const Pose2 &local = library.rolloutPose(k, j);
                    const double localX = gear * local.x;
                    const double localCos = library.rolloutCos(k, j);
                    const double localSin = gear * library.rolloutSin(k, j);
                    const double x = pose.x + cosYaw * localX - sinYaw * local.y;
                    const double y = pose.y + sinYaw * localX + cosYaw * local.y;
                    const double stepCos = cosYaw * localCos - sinYaw * localSin;
                    const double stepSin = sinYaw * localCos + cosYaw * localSin;
                    // Left unnormalised here (lastRolloutPose() normalises): only x and y enter the cost.
                    const double yaw = pose.yaw + gear * local.yaw;
                    if (feasibleSteps == steps &&
                        (!isFeasible(makeBoxFrame(footprint, x, y, stepCos, stepSin), {x, y, yaw}) ||
                         (j < yieldSteps && !library.isStop(k) &&
                          meetsOther(makeBoxFrame(body, x, y, stepCos, stepSin), j, yieldSteps, otherCount))))
                        feasibleSteps = j;
                    double lateral, arc;
                    project(x, y, lateral, arc);
                    if (!library.isStop(k) && arc >= stopArcLength_[j])
                    {
                        // Stand where the rollout crosses the stop (or where it is, if already beyond).
                        const double fraction =
                            lastArc < stopArcLength_[j] ? (stopArcLength_[j] - lastArc) / (arc - lastArc) : 0.0;
                        lastX += fraction * (x - lastX);
                        lastY += fraction * (y - lastY);
                        lastLateral += fraction * (lateral - lastLateral);
                        lastArc += fraction * (arc - lastArc);
                        lastYaw = fraction > 0.0 ? yaw : lastYaw;
                        standing = true;
                    }
                    else
                    {
                        lastX = x;
                        lastY = y;
                        lastYaw = yaw;
                        lastLateral = lateral;
                        lastArc = arc;
                    }
                }
                rolloutPoses_[k * steps + j] = {lastX, lastY, lastYaw};
                crossTrack += lastLateral;
                // How late the rollout is where it stands at this step's time, in metres of plan at v.
                double arrival, departure;
                path_.scheduledTimes(lastArc, arrival, departure);
                const double stepTime = time + (j + 1) * dt - parameters_.timingOffset;
                const double lateness = stepTime < arrival ? stepTime - arrival : std::max(0.0, stepTime - departure);
                const double lag = parameters_.speed * lateness;
                timing += lag * lag;
                for (std::size_t o = 0; o < otherCount; ++o)
                {
                    const double dx = lastX - predictedX_[o * steps + j];
                    const double dy = lastY - predictedY_[o * steps + j];
                    const double squared = dx * dx + dy * dy;
                    if (squared <= cutoffSquared)
                        proximity += std::max(0.0, 2.0 - std::sqrt(squared) / parameters_.collisionScale);
                }
            }
            const double cost = parameters_.crossTrackWeight * crossTrack + parameters_.timingWeight * timing +
                                parameters_.collisionWeight * proximity;
            costs_[k] = cost;
            feasibleSteps_[k] = feasibleSteps;
            // Feasible sequences first; among infeasible ones (when no sequence is feasible) the one that
            // stays in the workspace longest.
            if (feasibleSteps > bestSteps || (feasibleSteps == bestSteps && cost < bestCost))
            {
                best = k;
                bestCost = cost;
                bestSteps = feasibleSteps;
            }
        }

        status_.reference = path_.pose(referenceIndex);
        status_.gear = gear;
        status_.pushing = pushing;
        status_.rollout = best;
        status_.cost = bestCost;
        status_.feasible = bestSteps == steps;
        if (library.isStop(best) && changesGearBeforeBlockedCusp(pose))
            return computeControl(pose, time, others);
        if (library.isStop(best))
            return {};
        return {gear * parameters_.speed, library.steering(best, 0)};
    }
}  // namespace ompl_pushr
