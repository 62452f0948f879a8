#include "ompl_pushr/assignment/GridMap.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "ompl_pushr/validity/Collision2D.h"

namespace ompl_pushr
{
    std::string toString(const GridCell &cell)
    {
        return "(" + std::to_string(cell.x) + ", " + std::to_string(cell.y) + ")";
    }

    GridMap::GridMap(int width, int height, double cellSize, double originX, double originY)
        : width_(width), height_(height), cellSize_(cellSize), originX_(originX), originY_(originY)
    {
        if (width < 0 || height < 0)
            throw std::invalid_argument("GridMap: negative dimensions " + std::to_string(width) + " x " +
                                        std::to_string(height));
        if (!(cellSize > 0.0) || !std::isfinite(cellSize))
            throw std::invalid_argument("GridMap: cell size must be positive and finite");
        blocked_.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 0);
        freeCells_ = blocked_.size();
    }

    GridMap GridMap::covering(const WorkspaceBounds &bounds, double cellSize)
    {
        if (!(cellSize > 0.0) || !std::isfinite(cellSize))
            throw std::invalid_argument("GridMap::covering: cell size must be positive and finite");
        const double cells = coveringCellCount(bounds, cellSize);
        if (!(cells <= static_cast<double>(std::numeric_limits<int>::max())))
            throw std::invalid_argument("GridMap::covering: the workspace needs " + std::to_string(cells) +
                                        " cells of " + std::to_string(cellSize) + " m");
        GridMap frame(0, 0, cellSize, bounds.minX, bounds.minY);
        const GridCell last = frame.cellOf(bounds.maxX, bounds.maxY);
        return GridMap(last.x + 1, last.y + 1, cellSize, bounds.minX, bounds.minY);
    }

    double GridMap::coveringCellCount(const WorkspaceBounds &bounds, double cellSize)
    {
        // cellOf()'s floor with its rounding guard, in doubles so that nothing overflows.
        const auto cellsAlong = [cellSize](double extent)
        {
            const double scaled = extent / cellSize;
            return std::floor(scaled + 1e-9 * std::max(1.0, std::abs(scaled))) + 1.0;
        };
        return cellsAlong(bounds.maxX - bounds.minX) * cellsAlong(bounds.maxY - bounds.minY);
    }

    void GridMap::setBlocked(const GridCell &cell, bool blocked)
    {
        if (!contains(cell))
            throw std::out_of_range("GridMap::setBlocked: cell " + toString(cell) + " is outside the grid");
        char &flag = blocked_[static_cast<std::size_t>(indexOf(cell))];
        if (static_cast<bool>(flag) == blocked)
            return;
        flag = blocked ? 1 : 0;
        freeCells_ += blocked ? -1 : 1;
    }

    void GridMap::blockObstacles(const std::vector<OrientedBox> &boxes, const std::vector<Circle> &circles)
    {
        // The overlap tests count touching as overlap; shrinking the cell square by a hair keeps a cell
        // whose edge merely coincides with an obstacle's edge free.
        const double halfSide = 0.5 * cellSize_ * (1.0 - 1e-9);
        for (int y = 0; y < height_; ++y)
            for (int x = 0; x < width_; ++x)
            {
                const auto centre = centreOf({x, y});
                const OrientedBox square{centre[0], centre[1], 0.0, halfSide, halfSide};
                const bool hit = std::any_of(boxes.begin(), boxes.end(),
                                             [&](const OrientedBox &box) { return overlaps(square, box); }) ||
                                 std::any_of(circles.begin(), circles.end(),
                                             [&](const Circle &circle) { return overlaps(square, circle); });
                if (hit)
                    setBlocked({x, y});
            }
    }

    GridCell GridMap::cellOf(double x, double y) const
    {
        const auto toIndex = [this](double value, double origin)
        {
            const double scaled = (value - origin) / cellSize_;
            return static_cast<int>(std::floor(scaled + 1e-9 * std::max(1.0, std::abs(scaled))));
        };
        return {toIndex(x, originX_), toIndex(y, originY_)};
    }

    std::array<double, 2> GridMap::centreOf(const GridCell &cell) const
    {
        return {originX_ + (cell.x + 0.5) * cellSize_, originY_ + (cell.y + 0.5) * cellSize_};
    }

    int GridMap::freeNeighbours(int index, std::array<int, 4> &out) const
    {
        const int x = index % width_;
        const int y = index / width_;
        int count = 0;
        if (x + 1 < width_ && !blocked_[index + 1])
            out[count++] = index + 1;
        if (x > 0 && !blocked_[index - 1])
            out[count++] = index - 1;
        if (y + 1 < height_ && !blocked_[index + width_])
            out[count++] = index + width_;
        if (y > 0 && !blocked_[index - width_])
            out[count++] = index - width_;
        return count;
    }
}  // namespace ompl_pushr
