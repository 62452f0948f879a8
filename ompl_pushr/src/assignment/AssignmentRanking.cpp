#include "ompl_pushr/assignment/AssignmentRanking.h"

#include <algorithm>
#include <functional>
#include <stdexcept>
#include <string>

#include "ompl_pushr/assignment/GridDistanceCache.h"

namespace ompl_pushr
{
    std::vector<RankedAssignment> rankAssignments(const Scenario &scenario, const AssignmentOptions &options,
                                                  std::size_t maxAssignments)
    {
        const std::shared_ptr<const GridMap> grid = scenarioGrid(scenario, options.cellSize);
        const GridDistanceCache distances(grid);
        const std::size_t robots = scenario.robotCount();
        const std::size_t blocks = scenario.blockCount();
        if (robots == 0 && blocks > 0)
            throw std::invalid_argument("rankAssignments: the scenario has blocks but no robots");

        const auto indexOf = [&](const Pose2 &pose)
        {
            const GridCell cell = grid->cellOf(pose.x, pose.y);
            if (!grid->isFree(cell))
                throw std::invalid_argument("rankAssignments: cell " + toString(cell) + " is blocked or outside");
            return grid->indexOf(cell);
        };
        std::vector<int> pickup(blocks);
        std::vector<int> delivery(blocks);
        std::vector<long> pushLength(blocks);
        for (std::size_t j = 0; j < blocks; ++j)
        {
            pickup[j] = indexOf(scenario.blocks[j].start);
            delivery[j] = indexOf(scenario.blocks[j].goal);
            const int push = distances.distance(pickup[j], delivery[j]);
            if (push == GridDistanceCache::kUnreachable)
                throw std::invalid_argument("rankAssignments: block " + std::to_string(j) +
                                            " cannot reach its goal cell");
            pushLength[j] = push;
        }
        std::vector<int> current(robots);
        for (std::size_t i = 0; i < robots; ++i)
            current[i] = indexOf(scenario.robots[i].start);

        std::vector<RankedAssignment> ranking;
        RankedAssignment partial;
        partial.blocksOfRobot.assign(robots, {});
        std::vector<char> done(blocks, 0);

        // One round: robot i takes one of the blocks left or idles, so that the round gives out
        // min(robots, blocks left) blocks; then the next round starts from the goal cells.
        std::function<void(std::size_t, std::size_t, std::size_t, double)> assignRobot;
        std::function<void(double)> startRound = [&](double cost)
        {
            const std::size_t left = static_cast<std::size_t>(std::count(done.begin(), done.end(), 0));
            if (left == 0)
            {
                if (ranking.size() >= maxAssignments)
                    throw std::invalid_argument("rankAssignments: more than " + std::to_string(maxAssignments) +
                                                " assignments");
                ranking.push_back(partial);
                ranking.back().cost = cost;
                return;
            }
            assignRobot(0, 0, std::min(robots, left), cost);
        };
        std::vector<char> takenThisRound(blocks, 0);
        assignRobot = [&](std::size_t robot, std::size_t given, std::size_t quota, double cost)
        {
            if (given == quota)
            {
                // Blocks taken this round become done only now, so a robot cannot take two.
                std::vector<std::size_t> taken;
                for (std::size_t j = 0; j < blocks; ++j)
                    if (takenThisRound[j])
                        taken.push_back(j);
                for (std::size_t j : taken)
                {
                    takenThisRound[j] = 0;
                    done[j] = 1;
                }
                startRound(cost);
                for (std::size_t j : taken)
                {
                    done[j] = 0;
                    takenThisRound[j] = 1;
                }
                return;
            }
            if (robots - robot < quota - given)
                return;
            if (robots - robot > quota - given)
                assignRobot(robot + 1, given, quota, cost);  // this robot idles this round
            for (std::size_t j = 0; j < blocks; ++j)
            {
                if (done[j] || takenThisRound[j])
                    continue;
                const int approach = distances.distance(current[robot], pickup[j]);
                if (approach == GridDistanceCache::kUnreachable)
                    continue;
                takenThisRound[j] = 1;
                const int from = current[robot];
                current[robot] = delivery[j];
                partial.blocksOfRobot[robot].push_back(static_cast<int>(j));
                assignRobot(robot + 1, given + 1, quota, cost + approach + pushLength[j]);
                partial.blocksOfRobot[robot].pop_back();
                current[robot] = from;
                takenThisRound[j] = 0;
            }
        };
        startRound(0.0);
        if (ranking.empty())
            throw std::invalid_argument("rankAssignments: no assignment lets the robots reach every block");

        std::sort(ranking.begin(), ranking.end(),
                  [](const RankedAssignment &a, const RankedAssignment &b)
                  { return a.cost != b.cost ? a.cost < b.cost : a.blocksOfRobot < b.blocksOfRobot; });
        return ranking;
    }

    const RankedAssignment &medianAssignment(const std::vector<RankedAssignment> &ranking)
    {
        if (ranking.empty())
            throw std::invalid_argument("medianAssignment: empty ranking");
        // Of k assignments the (floor(k/2)+1)-th: the paper's "manual TA" (Sec. V-A).
        return ranking[ranking.size() / 2];
    }
}  // namespace ompl_pushr
