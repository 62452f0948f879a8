#ifndef OMPL_PUSHR_MULTIROBOT_DETAIL_HOLONOMIC_HEURISTIC_H
#define OMPL_PUSHR_MULTIROBOT_DETAIL_HOLONOMIC_HEURISTIC_H

#include <vector>

#include "ompl_pushr/state_spaces/Pose2.h"
#include "ompl_pushr/validity/Environment.h"

namespace ompl_pushr::detail
{
    /** \brief Obstacle-aware 2-D cost-to-go of the rear axle to one goal: 8-connected Dijkstra on a
        grid whose blocked cells are those where the axle collides for every heading (the whole cell
        within \e innerRadius, the footprint's smallest axle-to-edge distance, of an obstacle, or out
        of the workspace). Any collision-free axle path only crosses free cells, so an unreachable
        cell proves the goal unreachable from there, and the (scaled) grid distance stays a lower
        bound of the path length up to the cell discretisation. */
    class HolonomicHeuristic
    {
    public:
        /** \brief The grid of cells of \e resolution; it is informative only if a blocked cluster spans
            \e minClusterExtent metres or more (smaller ones cannot beat the Euclidean distance by much). */
        HolonomicHeuristic(const Environment &environment, double innerRadius, const Pose2 &goal, double resolution,
                           double minClusterExtent);

        /** \brief Lower-bound estimate of the axle path length from (x, y) to the goal; +inf when the
            goal is unreachable from there. */
        double costToGo(double x, double y) const;

        /** \brief Whether the goal is reachable from (x, y) on the grid. */
        bool reachable(double x, double y) const;

        /** \brief Whether any cell is blocked; if not, the grid adds nothing to the Euclidean distance. */
        bool informative() const { return anyBlocked_; }

    private:
        /** Cells spanned by the largest 8-connected cluster of blocked cells. */
        int largestClusterExtent(const std::vector<char> &blocked) const;

        double originX_{0.0}, originY_{0.0}, resolution_{1.0};
        int cellsX_{1}, cellsY_{1};
        std::vector<float> distance_;
        bool anyBlocked_{false};
    };
}  // namespace ompl_pushr::detail

#endif
