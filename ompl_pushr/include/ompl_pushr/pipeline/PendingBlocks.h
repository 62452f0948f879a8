#ifndef OMPL_PUSHR_PIPELINE_PENDING_BLOCKS_H
#define OMPL_PUSHR_PIPELINE_PENDING_BLOCKS_H

#include <vector>

#include "ompl_pushr/plan/Plan.h"
#include "ompl_pushr/scenario/Scenario.h"

namespace ompl_pushr
{
    /** \brief The part of a scenario that still needs planning. A block that starts on its goal
        (isAtGoal()) is already delivered: no robot is assigned to it, and it stays where it is as a
        static box obstacle for everyone. */
    struct PendingScenario
    {
        /** \brief The scenario with only the blocks still to move (in their original order), the
            delivered ones added to its box obstacles, and its given assignment (format A) without them. */
        Scenario scenario;
        /** \brief originalBlock[j]: the index in the full scenario of block j of \e scenario. */
        std::vector<int> originalBlock;
        /** \brief The full scenario's blocks that start on their goals. */
        std::vector<int> delivered;
    };

    /** \brief Splits off the blocks that start on their goals (within \e tolerance, metres). */
    PendingScenario pendingBlocks(const Scenario &scenario, double tolerance = kBlockGoalTolerance);

    /** \brief A plan of pending.scenario as a plan of the full scenario: its rounds and blocksOfRobot
        name the full scenario's blocks. */
    Plan withOriginalBlocks(Plan plan, const PendingScenario &pending);

    /** \brief The plan of a scenario whose blocks all start on their goals: solved and valid, every
        robot stays where it is, makespan 0, no rounds and no segments. */
    Plan nothingToMovePlan(const Scenario &scenario);
}  // namespace ompl_pushr

#endif
