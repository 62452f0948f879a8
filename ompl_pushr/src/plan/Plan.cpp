#include "ompl_pushr/plan/Plan.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "ompl_pushr/state_spaces/CarKinematics.h"

namespace ompl_pushr
{
    namespace
    {
        // Segment boundaries are sums of step durations; a microsecond absorbs their rounding.
        constexpr double kTimeSlack = 1e-6;

        std::string segmentLabel(const PlanSegment &segment)
        {
            return "round " + std::to_string(segment.round + 1) + " " + toString(segment.kind);
        }

        std::string formatSeconds(double seconds)
        {
            char buffer[32];
            std::snprintf(buffer, sizeof buffer, "%.3f s", seconds);
            return buffer;
        }

        /** The pose a fraction \e fraction of the way along the single car motion from a to b (a blend
            when the two poses are no car motion in the point's gear, which the plan checker reports). */
        Pose2 alongMotion(const TrajectoryPoint &a, const TrajectoryPoint &b, double fraction)
        {
            if (a.direction == Direction::Stopped)
                return a.pose;
            const std::optional<ArcMotion> arc =
                reconstructArc(a.pose, b.pose, a.direction == Direction::Forward, 1e-6);
            return arc ? poseAlongArc(a.pose, *arc, fraction) : blendPoses(a.pose, b.pose, fraction);
        }
    }  // namespace

    const char *toString(SegmentKind kind)
    {
        switch (kind)
        {
            case SegmentKind::Approach:
                return "approach";
            case SegmentKind::FinalApproach:
                return "final-approach";
            case SegmentKind::Push:
                return "push";
            case SegmentKind::FinalPush:
                return "final-push";
            case SegmentKind::Release:
                return "release";
        }
        return "unknown";
    }

    std::vector<Trajectory> Plan::segmentTrajectories(std::size_t index) const
    {
        const PlanSegment &segment = segments.at(index);
        const double begin = segment.startTime;
        const double end = segment.endTime();
        std::vector<Trajectory> result;
        result.reserve(trajectories.size());
        for (const Trajectory &trajectory : trajectories)
        {
            Trajectory local;
            for (const TrajectoryPoint &point : trajectory)
            {
                if (point.time < begin - kTimeSlack || point.time > end + kTimeSlack)
                    continue;
                TrajectoryPoint shifted = point;
                shifted.time = std::max(0.0, point.time - begin);
                local.push_back(shifted);
            }
            // The boundary point belongs to both segments; inside this one it ends the motion.
            if (!local.empty() && local.back().time >= segment.duration - kTimeSlack)
                local.back().direction = Direction::Stopped;
            result.push_back(std::move(local));
        }
        return result;
    }

    PlanValidationReport validatePlan(const Plan &plan, const PlanValidatorOptions &options)
    {
        PlanValidationReport merged;
        merged.valid = true;
        auto addViolation = [&](const std::string &text)
        {
            merged.valid = false;
            ++merged.violationCount;
            merged.countByKind[static_cast<std::size_t>(PlanViolationKind::MalformedPlan)]++;
            if (merged.violations.size() < options.maxReportedViolations)
                merged.violations.push_back(text);
        };

        if (plan.segments.empty())
            addViolation("the plan has no segments");
        double expectedStart = 0.0;
        for (std::size_t k = 0; k < plan.segments.size(); ++k)
        {
            const PlanSegment &segment = plan.segments[k];
            const std::string label = segmentLabel(segment);
            if (std::fabs(segment.startTime - expectedStart) > kTimeSlack)
                addViolation(label + ": starts at " + formatSeconds(segment.startTime) +
                             " instead of when the previous segment ends (" + formatSeconds(expectedStart) + ")");
            expectedStart = segment.endTime();
            if (segment.problem.robotCount() != plan.trajectories.size())
            {
                addViolation(label + ": its problem has " + std::to_string(segment.problem.robotCount()) +
                             " robots, the plan " + std::to_string(plan.trajectories.size()));
                continue;
            }

            const PlanValidationReport report = validatePlan(segment.problem, plan.segmentTrajectories(k), options);
            merged.minRobotDistance = std::min(merged.minRobotDistance, report.minRobotDistance);
            for (std::size_t kind = 0; kind < kPlanViolationKindCount; ++kind)
                merged.countByKind[kind] += report.countByKind[kind];
            merged.violationCount += report.violationCount;
            if (!report.valid)
                merged.valid = false;
            for (const std::string &violation : report.violations)
                if (merged.violations.size() < options.maxReportedViolations)
                    merged.violations.push_back(label + ": " + violation);
        }
        if (!plan.segments.empty() && std::fabs(expectedStart - plan.makespan) > kTimeSlack)
            addViolation("the segments end at " + formatSeconds(expectedStart) + ", the makespan is " +
                         formatSeconds(plan.makespan));
        for (std::size_t i = 0; i < plan.trajectories.size(); ++i)
            if (!plan.trajectories[i].empty() && plan.trajectories[i].back().time < plan.makespan - kTimeSlack)
                addViolation("robot " + std::to_string(i) + ": its trajectory ends before the makespan");
        return merged;
    }

    Pose2 poseAtTime(const Trajectory &trajectory, double time)
    {
        if (trajectory.empty())
            return {};
        if (time <= trajectory.front().time)
            return trajectory.front().pose;
        if (time >= trajectory.back().time)
            return trajectory.back().pose;
        const auto next = std::upper_bound(trajectory.begin(), trajectory.end(), time,
                                           [](double t, const TrajectoryPoint &point) { return t < point.time; });
        const TrajectoryPoint &b = *next;
        const TrajectoryPoint &a = *(next - 1);
        const double span = b.time - a.time;
        return alongMotion(a, b, span > 0.0 ? (time - a.time) / span : 1.0);
    }
}  // namespace ompl_pushr
