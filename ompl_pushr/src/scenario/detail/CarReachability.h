#ifndef OMPL_PUSHR_SRC_SCENARIO_DETAIL_CAR_REACHABILITY_H
#define OMPL_PUSHR_SRC_SCENARIO_DETAIL_CAR_REACHABILITY_H

#include <cstddef>
#include <utility>
#include <vector>

#include "ompl_pushr/validity/Environment.h"
#include "ompl_pushr/validity/Footprint.h"

namespace ompl_pushr::detail
{
    /** \brief Which poses a car-like robot can drive to among box obstacles: the generator's own, deliberately
        simple solver (independent of the planners it feeds), a breadth-first search over a lattice of
        0.1 m x 15 degree cells whose motions turn by one heading cell at the tightest radius (or go straight as
        far), forward only or also in reverse. The car's footprint is covered by three discs along its axis, checked
       against a grid of the centres a disc may take (inside the arena, clear of every box), so a search costs
       milliseconds. */
    class CarReachability
    {
    public:
        /** \brief The arena is \e bounds grown by \e margin; \e footprint the car about its rear axle;
            \e turningRadius the tightest turn (m). */
        CarReachability(const WorkspaceBounds &bounds, double margin, const Footprint &footprint, double turningRadius,
                        const std::vector<OrientedBox> &obstacles);

        /** \brief For each target, whether the car gets from \e start to within \e positionTolerance metres and
            \e headingTolerance radians of it. */
        std::vector<bool> reachable(const Pose2 &start, const std::vector<Pose2> &targets, bool reverse,
                                    double positionTolerance, double headingTolerance) const;

    private:
        /** One lattice motion from a heading cell: the move in grid cells, the heading change, and the disc
            centres (grid cells from the start) at its middle and end. */
        struct Motion
        {
            int dx{0}, dy{0}, headingChange{0};
            bool reverse{false};
            std::vector<std::pair<int, int>> discs;
        };

        void buildMotions(const Footprint &footprint, double turningRadius);
        bool gridFree(int column, int row) const;

        double minX_, minY_;
        int columns_{0}, rows_{0};
        std::vector<char> free_;                    ///< grid points a disc centre may take
        std::vector<std::vector<Motion>> motions_;  ///< per heading cell
    };
}  // namespace ompl_pushr::detail

#endif
