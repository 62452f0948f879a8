#ifndef OMPL_PUSHR_MULTIROBOT_PRIORITIZED_SEARCH_H
#define OMPL_PUSHR_MULTIROBOT_PRIORITIZED_SEARCH_H

#include <ompl/base/PlannerTerminationCondition.h>

#include "ompl_pushr/multirobot/CLCBSSearch.h"

namespace ompl_pushr
{
    /** \brief Prioritized planning (Erdmann and Lozano-Perez, 1987) on CL-CBS's low level: robots are
        planned one at a time, each treating the robots before it as moving obstacles (parked at their
        goals forever) and the robots after it as parked at their starts.

        The order is the robots' order, except that a robot whose start overlaps another robot's goal
        goes first (otherwise the other robot could never park). A baseline: fast, incomplete, no
        conflict resolution. CLCBSParameters::batchSize, constraintSteps and memoryLimitMB are unused. */
    class PrioritizedSearch
    {
    public:
        /** \brief Takes the problem and parameters; throws ompl::Exception on malformed input. */
        PrioritizedSearch(MultiRobotProblem problem, CLCBSParameters parameters = {});

        /** \brief Plans until solved, failed or \e ptc fires. */
        MultiRobotSolution solve(const ompl::base::PlannerTerminationCondition &ptc);

        /** \brief Plans with a wall-clock limit, seconds. */
        MultiRobotSolution solve(double timeLimit);

        /** \brief The reason behind the last Infeasible result. */
        InfeasibilityReason infeasibilityReason() const { return reason_; }

        /** \brief The problem being solved. */
        const MultiRobotProblem &problem() const { return problem_; }

        /** \brief The parameters in use. */
        const CLCBSParameters &parameters() const { return parameters_; }

    private:
        MultiRobotProblem problem_;
        CLCBSParameters parameters_;
        InfeasibilityReason reason_{InfeasibilityReason::None};
    };
}  // namespace ompl_pushr

#endif
