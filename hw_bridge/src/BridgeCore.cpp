#include "ompl_pushr/hw_bridge/BridgeCore.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <ompl/util/Console.h>

namespace ompl_pushr
{
    const char *toString(BridgeState state)
    {
        switch (state)
        {
            case BridgeState::WaitingForPoses:
                return "waiting-for-poses";
            case BridgeState::WaitingForStart:
                return "waiting-for-start";
            case BridgeState::Running:
                return "running";
            case BridgeState::Holding:
                return "holding";
            case BridgeState::EStopped:
                return "e-stopped";
            case BridgeState::Finished:
                return "finished";
            case BridgeState::Aborted:
                return "aborted";
        }
        return "unknown";
    }

    namespace
    {
        double clampMagnitude(double value, double limit)
        {
            return std::clamp(value, -limit, limit);
        }

        std::string format(const char *pattern, double a, double b = 0.0, double c = 0.0)
        {
            char buffer[256];
            std::snprintf(buffer, sizeof buffer, pattern, a, b, c);
            return buffer;
        }
    }  // namespace

    BridgeCore::BridgeCore(const BridgeConfig &config, const MPCParameters &mpc, Environment environment)
        : cars_(config.cars), safety_(config.safety), mpc_(mpc), environment_(std::move(environment))
    {
        if (cars_.empty())
            throw std::invalid_argument("BridgeCore: there are no cars");
        mpc_.validate();
        freeLibrary_ = TrackingMPC::makeLibrary(mpc_, false);
        pushLibrary_ = TrackingMPC::makeLibrary(mpc_, true);
        controllers_.reserve(cars_.size());
        for (std::size_t i = 0; i < cars_.size(); ++i)
            controllers_.emplace_back(mpc_, environment_, freeLibrary_, pushLibrary_);
        poses_.resize(cars_.size());
        poseTimes_.assign(cars_.size(), std::numeric_limits<double>::quiet_NaN());
        others_.resize(cars_.size() - 1);
        lastSpeeds_.assign(cars_.size(), 0.0);
    }

    void BridgeCore::setPlans(const std::vector<Trajectory> &plans)
    {
        if (plans.size() != cars_.size())
            throw std::invalid_argument("BridgeCore: " + std::to_string(plans.size()) + " plans for " +
                                        std::to_string(cars_.size()) + " cars");
        if (started_)
            throw std::logic_error("BridgeCore: the plans cannot change once started");
        TrackingMPC probe(mpc_, environment_, freeLibrary_, pushLibrary_);
        for (const Trajectory &plan : plans)
            probe.setPlan(plan);  // throws on a malformed plan
        plans_ = plans;
        planEnd_ = 0.0;
        for (const Trajectory &plan : plans_)
            planEnd_ = std::max(planEnd_, plan.back().time);
    }

    void BridgeCore::setPlanner(BridgePlanner planner)
    {
        planner_ = std::move(planner);
    }

