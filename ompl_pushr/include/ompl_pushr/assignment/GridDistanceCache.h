#ifndef OMPL_PUSHR_ASSIGNMENT_GRID_DISTANCE_CACHE_H
#define OMPL_PUSHR_ASSIGNMENT_GRID_DISTANCE_CACHE_H

#include <limits>
#include <memory>
#include <unordered_map>
#include <vector>

#include "ompl_pushr/assignment/GridMap.h"

namespace ompl_pushr
{
    /** \brief True shortest-path lengths on a GridMap's free cells (4-connected, unit steps), one
        breadth-first search per target cell, computed on first use and kept. These are the exact
        costs-to-go of an unconstrained robot, hence the tightest admissible heuristic for the
        time-expanded search (the original precomputes all pairs with Floyd-Warshall instead). Not
        thread-safe: give each thread its own cache. */
    class GridDistanceCache
    {
    public:
        /** \brief Distance value of a blocked, outside or unreachable cell. */
        static constexpr int kUnreachable = std::numeric_limits<int>::max();

        explicit GridDistanceCache(std::shared_ptr<const GridMap> grid);

        const GridMap &grid() const { return *grid_; }

        /** \brief Distances from every cell (by index) to \e targetIndex. */
        const std::vector<int> &distancesTo(int targetIndex) const;

        /** \brief Shortest path length between two cell indices, kUnreachable if there is none. */
        int distance(int fromIndex, int toIndex) const { return distancesTo(toIndex)[fromIndex]; }

        /** \brief Number of targets searched so far. */
        std::size_t cachedTargets() const { return tables_.size(); }

    private:
        std::shared_ptr<const GridMap> grid_;
        mutable std::unordered_map<int, std::vector<int>> tables_;
    };
}  // namespace ompl_pushr

#endif
