#include "ompl_pushr/pipeline/SegmentRequest.h"

#include <algorithm>
#include <cmath>

namespace ompl_pushr
{
    void SegmentRequest::setGoal(std::size_t i, const Pose2 &goal)
    {
        problem.goals[i] = goal;
        const Pose2 &start = problem.starts[i];
        moving[i] = distanceXY(goal, start) >= 1e-9 || std::fabs(angleDifference(goal.yaw, start.yaw)) >= 1e-9;
    }

    bool SegmentRequest::anyoneMoves() const
    {
        return std::any_of(moving.begin(), moving.end(), [](bool m) { return m; });
    }

    std::string SegmentRequest::label() const
    {
        return "round " + std::to_string(round + 1) + " " + toString(kind);
    }
}  // namespace ompl_pushr
