#ifndef OMPL_PUSHR_ASSIGNMENT_ASSIGNMENT_RANKING_H
#define OMPL_PUSHR_ASSIGNMENT_ASSIGNMENT_RANKING_H

#include <cstddef>
#include <vector>

#include "ompl_pushr/assignment/ScenarioAssignment.h"

namespace ompl_pushr
{
    /** \brief One complete assignment of a scenario's blocks and its task-assignment cost. */
    struct RankedAssignment
    {
        std::vector<std::vector<int>> blocksOfRobot;  ///< per robot, its blocks in order
        /** \brief Sum over robots of the shortest grid distance along start -> block 1 -> goal 1 ->
            block 2 -> ... (the cost ECBS-TA's matching minimises, summed over rounds). */
        double cost{0.0};
    };

    /** \brief Every assignment of a small scenario with its cost, cheapest first (the paper's Fig. 7
        and its "manual TA" baseline). Assignments have the round structure of assignScenario(): each
        round gives min(robots, blocks left) blocks to distinct robots, so with n >= m they are the
        n! / (n - m)! ways to give each block its own robot, and with n < m each round picks which
        robots take which of the remaining blocks. Distances are shortest paths on
        scenarioGrid(scenario, options.cellSize); robots do not interact and blocks are no obstacles
        in this cost. Equal costs are ordered lexicographically by blocksOfRobot. Throws
        std::invalid_argument if a block cannot be reached or there would be more than
        \e maxAssignments assignments. */
    std::vector<RankedAssignment> rankAssignments(const Scenario &scenario, const AssignmentOptions &options = {},
                                                  std::size_t maxAssignments = 1000000);

    /** \brief The assignment ranked at the median: of the k assignments (cheapest first, ties in file
        order) the (floor(k/2)+1)-th, ranking[k / 2] (the upper median for an even count): the paper's
        "manual TA" (Sec. V-A). Throws std::invalid_argument for an empty ranking. */
    const RankedAssignment &medianAssignment(const std::vector<RankedAssignment> &ranking);
}  // namespace ompl_pushr

#endif
