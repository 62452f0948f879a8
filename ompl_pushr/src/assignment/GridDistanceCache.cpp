#include "ompl_pushr/assignment/GridDistanceCache.h"

#include <stdexcept>

namespace ompl_pushr
{
    GridDistanceCache::GridDistanceCache(std::shared_ptr<const GridMap> grid) : grid_(std::move(grid))
    {
        if (!grid_)
            throw std::invalid_argument("GridDistanceCache: null grid");
    }

    const std::vector<int> &GridDistanceCache::distancesTo(int targetIndex) const
    {
        auto found = tables_.find(targetIndex);
        if (found != tables_.end())
            return found->second;
        std::vector<int> &distances = tables_[targetIndex];
        distances.assign(grid_->cellCount(), kUnreachable);
        if (targetIndex < 0 || static_cast<std::size_t>(targetIndex) >= grid_->cellCount() ||
            !grid_->isFree(targetIndex))
            return distances;
        // Moves are symmetric, so a search outwards from the target gives every cell's distance to it.
        std::vector<int> frontier{targetIndex};
        frontier.reserve(grid_->freeCellCount());
        distances[targetIndex] = 0;
        std::array<int, 4> neighbours{};
        for (std::size_t head = 0; head < frontier.size(); ++head)
        {
            const int cell = frontier[head];
            const int count = grid_->freeNeighbours(cell, neighbours);
            for (int k = 0; k < count; ++k)
                if (distances[neighbours[k]] == kUnreachable)
                {
                    distances[neighbours[k]] = distances[cell] + 1;
                    frontier.push_back(neighbours[k]);
                }
        }
        return distances;
    }
}  // namespace ompl_pushr
