#include "SteeringSteps.h"

#include <algorithm>
#include <cmath>

#include <ompl/base/spaces/ReedsSheppStateSpace.h>

#include "ompl_pushr/state_spaces/DubinsCurve.h"

namespace ob = ompl::base;

namespace ompl_pushr::detail
{
    int collectSegments(const RobotPlanningModel &robot, const ob::State *from, const ob::State *to,
                        ShotSegment (&segments)[5])
    {
        int count = 0;
        const double radius = robot.turningRadius;
        if (robot.reedsShepp)
        {
            const auto *space = static_cast<const ob::ReedsSheppStateSpace *>(robot.steering.get());
            const ob::ReedsSheppStateSpace::ReedsSheppPath path = space->reedsShepp(from, to);
            for (int i = 0; i < 5; ++i)
            {
                const double length = path.length_[i] * radius;
                if (path.type_[i] == ob::ReedsSheppStateSpace::RS_NOP || std::abs(length) < 1e-9)
                    continue;
                const double curvature =
                    path.type_[i] == ob::ReedsSheppStateSpace::RS_LEFT
                        ? 1.0 / radius
                        : (path.type_[i] == ob::ReedsSheppStateSpace::RS_RIGHT ? -1.0 / radius : 0.0);
                segments[count++] = {curvature, length};
            }
        }
        else
        {
            const auto *a = from->as<ob::SE2StateSpace::StateType>();
            const auto *b = to->as<ob::SE2StateSpace::StateType>();
            const DubinsCurve curve =
                shortestDubinsCurve({a->getX(), a->getY(), a->getYaw()}, {b->getX(), b->getY(), b->getYaw()}, radius);
            if (!std::isfinite(curve.length()))
                return -1;
            for (const CurveSegment &segment : curve.segments(radius))
                if (std::abs(segment.length) >= 1e-9)
                    segments[count++] = {curvatureOf(segment.kind, radius), segment.length};
        }
        return count;
    }

    Pose2 splitIntoSteps(const ShotSegment *segments, int count, double stepLength, const Pose2 &start,
                         std::vector<Pose2> &poses, std::vector<ArcMotion> &motions)
    {
        poses.clear();
        motions.clear();
        Pose2 pose = start;
        for (int s = 0; s < count; ++s)
        {
            const double length = segments[s].length;
            const int pieces = std::max(1, static_cast<int>(std::ceil(std::abs(length) / stepLength - 1e-9)));
            const ArcMotion motion{segments[s].curvature, length / pieces};
            for (int k = 0; k < pieces; ++k)
            {
                poses.push_back(pose);
                motions.push_back(motion);
                pose = poseAlongArc(pose, motion, 1.0);
            }
        }
        return pose;
    }
}  // namespace ompl_pushr::detail
