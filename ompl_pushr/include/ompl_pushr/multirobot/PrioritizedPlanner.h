#ifndef OMPL_PUSHR_MULTIROBOT_PRIORITIZED_PLANNER_H
#define OMPL_PUSHR_MULTIROBOT_PRIORITIZED_PLANNER_H

#include "ompl_pushr/multirobot/MultiRobotPlanner.h"

namespace ompl_pushr
{
    OMPL_CLASS_FORWARD(PrioritizedPlanner);

    /**
       @anchor gPrioritizedPlanner
       @par Short description
       Prioritized planning on CL-CBS's space-time hybrid A*: the robots are planned one at a time,
       each avoiding the robots planned before it (moving, then parked at their goals for good) and
       those after it (parked at their starts). A robot whose start overlaps another's goal is planned
       first. Fast and incomplete: a baseline for CLCBS. It runs on a MultiRobotStateSpace; see
       MultiRobotPlanner for the outputs and statuses.
       @par External documentation
       M. Erdmann, T. Lozano-Perez, On multiple moving objects, Algorithmica 2, 1987.
       [[DOI]](https://doi.org/10.1007/BF01840371)
    */
    class PrioritizedPlanner : public MultiRobotPlanner
    {
    public:
        explicit PrioritizedPlanner(const ompl::base::SpaceInformationPtr &si);
        ~PrioritizedPlanner() override = default;

    protected:
        MultiRobotSolution plan(const MultiRobotProblem &problem, const CLCBSParameters &parameters,
                                const ompl::base::PlannerTerminationCondition &ptc,
                                InfeasibilityReason &reason) override;
    };
}  // namespace ompl_pushr

#endif
