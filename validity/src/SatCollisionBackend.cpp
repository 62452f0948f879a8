#include "ompl_pushr/validity/SatCollisionBackend.h"

#include <cmath>
#include <stdexcept>

namespace ompl_pushr
{
    namespace
    {
        /** Cells of about a third of the reach keep the lists short without a large table. */
        constexpr double kCellsPerReach = 3.0;
        /** Caps the table for very spread-out environments (cells then grow). */
        constexpr double kMaxCells = 1 << 18;
        /** Lists an obstacle in a cell a hair beyond the reach, so that rounding in the cell index of a
            footprint centre on a cell border never loses a touching obstacle. */
        constexpr double kListingSlack = 1e-9;
    }  // namespace

    SatCollisionBackend::SatCollisionBackend(Environment environment, double gridReach)
        : CollisionBackend(std::move(environment)), gridReach_(gridReach)
    {
        if (!(gridReach > 0.0) || !std::isfinite(gridReach))
            throw std::invalid_argument("SatCollisionBackend: the grid reach must be a positive length");
        boxes_.reserve(environment_.boxObstacles.size());
        for (const OrientedBox &box : environment_.boxObstacles)
            boxes_.push_back(makeBoxFrame(box));
        buildGrid();
    }

    void SatCollisionBackend::buildGrid()
    {
        const std::size_t obstacleCount = boxes_.size() + environment_.circleObstacles.size();
        if (obstacleCount == 0)
            return;
        auto centerX = [&](std::size_t i)
        { return i < boxes_.size() ? boxes_[i].centerX : environment_.circleObstacles[i - boxes_.size()].centerX; };
        auto centerY = [&](std::size_t i)
        { return i < boxes_.size() ? boxes_[i].centerY : environment_.circleObstacles[i - boxes_.size()].centerY; };
        auto radius = [&](std::size_t i) {
            return i < boxes_.size() ? boxes_[i].boundingRadius
                                     : environment_.circleObstacles[i - boxes_.size()].radius;
        };

        // Footprint centres farther than reach + circumradius from every obstacle cannot touch any, so the
        // grid needs to cover only the region within that distance. It also covers every centre the bounds
        // policy admits, so that the "outside the grid" branch is never taken by valid queries and predicts
        // well.
        const double boundsReach =
            gridReach_ + (environment_.boundsPolicy == BoundsPolicy::FootprintInside ? environment_.boundsMargin : 0.0);
        double minX = environment_.bounds.minX - boundsReach;
        double minY = environment_.bounds.minY - boundsReach;
        double maxX = environment_.bounds.maxX + boundsReach;
        double maxY = environment_.bounds.maxY + boundsReach;
        for (std::size_t i = 0; i < obstacleCount; ++i)
        {
            const double reach = gridReach_ + radius(i) + kListingSlack;
            minX = std::min(minX, centerX(i) - reach);
            maxX = std::max(maxX, centerX(i) + reach);
            minY = std::min(minY, centerY(i) - reach);
            maxY = std::max(maxY, centerY(i) + reach);
        }
        double cellSize = gridReach_ / kCellsPerReach;
        const double area = (maxX - minX) * (maxY - minY);
        if (area / (cellSize * cellSize) > kMaxCells)
            cellSize = std::sqrt(area / kMaxCells);
        gridMinX_ = minX;
        gridMinY_ = minY;
        inverseCellSize_ = 1.0 / cellSize;
        columns_ = static_cast<std::uint32_t>(std::ceil((maxX - minX) * inverseCellSize_)) + 1;
        rows_ = static_cast<std::uint32_t>(std::ceil((maxY - minY) * inverseCellSize_)) + 1;

        // Counting pass, then filling pass (compressed rows). An obstacle is listed in a cell when some point
        // of the cell lies within reach + circumradius of its centre.
        std::vector<std::vector<std::uint32_t>> lists(static_cast<std::size_t>(columns_) * rows_);
        for (std::size_t i = 0; i < obstacleCount; ++i)
        {
            const double reach = gridReach_ + radius(i) + kListingSlack;
            const double x = centerX(i);
            const double y = centerY(i);
            const auto firstColumn = static_cast<std::uint32_t>(std::floor((x - reach - minX) * inverseCellSize_));
            const auto lastColumn =
                std::min(columns_ - 1, static_cast<std::uint32_t>(std::floor((x + reach - minX) * inverseCellSize_)));
            const auto firstRow = static_cast<std::uint32_t>(std::floor((y - reach - minY) * inverseCellSize_));
            const auto lastRow =
                std::min(rows_ - 1, static_cast<std::uint32_t>(std::floor((y + reach - minY) * inverseCellSize_)));
            for (std::uint32_t row = firstRow; row <= lastRow; ++row)
                for (std::uint32_t column = firstColumn; column <= lastColumn; ++column)
                {
                    const double cellMinX = minX + column * cellSize;
                    const double cellMinY = minY + row * cellSize;
                    const double dx = std::max({cellMinX - x, 0.0, x - (cellMinX + cellSize)});
                    const double dy = std::max({cellMinY - y, 0.0, y - (cellMinY + cellSize)});
                    if (dx * dx + dy * dy <= reach * reach)
                        lists[static_cast<std::size_t>(row) * columns_ + column].push_back(
                            static_cast<std::uint32_t>(i));
                }
        }
        cellStart_.assign(lists.size() + 1, 0);
        for (std::size_t c = 0; c < lists.size(); ++c)
            cellStart_[c + 1] = cellStart_[c] + static_cast<std::uint32_t>(lists[c].size());
        cellObstacles_.reserve(cellStart_.back());
        for (const auto &list : lists)
            cellObstacles_.insert(cellObstacles_.end(), list.begin(), list.end());
    }

