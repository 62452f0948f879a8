#ifndef OMPL_PUSHR_MULTIROBOT_DETAIL_STEERING_STEPS_H
#define OMPL_PUSHR_MULTIROBOT_DETAIL_STEERING_STEPS_H

#include <vector>

#include <ompl/base/State.h>

#include "PlanningTypes.h"

namespace ompl_pushr::detail
{
    /** \brief A steering curve piece in metres (negative = reverse) with its curvature. */
    struct ShotSegment
    {
        double curvature;
        double length;
    };

    /** \brief The steering curve of \e robot from \e from to \e to (SE(2) states) in pieces: Reeds-Shepp
        from OMPL, forward-only from shortestDubinsCurve() (OMPL 1.5.2's Dubins solver aborts on nearly
        straight pairs). Zero-length pieces are left out. Returns the piece count, or -1 when there is
        no curve. */
    int collectSegments(const RobotPlanningModel &robot, const ompl::base::State *from, const ompl::base::State *to,
                        ShotSegment (&segments)[5]);

    /** \brief The pieces driven from \e start in steps of at most \e stepLength, whole pieces each (so every
        step is one arc or one straight, which is what a trajectory point promises): \e poses[k] is where
        step k starts and \e motions[k] its motion (both cleared first). Returns the pose the last step
        ends at. */
    Pose2 splitIntoSteps(const ShotSegment *segments, int count, double stepLength, const Pose2 &start,
                         std::vector<Pose2> &poses, std::vector<ArcMotion> &motions);
}  // namespace ompl_pushr::detail

#endif
