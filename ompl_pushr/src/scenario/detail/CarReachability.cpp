#include "CarReachability.h"

#include <cmath>
#include <cstdint>

#include "ompl_pushr/state_spaces/CarKinematics.h"
#include "ompl_pushr/validity/Collision2D.h"

namespace ompl_pushr::detail
{
    namespace
    {
        constexpr double kGridCell = 0.05;  ///< metres, the disc-centre grid
        constexpr int kCellsPerState = 2;   ///< the search's position cells are 0.1 m, centred on grid points
        constexpr int kHeadings = 24;       ///< heading cells; a turning motion changes the heading by one
        constexpr int kDiscs = 3;

        double headingOf(int h)
        {
            return -M_PI + (h + 0.5) * (2.0 * M_PI / kHeadings);
        }
    }  // namespace

    CarReachability::CarReachability(const WorkspaceBounds &bounds, double margin, const Footprint &footprint,
                                     double turningRadius, const std::vector<OrientedBox> &obstacles)
        : minX_(bounds.minX - margin), minY_(bounds.minY - margin)
    {
        // Three discs, each covering a third of the footprint's length and its whole width; the grid's
        // rounding of a centre (half a diagonal) is added to the radius.
        const double third = footprint.length() / kDiscs;
        const double radius = std::hypot(0.5 * third, footprint.halfWidth) + kGridCell * M_SQRT1_2;
        columns_ = static_cast<int>((bounds.width() + 2.0 * margin) / kGridCell) + 1;
        rows_ = static_cast<int>((bounds.height() + 2.0 * margin) / kGridCell) + 1;
        free_.assign(static_cast<std::size_t>(columns_) * static_cast<std::size_t>(rows_), 0);
        for (int r = 0; r < rows_; ++r)
            for (int c = 0; c < columns_; ++c)
            {
                const double x = minX_ + c * kGridCell, y = minY_ + r * kGridCell;
                bool free = x - radius >= minX_ && y - radius >= minY_ && x + radius <= bounds.maxX + margin &&
                            y + radius <= bounds.maxY + margin;
                for (std::size_t o = 0; free && o < obstacles.size(); ++o)
                    free = !overlaps(obstacles[o], Circle{x, y, radius});
                free_[static_cast<std::size_t>(r * columns_ + c)] = free ? 1 : 0;
            }
        buildMotions(footprint, turningRadius);
    }

    void CarReachability::buildMotions(const Footprint &footprint, double turningRadius)
    {
        // Arcs as long as one heading cell of turn at the tightest radius, and straights as long.
        const double step = turningRadius * 2.0 * M_PI / kHeadings;
        const double third = footprint.length() / kDiscs;
        const auto toGrid = [](double metres) { return static_cast<int>(std::lround(metres / kGridCell)); };
        motions_.assign(kHeadings, {});
        for (int h = 0; h < kHeadings; ++h)
            for (const double direction : {1.0, -1.0})
                for (const int turn : {-1, 0, 1})
                {
                    Motion motion;
                    motion.reverse = direction < 0.0;
                    motion.headingChange = turn * static_cast<int>(direction);
                    const Pose2 from{0.0, 0.0, headingOf(h)};
                    const Pose2 to = advanceAlongArc(from, turn / turningRadius, direction * step);
                    motion.dx = kCellsPerState * static_cast<int>(std::lround(to.x / (kGridCell * kCellsPerState)));
                    motion.dy = kCellsPerState * static_cast<int>(std::lround(to.y / (kGridCell * kCellsPerState)));
                    for (const double fraction : {0.5, 1.0})
                    {
                        const Pose2 pose = advanceAlongArc(from, turn / turningRadius, fraction * direction * step);
                        for (int i = 0; i < kDiscs; ++i)
                        {
                            const double offset = -footprint.back + (i + 0.5) * third;
                            motion.discs.emplace_back(toGrid(pose.x + offset * std::cos(pose.yaw)),
                                                      toGrid(pose.y + offset * std::sin(pose.yaw)));
                        }
                    }
                    motions_[static_cast<std::size_t>(h)].push_back(motion);
                }
    }

    bool CarReachability::gridFree(int c, int r) const
    {
        return c >= 0 && r >= 0 && c < columns_ && r < rows_ && free_[static_cast<std::size_t>(r * columns_ + c)] != 0;
    }

    std::vector<bool> CarReachability::reachable(const Pose2 &start, const std::vector<Pose2> &targets, bool reverse,
                                                 double positionTolerance, double headingTolerance) const
    {
        const int columns = columns_ / kCellsPerState + 1, rows = rows_ / kCellsPerState + 1;
        const auto stateOf = [&](int c, int r, int h)
        { return (static_cast<std::size_t>(r) * columns + c) * kHeadings + h; };
        const auto snap = [&](double value)
        { return kCellsPerState * static_cast<int>(std::lround(value / (kGridCell * kCellsPerState))); };
        const auto headingCell = [](double yaw)
        { return static_cast<int>(std::floor((normalizeAngle(yaw) + M_PI) / (2.0 * M_PI) * kHeadings)) % kHeadings; };

        std::vector<bool> reached(targets.size(), false);
        std::size_t remaining = targets.size();
        std::vector<char> visited(static_cast<std::size_t>(columns) * rows * kHeadings, 0);
        struct State
        {
            int c, r, h;  ///< c, r in grid cells (even), h heading cell
        };
        std::vector<State> open{{snap(start.x - minX_), snap(start.y - minY_), headingCell(start.yaw)}};
        const double tolerance = std::max(headingTolerance, M_PI / kHeadings);
        for (std::size_t next = 0; next < open.size() && remaining > 0; ++next)
        {
            const State s = open[next];
            const Pose2 pose{minX_ + s.c * kGridCell, minY_ + s.r * kGridCell, headingOf(s.h)};
            for (std::size_t t = 0; t < targets.size(); ++t)
                if (!reached[t] && distanceXY(pose, targets[t]) <= positionTolerance &&
                    std::abs(angleDifference(pose.yaw, targets[t].yaw)) <= tolerance)
                {
                    reached[t] = true;
                    --remaining;
                }
            for (const Motion &motion : motions_[static_cast<std::size_t>(s.h)])
            {
                const State to{s.c + motion.dx, s.r + motion.dy, (s.h + motion.headingChange + kHeadings) % kHeadings};
                if ((motion.reverse && !reverse) || to.c < 0 || to.r < 0 || to.c >= columns_ || to.r >= rows_)
                    continue;
                const std::size_t index = stateOf(to.c / kCellsPerState, to.r / kCellsPerState, to.h);
                if (visited[index] != 0)
                    continue;
                bool clear = true;
                for (std::size_t d = 0; clear && d < motion.discs.size(); ++d)
                    clear = gridFree(s.c + motion.discs[d].first, s.r + motion.discs[d].second);
                if (!clear)
                    continue;
                visited[index] = 1;
                open.push_back(to);
            }
        }
        return reached;
    }
}  // namespace ompl_pushr::detail
