#include "ompl_pushr/multirobot/PrioritizedPlanner.h"

#include "ompl_pushr/multirobot/PrioritizedSearch.h"

namespace ompl_pushr
{
    PrioritizedPlanner::PrioritizedPlanner(const ompl::base::SpaceInformationPtr &si)
        : MultiRobotPlanner(si, "Prioritized")
    {
    }

    MultiRobotSolution PrioritizedPlanner::plan(const MultiRobotProblem &problem, const CLCBSParameters &parameters,
                                                const ompl::base::PlannerTerminationCondition &ptc,
                                                InfeasibilityReason &reason)
    {
        PrioritizedSearch search(problem, parameters);
        MultiRobotSolution solution = search.solve(ptc);
        reason = search.infeasibilityReason();
        return solution;
    }
}  // namespace ompl_pushr