    void BridgeCore::onPose(std::size_t car, const Pose2 &pose, double stamp, double arrival)
    {
        if (car >= cars_.size() || !std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.yaw) ||
            !std::isfinite(stamp) || !std::isfinite(arrival))
            return;
        const double offset = cars_[car].rearAxleOffset;
        poses_[car] = {pose.x - offset * std::cos(pose.yaw), pose.y - offset * std::sin(pose.yaw),
                       normalizeAngle(pose.yaw)};
        poseTimes_[car] = safety_.poseAgeFrom == PoseAgeSource::Stamp && stamp != 0.0 ? stamp : arrival;
    }

    void BridgeCore::onEStop(bool engaged)
    {
        if (engaged && !estop_)
            note("e-stop engaged: every car stopped");
        else if (!engaged && estop_)
            note("e-stop released: waiting for a start");
        estop_ = engaged;
        if (!engaged)
            return;
        running_ = false;
        startRequested_ = false;
        scheduleRan_ = false;
        if (allArrived_ && state_ != BridgeState::Finished && state_ != BridgeState::Aborted)
        {
            state_ = BridgeState::EStopped;
            setZero();
        }
    }

    void BridgeCore::onStart()
    {
        // A start is an operator's decision about the situation now: one given before every pose arrived or
        // while the e-stop is engaged is void, not kept for later.
        if (!allArrived_ || estop_)
        {
            note(!allArrived_ ? "start ignored: not every car's pose has arrived"
                              : "start ignored: the e-stop is engaged");
            return;
        }
        startRequested_ = true;
    }

    bool BridgeCore::isFresh(std::size_t car, double now) const
    {
        // 1 us of slack: a pose exactly poseTimeout old is fresh whatever the rounding of the clock's seconds.
        constexpr double kSlack = 1e-6;
        const double age = now - poseTimes_[car];
        return std::isfinite(age) && std::fabs(age) <= safety_.poseTimeout + kSlack;
    }

    const std::vector<CarControl> &BridgeCore::tick(double now)
    {
        step(now);
        for (std::size_t i = 0; i < cars_.size(); ++i)
            lastSpeeds_[i] = i < output_.size() ? output_[i].speed : 0.0;
        return output_;
    }

    void BridgeCore::step(double now)
    {
        staleCars_.clear();
        for (std::size_t i = 0; i < cars_.size(); ++i)
            if (!isFresh(i, now))
                staleCars_.push_back(i);
        if (!allArrived_)
        {
            allArrived_ = std::none_of(poseTimes_.begin(), poseTimes_.end(), [](double t) { return std::isnan(t); });
            if (!allArrived_)
            {
                output_.clear();
                return;
            }
            state_ = estop_ ? BridgeState::EStopped : BridgeState::WaitingForStart;
            note("every car's pose has arrived");
        }
        const bool scheduleRan = scheduleRan_;
        scheduleRan_ = false;
        setZero();
        if (state_ == BridgeState::Finished || state_ == BridgeState::Aborted)
        {
            if (now - endTime_ > safety_.finalZeroDuration)
                output_.clear();
            return;
        }
        if (estop_)
        {
            state_ = BridgeState::EStopped;
            return;
        }
        if (!running_ && !startIfRequested())
        {
            state_ = BridgeState::WaitingForStart;
            return;
        }
        if (!staleCars_.empty())
        {
            if (state_ != BridgeState::Holding)
                note("holding: the pose of " + cars_[staleCars_.front()].name + " is stale" +
                     format(" (schedule held at %.2f s)", scheduleTime_));
            state_ = BridgeState::Holding;
            return;
        }
        runSchedule(now, scheduleRan);
    }

    bool BridgeCore::startIfRequested()
    {
        const bool requested = startRequested_ || (!safety_.waitForStart && !started_);
        startRequested_ = false;
        if (!requested)
            return false;
        if (!staleCars_.empty())
        {
            note("start refused: the pose of " + cars_[staleCars_.front()].name + " is stale");
            return false;
        }
        return tryStart();
    }

    void BridgeCore::runSchedule(double now, bool scheduleRan)
    {
        if (state_ == BridgeState::Holding)
            note(format("resuming the schedule at %.2f s", scheduleTime_));
        if (scheduleRan)
            scheduleTime_ += std::max(0.0, now - lastTick_);
        lastTick_ = now;
        scheduleRan_ = true;
        state_ = BridgeState::Running;
        drive();
        const bool finished = std::all_of(controllers_.begin(), controllers_.end(),
                                          [](const TrackingMPC &mpc) { return mpc.isFinished(); });
        if (finished || scheduleTime_ > planEnd_ + safety_.timeSlack)
        {
            state_ = finished ? BridgeState::Finished : BridgeState::Aborted;
            endTime_ = now;
            note(finished ? format("finished: every car reached its plan's end at %.2f s", scheduleTime_)
                          : format("aborted: a car has not finished %.1f s after the plan's end (%.2f s)",
                                   safety_.timeSlack, planEnd_));
            setZero();
        }
    }

    bool BridgeCore::tryStart()
    {
        if (!started_)
        {
            if (plans_.empty() && planner_)
            {
                try
                {
                    setPlans(planner_(poses_));
                }
                catch (const std::exception &error)
                {
                    note(std::string("start refused: planning from the cars' poses failed: ") + error.what());
                    return false;
                }
            }
            if (plans_.empty())
            {
                note("start refused: there is no plan");
                return false;
            }
            for (std::size_t i = 0; i < cars_.size(); ++i)
            {
                const Pose2 &start = plans_[i].front().pose;
                const double distance = distanceXY(poses_[i], start);
                const double turn = std::fabs(normalizeAngle(poses_[i].yaw - start.yaw));
                if (distance > safety_.startPositionTolerance || turn > safety_.startYawTolerance)
                {
                    note("start refused: " + cars_[i].name +
                         format(" is %.2f m and %.2f rad from its plan's start (tolerances %.2f m", distance, turn,
                                safety_.startPositionTolerance) +
                         format(", %.2f rad)", safety_.startYawTolerance));
                    return false;
                }
            }
            for (std::size_t i = 0; i < cars_.size(); ++i)
                controllers_[i].setPlan(plans_[i]);
            started_ = true;
            scheduleTime_ = 0.0;
            note("started: " + std::to_string(cars_.size()) + " cars" + format(", plan makespan %.2f s", planEnd_));
        }
        else
            note(format("resumed after the e-stop at %.2f s of the schedule", scheduleTime_));
        running_ = true;
        return true;
    }

    void BridgeCore::drive()
    {
        for (std::size_t i = 0; i < cars_.size(); ++i)
        {
            std::size_t k = 0;
            for (std::size_t o = 0; o < cars_.size(); ++o)
                if (o != i)
                    others_[k++] = {poses_[o], lastSpeeds_[o]};
            const CarControl control = controllers_[i].computeControl(poses_[i], scheduleTime_, others_);
            if (!std::isfinite(control.speed) || !std::isfinite(control.steering))
            {
                note("car " + cars_[i].name + ": the MPC returned a non-finite command; sending zero");
                continue;
            }
            output_[i] = {clampMagnitude(control.speed, safety_.maxSpeed),
                          clampMagnitude(control.steering, safety_.maxSteering)};
        }
    }

    void BridgeCore::setZero()
    {
        output_.assign(cars_.size(), CarControl{});
    }

    void BridgeCore::note(const std::string &message)
    {
        if (message == message_)
            return;  // the same event again (a refused automatic start, each period): said once
        message_ = message;
        ++messageCount_;
    }
}  // namespace ompl_pushr
