// Private to the assignment library: ECBS-TA's high-level conflict detection and counting.
#ifndef OMPL_PUSHR_ASSIGNMENT_SRC_CONFLICT_DETECTION_H
#define OMPL_PUSHR_ASSIGNMENT_SRC_CONFLICT_DETECTION_H

#include <optional>
#include <vector>

#include "SearchTypes.h"

namespace ompl_pushr::ecbsta
{
    /** Scans a set of plans time step by time step. Reuses its scratch arrays across calls. */
    class ConflictScanner
    {
    public:
        explicit ConflictScanner(std::size_t cellCount);

        /** The earliest conflict; at equal times vertex before block before edge conflicts, and lower
            robot indices first. Block conflicts count from time 1 on: a robot that starts in a block's
            cell is not in conflict until it fails to leave it. */
        std::optional<Conflict> firstConflict(const PlanSet &plans, const std::vector<TaskCells> &tasks);

        /** Number of conflicts of all three kinds (pairs per cell and time, intruders per block and
            time, swaps per time): the high level's focal heuristic. With \e involved, also marks every
            robot that has a conflict. */
        int countConflicts(const PlanSet &plans, const std::vector<TaskCells> &tasks,
                           std::vector<bool> *involved = nullptr);

    private:
        int beginStep();

        std::vector<int> stamp_;
        std::vector<int> owner_;
        std::vector<int> count_;
        int currentStamp_{0};
    };
}  // namespace ompl_pushr::ecbsta

#endif
