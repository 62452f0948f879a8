#ifndef OMPL_PUSHR_PIPELINE_SEGMENT_PLANNERS_H
#define OMPL_PUSHR_PIPELINE_SEGMENT_PLANNERS_H

#include <string>
#include <vector>

#include <ompl/base/PlannerTerminationCondition.h>

#include "ompl_pushr/pipeline/SegmentRequest.h"

namespace ompl_pushr
{
    /** \brief A planned segment: one trajectory per robot on the segment's own clock (t = 0 at its start),
        all as long as the segment. */
    struct SegmentResult
    {
        PlanningStatus status{PlanningStatus::Solved};
        std::string message;
        /** \brief "straight", "CL-CBS" or "prioritized". */
        std::string planner;
        std::vector<Trajectory> trajectories;
        double duration{0.0};
    };

    /** \brief The straight drive of every moving robot from its start to its goal, forwards or (when the
        goal lies behind) in reverse, in steps of the problem's step length, all at the same speed and
        starting together. Not checked: validate it with validatePlan(request.problem, ...). */
    SegmentResult planStraightSegment(const SegmentRequest &request);

    /** \brief CL-CBS over the moving robots within \e ptc; the others are box obstacles of their footprint
        and wait. */
    SegmentResult planSegmentWithCLCBS(const SegmentRequest &request,
                                       const ompl::base::PlannerTerminationCondition &ptc);

    /** \brief A few priority orders of the moving robots for planSegmentPrioritized(), without repeats: the
        robots' order, its reverse, the longest drive first and the shortest first. */
    std::vector<std::vector<std::size_t>> priorityOrders(const SegmentRequest &request);

    /** \brief Prioritized planning (PrioritizedSearch) of the moving robots in \e order (robot indices of the
        request) within \e ptc: fast and incomplete, a fallback for segments whose joint search runs long. */
    SegmentResult planSegmentPrioritized(const SegmentRequest &request, const std::vector<std::size_t> &order,
                                         const ompl::base::PlannerTerminationCondition &ptc);

    /** \brief How long robot \e i alone needs to reach \e goal in the segment's world (the robots that stay
        put are obstacles, the other movers ignored), with \e parameters within \e ptc; infinity if it
        cannot. */
    double soloDuration(const SegmentRequest &request, std::size_t i, const Pose2 &goal,
                        const CLCBSParameters &parameters, const ompl::base::PlannerTerminationCondition &ptc);

    /** \brief A robot that waits at \e pose for \e duration seconds. */
    Trajectory waitingTrajectory(const Pose2 &pose, double duration);
}  // namespace ompl_pushr

#endif