    bool SatCollisionBackend::collides(const BoxFrame &car, const Pose2 &pose) const
    {
        if (!satisfiesBoundsPolicy(car, pose, environment_))
            return true;
        if (car.boundingRadius > gridReach_)
        {
            const auto obstacleCount = static_cast<std::uint32_t>(boxes_.size() + environment_.circleObstacles.size());
            for (std::uint32_t i = 0; i < obstacleCount; ++i)
                if (touchesObstacle(car, i))
                    return true;
            return false;
        }
        // Outside the grid (or NaN) nothing is within reach. Inside, truncation is the floor.
        const double column = (car.centerX - gridMinX_) * inverseCellSize_;
        const double row = (car.centerY - gridMinY_) * inverseCellSize_;
        if (!(column >= 0.0 && column < columns_ && row >= 0.0 && row < rows_))
            return false;
        const std::size_t cell = static_cast<std::size_t>(row) * columns_ + static_cast<std::size_t>(column);
        for (std::uint32_t k = cellStart_[cell]; k < cellStart_[cell + 1]; ++k)
            if (touchesObstacle(car, cellObstacles_[k]))
                return true;
        return false;
    }

    bool SatCollisionBackend::collides(const Footprint &footprint, const Pose2 &pose) const
    {
        return collides(makeBoxFrame(footprint, pose), pose);
    }

    double SatCollisionBackend::clearance(const Footprint &footprint, const Pose2 &pose) const
    {
        const BoxFrame car = makeBoxFrame(footprint, pose);
        double best = boundsPolicyClearance(car, pose, environment_);
        for (const BoxFrame &box : boxes_)
        {
            // dist(centres) - both circumradii bounds the signed distance from below (moving one box that far
            // along the centre line separates the circumcircles), so such a box cannot improve the best.
            const double dx = box.centerX - car.centerX;
            const double dy = box.centerY - car.centerY;
            const double reach = best + car.boundingRadius + box.boundingRadius;
            if (reach < 0.0 || dx * dx + dy * dy > reach * reach)
                continue;
            best = std::min(best, signedDistance(car, box));
        }
        for (const Circle &circle : environment_.circleObstacles)
            best = std::min(best, signedDistance(car, circle));
        return best;
    }
}  // namespace ompl_pushr
