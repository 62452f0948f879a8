#include "StaticObstacleIndex.h"

#include <algorithm>
#include <cmath>

namespace ompl_pushr::detail
{
    namespace
    {
        /** Distance from a point to an axis-aligned rectangle (0 inside). */
        double distanceToRectangle(double x, double y, double minX, double minY, double maxX, double maxY)
        {
            const double dx = std::max({minX - x, 0.0, x - maxX});
            const double dy = std::max({minY - y, 0.0, y - maxY});
            return std::hypot(dx, dy);
        }
    }  // namespace

    StaticObstacleIndex::StaticObstacleIndex(Environment environment, double queryReach)
        : environment_(std::move(environment)), queryReach_(queryReach)
    {
        for (const OrientedBox &box : environment_.boxObstacles)
            boxes_.push_back(makeBoxFrame(box));

        // The grid covers every place a queried motion can start: the bounds, grown by the margin the
        // footprint policy allows; poses outside are clamped to the border cells, which is safe
        // because border cells list everything within reach of the border band as well.
        const WorkspaceBounds &bounds = environment_.bounds;
        const double grow =
            environment_.boundsPolicy == BoundsPolicy::FootprintInside ? environment_.boundsMargin : 0.0;
        originX_ = bounds.minX - grow;
        originY_ = bounds.minY - grow;
        const double width = bounds.width() + 2.0 * grow;
        const double height = bounds.height() + 2.0 * grow;
        // Cells about half the reach: few candidates per cell, and a grid of at most ~250k cells.
        cellSize_ = std::max({0.5 * queryReach_, std::sqrt(width * height / 250000.0), 1e-3});
        cellsX_ = static_cast<std::size_t>(std::ceil(width / cellSize_)) + 1;
        cellsY_ = static_cast<std::size_t>(std::ceil(height / cellSize_)) + 1;

        const std::size_t circleCount = environment_.circleObstacles.size();
        const std::size_t obstacleCount = circleCount + boxes_.size();
        std::vector<std::vector<std::uint32_t>> lists(cellsX_ * cellsY_);
        for (std::size_t id = 0; id < obstacleCount; ++id)
        {
            double centerX, centerY, radius;
            if (id < circleCount)
            {
                const Circle &circle = environment_.circleObstacles[id];
                centerX = circle.centerX;
                centerY = circle.centerY;
                radius = circle.radius;
            }
            else
            {
                const BoxFrame &box = boxes_[id - circleCount];
                centerX = box.centerX;
                centerY = box.centerY;
                radius = box.boundingRadius;
            }
            const double reach = queryReach_ + radius;
            const auto clampIndex = [](double value, std::size_t count)
            { return static_cast<std::size_t>(std::clamp(std::floor(value), 0.0, static_cast<double>(count) - 1.0)); };
            const std::size_t x0 = clampIndex((centerX - reach - originX_) / cellSize_, cellsX_);
            const std::size_t x1 = clampIndex((centerX + reach - originX_) / cellSize_, cellsX_);
            const std::size_t y0 = clampIndex((centerY - reach - originY_) / cellSize_, cellsY_);
            const std::size_t y1 = clampIndex((centerY + reach - originY_) / cellSize_, cellsY_);
            for (std::size_t cy = y0; cy <= y1; ++cy)
                for (std::size_t cx = x0; cx <= x1; ++cx)
                {
                    // Border cells stand for everything beyond them too (clamped queries).
                    const double minX = cx == 0 ? -INFINITY : originX_ + cx * cellSize_;
                    const double maxX = cx + 1 == cellsX_ ? INFINITY : originX_ + (cx + 1) * cellSize_;
                    const double minY = cy == 0 ? -INFINITY : originY_ + cy * cellSize_;
                    const double maxY = cy + 1 == cellsY_ ? INFINITY : originY_ + (cy + 1) * cellSize_;
                    if (distanceToRectangle(centerX, centerY, minX, minY, maxX, maxY) <= reach)
                        lists[cy * cellsX_ + cx].push_back(static_cast<std::uint32_t>(id));
                }
        }
        cellStart_.assign(lists.size() + 1, 0);
        for (std::size_t c = 0; c < lists.size(); ++c)
            cellStart_[c + 1] = cellStart_[c] + static_cast<std::uint32_t>(lists[c].size());
        entries_.reserve(cellStart_.back());
        for (const auto &list : lists)
            entries_.insert(entries_.end(), list.begin(), list.end());
    }

    std::size_t StaticObstacleIndex::cellOf(double x, double y) const
    {
        const double fx = std::clamp(std::floor((x - originX_) / cellSize_), 0.0, static_cast<double>(cellsX_ - 1));
        const double fy = std::clamp(std::floor((y - originY_) / cellSize_), 0.0, static_cast<double>(cellsY_ - 1));
        return static_cast<std::size_t>(fy) * cellsX_ + static_cast<std::size_t>(fx);
    }

    bool StaticObstacleIndex::collides(const SweptFootprint &swept) const
    {
        if (sweptLeavesBounds(swept, environment_))
            return true;
        const std::size_t cell = cellOf(swept.startX, swept.startY);
        const std::size_t circleCount = environment_.circleObstacles.size();
        for (std::uint32_t e = cellStart_[cell]; e < cellStart_[cell + 1]; ++e)
        {
            const std::uint32_t id = entries_[e];
            const bool hit = id < circleCount ? sweptOverlap(swept, environment_.circleObstacles[id])
                                              : sweptOverlap(swept, boxes_[id - circleCount]);
            if (hit)
                return true;
        }
        return false;
    }

    bool StaticObstacleIndex::collides(const Footprint &footprint, const Pose2 &pose) const
    {
        return footprintCollides(footprint, pose, environment_);
    }
}  // namespace ompl_pushr::detail
