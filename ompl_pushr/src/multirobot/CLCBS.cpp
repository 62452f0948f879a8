#include "ompl_pushr/multirobot/CLCBS.h"

namespace ompl_pushr
{
    CLCBS::CLCBS(const ompl::base::SpaceInformationPtr &si) : MultiRobotPlanner(si, "CLCBS")
    {
        declareParam<unsigned int>("constraint_steps", this, &CLCBS::setConstraintSteps, &CLCBS::getConstraintSteps,
                                   "0:1:20");
        declareParam<unsigned int>("batch_size", this, &CLCBS::setBatchSize, &CLCBS::getBatchSize, "0:1:100");
        declareParam<double>("memory_limit_mb", this, &CLCBS::setMemoryLimit, &CLCBS::getMemoryLimit, "16.:16.:16384.");
        declareParam<unsigned int>("priority_after_expansions", this, &CLCBS::setPriorityAfterExpansions,
                                   &CLCBS::getPriorityAfterExpansions, "0:10:10000");
        declareParam<unsigned int>("priority_node_budget", this, &CLCBS::setPriorityNodeBudget,
                                   &CLCBS::getPriorityNodeBudget, "1:100:100000");
    }

    MultiRobotSolution CLCBS::plan(const MultiRobotProblem &problem, const CLCBSParameters &parameters,
                                   const ompl::base::PlannerTerminationCondition &ptc, InfeasibilityReason &reason)
    {
        CLCBSSearch search(problem, parameters);
        MultiRobotSolution solution = search.solve(ptc);
        reason = search.infeasibilityReason();
        return solution;
    }
}  // namespace ompl_pushr
