#include "ompl_pushr/validity/Footprint.h"

#include <algorithm>
#include <cmath>

namespace ompl_pushr
{
    double Footprint::boundingRadiusAboutAxle() const
    {
        return std::hypot(std::max(front, back), halfWidth);
    }

    OrientedBox Footprint::at(const Pose2 &pose) const
    {
        // The rectangle's centre sits (front - back) / 2 ahead of the rear axle.
        const double centerOffset = 0.5 * (front - back);
        return {pose.x + centerOffset * std::cos(pose.yaw), pose.y + centerOffset * std::sin(pose.yaw), pose.yaw,
                0.5 * (front + back), halfWidth};
    }
}  // namespace ompl_pushr
