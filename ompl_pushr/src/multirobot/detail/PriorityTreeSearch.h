#ifndef OMPL_PUSHR_MULTIROBOT_DETAIL_PRIORITY_TREE_SEARCH_H
#define OMPL_PUSHR_MULTIROBOT_DETAIL_PRIORITY_TREE_SEARCH_H

#include "ConstraintTreeSearch.h"

namespace ompl_pushr::detail
{
    /** \brief Priority-based search over one group of robots (PBS: Ma, Harabor, Stuckey, Li, Koenig,
        "Searching with Consistent Prioritization for Multi-Agent Path Finding", AAAI 2019).

        Each node holds a partial order of the group's members and their paths; a robot's path avoids
        every robot above it for its whole path and, once arrived, parked at its goal. A node with a
        conflict between a and b gets two children, "a above b" and "b above a"; each replans b (or a)
        and every robot below it whose path now meets a robot above it, in topological order, and dies
        if one of them finds no path. Depth first, the cheaper child first. Where CBS needs a chain of
        short constraints to make one car wait at a door for the other, one ordering does it.
        Incomplete: a failure proves nothing. Stops as Status::OutOfBudget after \e nodeBudget
        expansions. Fixed robots outside the group are as in searchConstraintTree(). */
    GroupResult searchPriorityTree(PlanningContext &context, const std::vector<int> &group,
                                   const StaticObstacleIndex &obstacles, const MovingObstacles &moving,
                                   std::size_t nodeBudget, const ompl::base::PlannerTerminationCondition &ptc);
}  // namespace ompl_pushr::detail

#endif
