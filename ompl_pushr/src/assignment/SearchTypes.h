// Private to the assignment library: the values ECBS-TA's two search levels exchange.
#ifndef OMPL_PUSHR_ASSIGNMENT_SRC_SEARCH_TYPES_H
#define OMPL_PUSHR_ASSIGNMENT_SRC_SEARCH_TYPES_H

#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <memory>
#include <utility>
#include <vector>

namespace ompl_pushr::ecbsta
{
    /** The focal threshold floor(w * base) of a bounded-suboptimal search, saturated at \e ceiling: a
        huge w (1e9 and beyond) admits everything instead of overflowing into a negative bound. */
    template <typename Integer>
    Integer focalThreshold(double w, Integer base, Integer ceiling)
    {
        const double threshold = std::floor(w * static_cast<double>(base) + 1e-9);
        return threshold >= static_cast<double>(ceiling) ? ceiling : static_cast<Integer>(threshold);
    }

    /** A task in cell indices, with what the heuristic needs precomputed. */
    struct TaskCells
    {
        std::vector<int> waypoints;
        /** remainingLegs[k]: shortest length of the route waypoints[k] -> ... -> last. */
        std::vector<int> remainingLegs;
        bool holdsBlock{false};  ///< waypoints[0] is a block that others must not enter before pickup

        int finalCell() const { return waypoints.back(); }
        int pickupCell() const { return waypoints.front(); }
    };

    /** The constraints the high level has put on one robot. */
    struct Constraints
    {
        std::vector<std::pair<int, int>> vertices;  ///< (time, cell): not in the cell at that time
        std::vector<std::array<int, 3>> edges;      ///< (time, from, to): no move from -> to at time -> time + 1
        /** Latest time by which the block must be collected (PuSHR's slider conflict, owner side). */
        int pickupDeadline{INT_MAX};
        /** (time, cell): the robot may come to rest for good in the cell only after that time (the
            resting robot's side of a target conflict). */
        std::vector<std::pair<int, int>> restsAfter;
        /** (time, cell): not in the cell at that time or any later one (the other robot's side of a
            target conflict: the resting robot holds the cell from then on). */
        std::vector<std::pair<int, int>> cellsFrom;

        /** Latest time any constraint refers to (-1 if none). */
        int latestTime() const
        {
            int latest = pickupDeadline == INT_MAX ? -1 : pickupDeadline;
            for (const auto &vertex : vertices)
                latest = std::max(latest, vertex.first);
            for (const auto &edge : edges)
                latest = std::max(latest, edge[0] + 1);
            for (const auto &rest : restsAfter)
                latest = std::max(latest, rest.first);
            for (const auto &from : cellsFrom)
                latest = std::max(latest, from.first);
            return latest;
        }
    };

    /** One robot's path in a high-level node. Shared, immutable once built. */
    struct AgentPlan
    {
        std::vector<int> cells;  ///< cell index per time step; the robot rests in the last one
        int task{-1};            ///< index into the search's task table, -1 = none
        int pickupTime{-1};      ///< first time step in the block cell (tasks holding a block)
        int cost{0};             ///< rest time
        int lowerBound{0};       ///< proven lower bound on this robot's cost under its constraints
        std::shared_ptr<const Constraints> constraints;

        int cellAt(int time) const
        {
            return time < static_cast<int>(cells.size()) ? cells[static_cast<std::size_t>(time)] : cells.back();
        }
        int restTime() const { return static_cast<int>(cells.size()) - 1; }
    };

    /** A conflict between two robots' paths. */
    struct Conflict
    {
        enum class Kind
        {
            Vertex,  ///< both in cellA at time
            Edge,    ///< agentA moves cellA -> cellB while agentB moves cellB -> cellA, time -> time + 1
            Block    ///< agentB is in agentA's block cell cellA at time, before agentA collected it
        };
        Kind kind{Kind::Vertex};
        int time{0};
        int agentA{0};
        int agentB{0};
        int cellA{0};
        int cellB{0};
    };

    using PlanSet = std::vector<std::shared_ptr<const AgentPlan>>;
}  // namespace ompl_pushr::ecbsta

#endif
