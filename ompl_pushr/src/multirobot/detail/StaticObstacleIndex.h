#ifndef OMPL_PUSHR_MULTIROBOT_DETAIL_STATIC_OBSTACLE_INDEX_H
#define OMPL_PUSHR_MULTIROBOT_DETAIL_STATIC_OBSTACLE_INDEX_H

#include <cstdint>
#include <vector>

#include "SweptFootprint.h"

namespace ompl_pushr::detail
{
    /** \brief The static world of a search (bounds policy, box and disc obstacles) with a uniform
        grid over the workspace: each cell lists the obstacles that come within the query reach of
        it, so a motion starting in a cell only tests those (usually none). */
    class StaticObstacleIndex
    {
    public:
        /** \brief \e queryReach bounds SweptFootprint::reach of every motion that will be queried. */
        StaticObstacleIndex(Environment environment, double queryReach);

        /** \brief Whether the motion violates the bounds policy or touches an obstacle (exact). */
        bool collides(const SweptFootprint &swept) const;

        /** \brief Whether a footprint at rest collides (exact). */
        bool collides(const Footprint &footprint, const Pose2 &pose) const;

        const Environment &environment() const { return environment_; }

    private:
        std::size_t cellOf(double x, double y) const;

        Environment environment_;
        std::vector<BoxFrame> boxes_;
        double queryReach_;
        double originX_{0.0}, originY_{0.0}, cellSize_{1.0};
        std::size_t cellsX_{1}, cellsY_{1};
        /** Obstacle ids (discs first, then boxes) of cell c: entries_[cellStart_[c] .. cellStart_[c + 1]). */
        std::vector<std::uint32_t> cellStart_;
        std::vector<std::uint32_t> entries_;
    };
}  // namespace ompl_pushr::detail

#endif
