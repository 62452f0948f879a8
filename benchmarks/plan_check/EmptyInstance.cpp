#include "EmptyInstance.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>
#include <stdexcept>
#include <vector>

namespace ompl_pushr::benchmark
{
    namespace
    {
        struct Spot
        {
            int x, y;
        };

        /** \e count integer points 3 m or more inside the map, pairwise at least \e spacing apart (a grid of
            cells of that size keeps the rejection test local); with \e near, point i within \e radius of
            near[i]. */
        std::vector<Spot> scatter(std::mt19937 &random, unsigned count, unsigned size, double spacing,
                                  const std::vector<Spot> &near = {}, double radius = 0.0)
        {
            const int margin = 3;
            if (size < 2 * margin + 1 || count * spacing * spacing * 2.0 > static_cast<double>(size * size))
                throw std::runtime_error("the map is too small for that many cars");
            std::uniform_int_distribution<int> coordinate(margin, static_cast<int>(size) - margin);
            const int cells = static_cast<int>(std::ceil(size / spacing)) + 1;
            std::vector<std::vector<Spot>> grid(static_cast<std::size_t>(cells * cells));
            std::vector<Spot> spots;
            std::uniform_int_distribution<int> offset(-static_cast<int>(radius), static_cast<int>(radius));
            const int high = static_cast<int>(size) - margin;
            while (spots.size() < count)
            {
                Spot spot{coordinate(random), coordinate(random)};
                if (!near.empty())
                    spot = {std::clamp(near[spots.size()].x + offset(random), margin, high),
                            std::clamp(near[spots.size()].y + offset(random), margin, high)};
                const int cx = static_cast<int>(spot.x / spacing), cy = static_cast<int>(spot.y / spacing);
                bool free = true;
                for (int gx = std::max(0, cx - 1); free && gx <= std::min(cells - 1, cx + 1); ++gx)
                    for (int gy = std::max(0, cy - 1); free && gy <= std::min(cells - 1, cy + 1); ++gy)
                        for (const Spot &other : grid[gx * cells + gy])
                            free = free && std::hypot(spot.x - other.x, spot.y - other.y) >= spacing;
                if (!free)
                    continue;
                grid[cx * cells + cy].push_back(spot);
                spots.push_back(spot);
            }
            return spots;
        }
    }  // namespace

    void writeEmptyClcbsInstance(const std::string &path, unsigned agents, unsigned size, std::uint32_t seed,
                                 double goalRadius, double spacing)
    {
        std::mt19937 random(seed);
        const std::vector<Spot> starts = scatter(random, agents, size, spacing);
        const std::vector<Spot> goals = goalRadius > 0.0 ? scatter(random, agents, size, spacing, starts, goalRadius)
                                                         : scatter(random, agents, size, spacing);
        const char *headings[] = {"0", "1.57", "3.14", "-1.57"};
        std::uniform_int_distribution<int> heading(0, 3);
        std::ofstream out(path);
        out << "map:\n  dimensions: [" << size << ", " << size << "]\n  obstacles: []\nagents:\n";
        for (unsigned i = 0; i < agents; ++i)
        {
            out << "  - name: agent" << i << "\n    start: [" << starts[i].x << ", " << starts[i].y << ", "
                << headings[heading(random)] << "]\n";
            out << "    goal: [" << goals[i].x << ", " << goals[i].y << ", " << headings[heading(random)] << "]\n";
        }
        if (!out)
            throw std::runtime_error("cannot write " + path);
    }
}  // namespace ompl_pushr::benchmark
