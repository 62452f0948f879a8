#ifndef OMPL_PUSHR_MULTIROBOT_DETAIL_CONSTRAINT_TREE_SEARCH_H
#define OMPL_PUSHR_MULTIROBOT_DETAIL_CONSTRAINT_TREE_SEARCH_H

#include <memory>
#include <string>
#include <vector>

#include <ompl/base/PlannerTerminationCondition.h>

#include "PlanningContext.h"

namespace ompl_pushr::detail
{
    /** \brief How planning one group of robots ended. */
    struct GroupResult
    {
        enum class Status
        {
            Solved,
            Timeout,      ///< the termination condition fired
            MemoryLimit,  ///< the constraint tree outgrew CLCBSParameters::memoryLimitMB
            OutOfBudget,  ///< the search expanded as many nodes as it was allowed
            Failed        ///< no plan: see \e failedRobot / \e message
        };
        Status status{Status::Failed};
        std::vector<std::shared_ptr<const AgentPath>> paths;  ///< per group member, when solved
        std::string message;
        int failedRobot{-1};      ///< robot whose root search failed, -1 if the tree ran dry
        bool rootFailure{false};  ///< a robot found no path even before any constraint
        bool exhaustive{true};    ///< no low-level search stopped at its node limit
    };

    /** \brief Best-first conflict-based search over one group of robots: CL-CBS's high level.

        Robots outside the group are fixed: those planned before move as \e moving obstacles, those
        after are in \e obstacles (parked at their starts). The first conflict is the earliest time
        step at which two footprints overlap (swept between steps with checkBetweenSteps, else at the
        step instants), the lowest robot pair first. Each child forbids one of the two robots the
        other's footprint at the contact, from that step for constraintSteps more steps, and replans
        only that robot; children share every other path with their parent, and constraints are a
        persistent list shared along the tree. Ties: fewer conflicts, then the older node. Stops as
        Status::OutOfBudget after \e expansionBudget expansions (0 = no budget). */
    GroupResult searchConstraintTree(PlanningContext &context, const std::vector<int> &group,
                                     const StaticObstacleIndex &obstacles, const MovingObstacles &moving,
                                     std::size_t expansionBudget, const ompl::base::PlannerTerminationCondition &ptc);
}  // namespace ompl_pushr::detail

#endif
