// Private to the assignment library: ECBS-TA's low level, a focal A* (A*_epsilon) in space-time.
#ifndef OMPL_PUSHR_ASSIGNMENT_SRC_LOW_LEVEL_SEARCH_H
#define OMPL_PUSHR_ASSIGNMENT_SRC_LOW_LEVEL_SEARCH_H

#include <climits>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include <ompl/base/PlannerTerminationCondition.h>

#include "SearchTypes.h"
#include "ompl_pushr/assignment/GridDistanceCache.h"

namespace ompl_pushr::ecbsta
{
    /** Where the other robots are, for counting the conflicts a candidate path would have with them
        (the low level's focal heuristic). Built once per low-level search from the other plans. */
    class ReservationTable
    {
    public:
        /** Every plan except plans[excluded] (null entries are robots not planned yet). */
        ReservationTable(std::size_t cellCount, const PlanSet &plans, std::size_t excluded,
                         const std::vector<TaskCells> &tasks);

        /** Other robots in \e cell at \e time (resting robots included). */
        int occupancy(int time, int cell) const;

        /** Other robots moving to -> from while one moves from -> to, time -> time + 1. */
        int swaps(int time, int from, int to) const;

        /** Uncollected blocks of other robots in \e cell at \e time. */
        int pendingBlocks(int time, int cell) const;

        /** Conflicts a robot resting in \e cell after \e time would have: later visits of others,
            others resting there, and their blocks there collected later. */
        int conflictsAfter(int time, int cell) const;

    private:
        std::size_t cellCount_;
        int horizon_{0};  ///< from this time on every other robot rests
        bool dense_{false};
        std::vector<std::uint16_t> denseCounts_;               ///< [time * cellCount + cell], time < horizon
        std::unordered_map<std::uint64_t, int> sparseCounts_;  ///< same, when the dense table would be large
        std::vector<int> restCounts_;                          ///< per cell, time >= horizon
        std::unordered_map<std::uint64_t, int> moves_;         ///< (time, from, to) of other robots' moves
        std::vector<std::vector<int>> pickupTimesByCell_;      ///< empty if no other robot carries a block
    };

    /** Where the other robots are, as hard obstacles: who is in which cell at which time, for a set of
        plans without conflicts among themselves (so a cell holds at most one robot at a time). Kept up
        to date as plans are added and removed; the same rules as ConflictScanner. */
    class OccupancyGrid
    {
    public:
        OccupancyGrid(std::size_t cellCount, const std::vector<TaskCells> &tasks);

        /** Whether a grid of \e cellCount cells until \e horizon stays within the dense-table size
            (2^23 entries, 32 MB); add() throws std::length_error beyond it. */
        static bool fits(std::size_t cellCount, int horizon);

        /** From this time on every robot added rests. */
        int horizon() const { return horizon_; }
        std::size_t cellCount() const { return cellCount_; }

        void add(std::size_t robot, const AgentPlan &plan);
        void remove(std::size_t robot, const AgentPlan &plan);

        /** A robot in \e cell at \e time (resting robots included). */
        bool occupied(int time, int cell) const { return ownerAt(time, cell) >= 0; }
        /** Occupied, or a block there that its robot has not collected yet. */
        bool blocked(int time, int cell) const;
        /** A robot moving to -> from while one moves from -> to, time -> time + 1. */
        bool swapped(int time, int from, int to) const;
        /** Coming to rest in \e cell at \e time would meet a robot there later, one resting there, or
            a block there collected later. */
        bool restForbidden(int time, int cell) const;

    private:
        int ownerAt(int time, int cell) const
        {
            return time < horizon_
                       ? owner_[static_cast<std::size_t>(time) * cellCount_ + static_cast<std::size_t>(cell)]
                       : restOwner_[static_cast<std::size_t>(cell)];
        }
        void grow(int horizon);

        std::size_t cellCount_;
        const std::vector<TaskCells> &tasks_;
        int horizon_{0};                             ///< from this time on every robot rests
        std::vector<int> owner_;                     ///< [time * cellCount + cell] for time < horizon: robot or -1
        std::vector<int> restOwner_;                 ///< per cell: the robot resting there, or -1
        std::vector<std::vector<int>> pickupTimes_;  ///< per block cell: when its robot collects it
    };

    struct LowLevelRequest
    {
        const GridDistanceCache *distances{nullptr};
        int start{0};
        const TaskCells *task{nullptr};  ///< null: no task, rest anywhere
        const Constraints *constraints{nullptr};
        const ReservationTable *others{nullptr};
        /** Optional: robots the path must not meet at all (the conflicts with others still counted). */
        const OccupancyGrid *obstacles{nullptr};
        double suboptimality{1.0};
        /** Waiting in the final cell after the task is done costs nothing (the original library's
            objective); otherwise every step costs one and a path costs its rest time. */
        bool goalWaitsFree{false};
        /** Paths dearer than this are not searched for (NoPath then means "none this cheap"). */
        int costLimit{INT_MAX};
        const ompl::base::PlannerTerminationCondition *ptc{nullptr};
    };

    struct LowLevelResult
    {
        enum class Outcome
        {
            Found,
            NoPath,  ///< proven: no path satisfies the constraints
            Aborted  ///< the termination condition fired
        };
        Outcome outcome{Outcome::NoPath};
        AgentPlan plan;  ///< cells, pickupTime, cost and lowerBound when found
        std::size_t expansions{0};
    };

    /** A path for one robot that satisfies its constraints, costs at most suboptimality times the
        optimum, and among such paths favours few conflicts with the others. */
    LowLevelResult planAgent(const LowLevelRequest &request);
}  // namespace ompl_pushr::ecbsta

#endif
