#ifndef OMPL_PUSHR_PIPELINE_PRE_GOAL_SELECTION_H
#define OMPL_PUSHR_PIPELINE_PRE_GOAL_SELECTION_H

#include <optional>
#include <vector>

#include <ompl/base/PlannerTerminationCondition.h>

#include "ompl_pushr/pipeline/PushrPlannerParameters.h"
#include "ompl_pushr/pipeline/SegmentRequest.h"

namespace ompl_pushr
{
    /** \brief Sets the goals of a CL-CBS segment to pre-goals behind \e contacts (the poses where the straight
        final stretch ends) and returns each robot's straight length. The paper-faithful 0.5 m straight
        can force a pushing car (turning radius 1.69 m) into a loop or make the goal unreachable for
        the lattice search when the goal hugs a wall (ex5, ex6); so every robot alone tries the lengths
        from finalStraightLength down in steps of finalStraightStep, and keeps the longest whose solo
        duration (search plus straight) is within straightSlack of the fastest. */
    std::vector<double> selectPreGoals(SegmentRequest &request, const std::vector<std::optional<Pose2>> &contacts,
                                       const PushrPlannerParameters &p,
                                       const ompl::base::PlannerTerminationCondition &ptc);
}  // namespace ompl_pushr

#endif
