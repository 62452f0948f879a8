#ifndef OMPL_PUSHR_ASSIGNMENT_GRID_MAP_H
#define OMPL_PUSHR_ASSIGNMENT_GRID_MAP_H

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "ompl_pushr/validity/Environment.h"

namespace ompl_pushr
{
    /** \brief A cell of a GridMap: column x, row y (both from 0 at the grid origin). */
    struct GridCell
    {
        int x{0};
        int y{0};

        bool operator==(const GridCell &other) const { return x == other.x && y == other.y; }
        bool operator!=(const GridCell &other) const { return !(*this == other); }
        bool operator<(const GridCell &other) const { return x != other.x ? x < other.x : y < other.y; }
    };

    /** \brief "(x, y)", for messages. */
    std::string toString(const GridCell &cell);

    /** \brief The coarse occupancy grid task assignment works on (docs/original-pushr.md §4): 4-connected moves
        plus wait, every cell either free or blocked. A grid may carry a metric frame (origin and cell
        size) so that workspace points map to cells the way the original does, floor((x - minx) / cell). */
    class GridMap
    {
    public:
        /** \brief An empty 0 x 0 grid. */
        GridMap() = default;

        /** \brief A width x height grid of free cells; the metric frame puts cell (0, 0) at
            [originX, originX + cellSize) x [originY, originY + cellSize). */
        GridMap(int width, int height, double cellSize = 1.0, double originX = 0.0, double originY = 0.0);

        /** \brief The grid the original builds over a workspace: floor(extent / cellSize) + 1 cells per
            axis (9 x 13 for 4 x 6 m at 0.5 m), so that points on the upper bounds still have a cell. */
        static GridMap covering(const WorkspaceBounds &bounds, double cellSize);

        /** \brief How many cells covering() would make, without making them (a double: it may be
            astronomically large for bad input, or infinite). */
        static double coveringCellCount(const WorkspaceBounds &bounds, double cellSize);

        int width() const { return width_; }
        int height() const { return height_; }
        std::size_t cellCount() const { return blocked_.size(); }
        std::size_t freeCellCount() const { return freeCells_; }
        double cellSize() const { return cellSize_; }
        double originX() const { return originX_; }
        double originY() const { return originY_; }

        bool contains(const GridCell &cell) const
        {
            return cell.x >= 0 && cell.y >= 0 && cell.x < width_ && cell.y < height_;
        }

        /** \brief Inside the grid and not blocked. */
        bool isFree(const GridCell &cell) const { return contains(cell) && !blocked_[indexOf(cell)]; }
        bool isFree(int index) const { return !blocked_[static_cast<std::size_t>(index)]; }

        /** \brief Marks a cell inside the grid blocked (or free again). */
        void setBlocked(const GridCell &cell, bool blocked = true);

        /** \brief Blocks every cell whose square overlaps one of the obstacles (cells that only touch
            an obstacle's edge stay free). */
        void blockObstacles(const std::vector<OrientedBox> &boxes, const std::vector<Circle> &circles);

        /** \brief Row-major index of a cell inside the grid. */
        int indexOf(const GridCell &cell) const { return cell.y * width_ + cell.x; }
        GridCell cellAt(int index) const { return {index % width_, index / width_}; }

        /** \brief The cell holding a metric point: floor((x - originX) / cellSize), the original's
            floor((x - minx) * scale); may lie outside the grid. A relative 1e-9 guard keeps points that
            lie on a cell boundary up to rounding (x * scale integral) in the upper cell. */
        GridCell cellOf(double x, double y) const;

        /** \brief Metric centre of a cell. */
        std::array<double, 2> centreOf(const GridCell &cell) const;

        /** \brief Writes the free 4-neighbours of a free cell into \e out (right, left, up, down) and
            returns how many there are. */
        int freeNeighbours(int index, std::array<int, 4> &out) const;

    private:
        int width_{0};
        int height_{0};
        double cellSize_{1.0};
        double originX_{0.0};
        double originY_{0.0};
        std::vector<char> blocked_;
        std::size_t freeCells_{0};
    };
}  // namespace ompl_pushr

#endif
