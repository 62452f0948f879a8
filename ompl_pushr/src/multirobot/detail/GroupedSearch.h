#ifndef OMPL_PUSHR_MULTIROBOT_DETAIL_GROUPED_SEARCH_H
#define OMPL_PUSHR_MULTIROBOT_DETAIL_GROUPED_SEARCH_H

#include <vector>

#include <ompl/base/PlannerTerminationCondition.h>

#include "PlanningContext.h"

namespace ompl_pushr::detail
{
    /** \brief Plans \e groups one after the other with the constraint-tree search: every group sees
        the groups before it as moving obstacles (parked at their goals forever) and the robots of the
        groups after it parked at their starts. With \e mergeOnFailure a group that finds no plan is
        merged with the group before it (the first one with the one after) and the merged group is
        planned again, down to one joint group. Checks the problem's endpoints first. */
    MultiRobotSolution runGroupedSearch(PlanningContext &context, std::vector<std::vector<int>> groups,
                                        bool mergeOnFailure, const ompl::base::PlannerTerminationCondition &ptc,
                                        InfeasibilityReason &reason);

    /** \brief How the robots are split into groups for runGroupedSearch. */
    struct GroupingPolicy
    {
        unsigned int batchSize{0};  ///< 0 = one joint group
        bool startsFirst{true};     ///< a robot whose start lies on another's goal goes first
        bool mergeOnFailure{false};
    };

    /** \brief Builds the planning context and runs runGroupedSearch. */
    MultiRobotSolution searchGroups(const MultiRobotProblem &problem, const CLCBSParameters &parameters,
                                    const char *who, const GroupingPolicy &grouping,
                                    const ompl::base::PlannerTerminationCondition &ptc, InfeasibilityReason &reason);
}  // namespace ompl_pushr::detail

#endif
