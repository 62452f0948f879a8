#include "HolonomicHeuristic.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

#include "ompl_pushr/validity/Collision2D.h"

namespace ompl_pushr::detail
{
    namespace
    {
        // Octile distance over-estimates the Euclidean one by at most this factor (at 22.5 degrees).
        constexpr double kOctileOverEstimate = 1.0824;
    }  // namespace

    HolonomicHeuristic::HolonomicHeuristic(const Environment &environment, double innerRadius, const Pose2 &goal,
                                           double resolution, double minClusterExtent)
        : resolution_(resolution)
    {
        const WorkspaceBounds &bounds = environment.bounds;
        // Where the axle may be at all: the bounds themselves (reference point policy), or the bounds
        // grown by the margin minus the inner radius (the inner disc must be inside too).
        const double grow = environment.boundsPolicy == BoundsPolicy::FootprintInside
                                ? std::max(0.0, environment.boundsMargin - innerRadius)
                                : 0.0;
        const double minX = bounds.minX - grow, maxX = bounds.maxX + grow;
        const double minY = bounds.minY - grow, maxY = bounds.maxY + grow;
        originX_ = minX;
        originY_ = minY;
        cellsX_ = std::max(1, static_cast<int>(std::ceil((maxX - minX) / resolution_)));
        cellsY_ = std::max(1, static_cast<int>(std::ceil((maxY - minY) / resolution_)));
        const std::size_t cellCount = static_cast<std::size_t>(cellsX_) * cellsY_;

        // Only cells near an obstacle can be blocked: each obstacle visits the cells its reach covers.
        std::vector<char> blocked(cellCount, 0);
        const double innerSquared = innerRadius * innerRadius;
        auto markCells = [&](double centerX, double centerY, double reach, auto &&cellInside)
        {
            const int x0 = std::max(0, static_cast<int>(std::floor((centerX - reach - originX_) / resolution_)));
            const int x1 =
                std::min(cellsX_ - 1, static_cast<int>(std::floor((centerX + reach - originX_) / resolution_)));
            const int y0 = std::max(0, static_cast<int>(std::floor((centerY - reach - originY_) / resolution_)));
            const int y1 =
                std::min(cellsY_ - 1, static_cast<int>(std::floor((centerY + reach - originY_) / resolution_)));
            for (int cy = y0; cy <= y1; ++cy)
                for (int cx = x0; cx <= x1; ++cx)
                {
                    const double cellX0 = originX_ + cx * resolution_, cellX1 = cellX0 + resolution_;
                    const double cellY0 = originY_ + cy * resolution_, cellY1 = cellY0 + resolution_;
                    const double corners[4][2] = {
                        {cellX0, cellY0}, {cellX1, cellY0}, {cellX0, cellY1}, {cellX1, cellY1}};
                    bool allInside = true;
                    for (const auto &corner : corners)
                        allInside = allInside && cellInside(corner[0], corner[1]);
                    if (allInside)
                    {
                        blocked[static_cast<std::size_t>(cy) * cellsX_ + cx] = 1;
                        anyBlocked_ = true;
                    }
                }
        };
        // A disc blocks a cell whose farthest corner is within radius + inner radius of its centre.
        for (const Circle &circle : environment.circleObstacles)
        {
            const double reach = circle.radius + innerRadius;
            markCells(circle.centerX, circle.centerY, reach,
                      [&](double x, double y) { return std::hypot(x - circle.centerX, y - circle.centerY) <= reach; });
        }
        // A box blocks a cell whose corners are all within the inner radius of the (convex) box.
        for (const OrientedBox &obstacle : environment.boxObstacles)
        {
            const BoxFrame box = makeBoxFrame(obstacle);
            markCells(box.centerX, box.centerY, box.boundingRadius + innerRadius,
                      [&](double x, double y) { return squaredDistanceToBox(box, x, y) <= innerSquared; });
        }

        // A detour around a blocked cluster of diameter D is at most (pi/2 - 1) D longer than the
        // straight line: small clusters cannot make the grid beat the Euclidean distance by much, and
        // then it is not worth its Dijkstra.
        anyBlocked_ = anyBlocked_ && largestClusterExtent(blocked) * resolution_ >= minClusterExtent;
        if (!anyBlocked_)
            return;  // costToGo() says 0: the Euclidean term of the heuristic decides
        distance_.assign(cellCount, std::numeric_limits<float>::infinity());
        const int goalX = std::clamp(static_cast<int>(std::floor((goal.x - originX_) / resolution_)), 0, cellsX_ - 1);
        const int goalY = std::clamp(static_cast<int>(std::floor((goal.y - originY_) / resolution_)), 0, cellsY_ - 1);
        using Entry = std::pair<float, int>;
        std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
        const int goalCell = goalY * cellsX_ + goalX;
        distance_[goalCell] = 0.0f;
        open.push({0.0f, goalCell});
        const float straight = static_cast<float>(resolution_);
        const float diagonal = static_cast<float>(resolution_ * std::sqrt(2.0));
        while (!open.empty())
        {
            const auto [cost, cell] = open.top();
            open.pop();
            if (cost > distance_[cell])
                continue;
            const int cx = cell % cellsX_, cy = cell / cellsX_;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx)
                {
                    if (dx == 0 && dy == 0)
                        continue;
                    const int nx = cx + dx, ny = cy + dy;
                    if (nx < 0 || ny < 0 || nx >= cellsX_ || ny >= cellsY_)
                        continue;
                    const int next = ny * cellsX_ + nx;
                    if (blocked[next])
                        continue;
                    const float candidate = cost + (dx != 0 && dy != 0 ? diagonal : straight);
                    if (candidate < distance_[next])
                    {
                        distance_[next] = candidate;
                        open.push({candidate, next});
                    }
                }
        }
    }

    int HolonomicHeuristic::largestClusterExtent(const std::vector<char> &blocked) const
    {
        std::vector<char> seen(blocked.size(), 0);
        std::vector<int> stack;
        int largest = 0;
        for (std::size_t first = 0; first < blocked.size(); ++first)
        {
            if (!blocked[first] || seen[first])
                continue;
            int minX = cellsX_, maxX = -1, minY = cellsY_, maxY = -1;
            stack.assign(1, static_cast<int>(first));
            seen[first] = 1;
            while (!stack.empty())
            {
                const int cell = stack.back();
                stack.pop_back();
                const int cx = cell % cellsX_, cy = cell / cellsX_;
                minX = std::min(minX, cx);
                maxX = std::max(maxX, cx);
                minY = std::min(minY, cy);
                maxY = std::max(maxY, cy);
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dx = -1; dx <= 1; ++dx)
                    {
                        const int nx = cx + dx, ny = cy + dy;
                        if (nx < 0 || ny < 0 || nx >= cellsX_ || ny >= cellsY_)
                            continue;
                        const int next = ny * cellsX_ + nx;
                        if (blocked[next] && !seen[next])
                        {
                            seen[next] = 1;
                            stack.push_back(next);
                        }
                    }
            }
            largest = std::max(largest, std::max(maxX - minX, maxY - minY) + 1);
        }
        return largest;
    }

    double HolonomicHeuristic::costToGo(double x, double y) const
    {
        if (distance_.empty())
            return 0.0;
        const int cx = std::clamp(static_cast<int>(std::floor((x - originX_) / resolution_)), 0, cellsX_ - 1);
        const int cy = std::clamp(static_cast<int>(std::floor((y - originY_) / resolution_)), 0, cellsY_ - 1);
        const double gridDistance = distance_[static_cast<std::size_t>(cy) * cellsX_ + cx];
        if (!std::isfinite(gridDistance))
            return gridDistance;
        // The axle may sit anywhere in its cell and in the goal's: two cell diagonals of slack.
        return std::max(0.0, gridDistance - 2.0 * std::sqrt(2.0) * resolution_) / kOctileOverEstimate;
    }

    bool HolonomicHeuristic::reachable(double x, double y) const
    {
        return std::isfinite(costToGo(x, y));
    }
}  // namespace ompl_pushr::detail
