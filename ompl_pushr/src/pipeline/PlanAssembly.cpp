#include "ompl_pushr/pipeline/PlanAssembly.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace ompl_pushr
{
    namespace
    {
        // Times on the plan clock are sums of step durations; points closer than this are one instant.
        constexpr double kSameInstant = 1e-9;

        /** Phases by what each robot does: the segment's phase while it still has motion ahead (waits
            in between included), Wait once it has arrived; with \e leadingReverseIsBackOff, BackOff for a
            reverse run the robot starts with (leaving the block it delivered). */
        void labelPhases(Trajectory &trajectory, Phase phase, bool leadingReverseIsBackOff)
        {
            std::size_t firstMotion = trajectory.size();
            std::size_t lastMotion = trajectory.size();
            for (std::size_t j = 0; j < trajectory.size(); ++j)
                if (trajectory[j].direction != Direction::Stopped)
                {
                    firstMotion = std::min(firstMotion, j);
                    lastMotion = j;
                }
            std::size_t backOffEnd = 0;  // one past the last BackOff point
            if (leadingReverseIsBackOff && firstMotion < trajectory.size() &&
                trajectory[firstMotion].direction == Direction::Reverse)
            {
                backOffEnd = firstMotion;
                while (backOffEnd < trajectory.size() && trajectory[backOffEnd].direction == Direction::Reverse)
                    ++backOffEnd;
            }
            for (std::size_t j = 0; j < trajectory.size(); ++j)
            {
                if (lastMotion == trajectory.size() || j > lastMotion)
                    trajectory[j].phase = Phase::Wait;
                else if (j >= firstMotion && j < backOffEnd)
                    trajectory[j].phase = Phase::BackOff;
                else
                    trajectory[j].phase = phase;
            }
        }

        /** A parking robot's whole motion leaves a spot the others need: BackOff. */
        void labelParking(Trajectory &trajectory)
        {
            for (TrajectoryPoint &point : trajectory)
                if (point.phase != Phase::Wait)
                    point.phase = Phase::BackOff;
        }
    }  // namespace

    PlanAssembly::PlanAssembly(const Scenario &scenario, Plan &plan) : plan_(plan)
    {
        for (const Robot &robot : scenario.robots)
            robotPoses_.push_back(robot.start);
        for (const Block &block : scenario.blocks)
            blockPoses_.push_back(block.start);
        plan_.trajectories.assign(robotPoses_.size(), {});
        for (std::size_t i = 0; i < robotPoses_.size(); ++i)
            plan_.trajectories[i].push_back({0.0, robotPoses_[i], Direction::Stopped, Phase::Wait});
    }

    PlanAssembly::Checkpoint PlanAssembly::checkpoint() const
    {
        return {plan_.trajectories, plan_.segments, robotPoses_, blockPoses_, clock_};
    }

    void PlanAssembly::restore(Checkpoint checkpoint)
    {
        plan_.trajectories = std::move(checkpoint.trajectories);
        plan_.segments = std::move(checkpoint.segments);
        robotPoses_ = std::move(checkpoint.robotPoses);
        blockPoses_ = std::move(checkpoint.blockPoses);
        clock_ = checkpoint.clock;
    }

    void PlanAssembly::append(SegmentRequest request, SegmentResult result)
    {
        for (std::size_t i = 0; i < result.trajectories.size(); ++i)
        {
            labelPhases(result.trajectories[i], request.phase, request.leadingReverseIsBackOff);
            if (i < request.parking.size() && request.parking[i])
                labelParking(result.trajectories[i]);
        }
        PlanSegment segment;
        segment.kind = request.kind;
        segment.round = request.round;
        segment.startTime = clock_;
        segment.duration = result.duration;
        segment.planner = result.planner;
        segment.problem = std::move(request.problem);
        for (std::size_t i = 0; i < robotPoses_.size(); ++i)
        {
            Trajectory &global = plan_.trajectories[i];
            for (TrajectoryPoint point : result.trajectories[i])
            {
                point.time += clock_;
                if (!global.empty() && std::fabs(global.back().time - point.time) < kSameInstant)
                    global.back() = point;  // the boundary instant now starts this segment's motion
                else
                    global.push_back(point);
            }
            robotPoses_[i] = global.back().pose;
        }
        clock_ += result.duration;
        plan_.segments.push_back(std::move(segment));
    }

    void PlanAssembly::finish()
    {
        plan_.makespan = clock_;
        for (Trajectory &trajectory : plan_.trajectories)
        {
            trajectory.back().direction = Direction::Stopped;
            trajectory.back().phase = Phase::Wait;
        }
    }
}  // namespace ompl_pushr
