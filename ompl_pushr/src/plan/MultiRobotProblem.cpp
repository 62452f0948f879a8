#include "ompl_pushr/multirobot/MultiRobotProblem.h"

namespace ompl_pushr
{
    const char *toString(PlanningStatus status)
    {
        switch (status)
        {
            case PlanningStatus::Solved:
                return "solved";
            case PlanningStatus::Approximate:
                return "approximate";
            case PlanningStatus::Timeout:
                return "timeout";
            case PlanningStatus::Infeasible:
                return "infeasible";
        }
        return "unknown";
    }
}  // namespace ompl_pushr
