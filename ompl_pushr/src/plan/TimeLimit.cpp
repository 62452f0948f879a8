#include "ompl_pushr/plan/TimeLimit.h"

namespace ompl_pushr
{
    ompl::base::PlannerTerminationCondition timeLimitCondition(double seconds)
    {
        if (isUnlimited(seconds))
            return ompl::base::plannerNonTerminatingCondition();
        if (!(seconds > 0.0))
            return ompl::base::plannerAlwaysTerminatingCondition();
        return ompl::base::timedPlannerTerminationCondition(seconds);
    }
}  // namespace ompl_pushr
