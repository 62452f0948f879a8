#include "ompl_pushr/plan/Plan.h"

#include <algorithm>
#include <cmath>

#include "ompl_pushr/state_spaces/CarKinematics.h"

namespace ompl_pushr
{
    namespace
    {
        // Segment boundaries are sums of step durations; a microsecond absorbs their rounding.
        constexpr double kTimeSlack = 1e-6;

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
