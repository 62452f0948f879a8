// Independent references for the assignment tests: a plan checker and a brute-force joint search.
// Neither shares code with the solver under test.
#ifndef OMPL_PUSHR_TESTS_ASSIGNMENT_TEST_SUPPORT_H
#define OMPL_PUSHR_TESTS_ASSIGNMENT_TEST_SUPPORT_H

#include <algorithm>
#include <cstdlib>
#include <functional>
#include <limits>
#include <map>
#include <queue>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "ompl_pushr/assignment/TaskAssignmentProblem.h"

namespace ompl_pushr::test
{
    inline GridCell cellOfPath(const std::vector<GridCell> &path, std::size_t t)
    {
        return t < path.size() ? path[t] : path.back();
    }

    /** Every violation of the problem's rules by a solution: paths that jump, leave the free cells or
        skip their task's cells; vertex, swap and block ("slider") conflicts; a wrong task count or
        cost. Empty if the solution is valid. */
    inline std::vector<std::string> checkSolution(const TaskAssignmentProblem &problem,
                                                  const TaskAssignmentSolution &solution)
    {
        std::vector<std::string> problems;
        const auto report = [&](const std::string &text)
        {
            if (problems.size() < 20)
                problems.push_back(text);
        };
        const std::size_t n = problem.robotCount();
        const std::size_t m = problem.taskCount();
        if (solution.paths.size() != n || solution.taskOfRobot.size() != n || solution.pathCosts.size() != n)
        {
            report("wrong number of paths or tasks");
            return problems;
        }
        std::set<int> usedTasks;
        std::size_t assigned = 0;
        for (std::size_t i = 0; i < n; ++i)
        {
            const int task = solution.taskOfRobot[i];
            if (task < 0)
                continue;
            ++assigned;
            if (task >= static_cast<int>(m) || !usedTasks.insert(task).second)
                report("task " + std::to_string(task) + " assigned twice or out of range");
            else if (!problem.isEligible(i, static_cast<std::size_t>(task)))
                report("robot " + std::to_string(i) + " may not take task " + std::to_string(task));
        }
        if (problem.eligible.empty() && assigned != std::min(n, m))
            report("assigned " + std::to_string(assigned) + " tasks, expected " + std::to_string(std::min(n, m)));

        std::vector<int> pickupTime(n, -1);
        long total = 0;
        std::size_t horizon = 0;
        for (std::size_t i = 0; i < n; ++i)
        {
            const auto &path = solution.paths[i];
            const std::string who = "robot " + std::to_string(i);
            if (path.empty() || path.front() != problem.starts[i])
            {
                report(who + " does not start at its start cell");
                continue;
            }
            horizon = std::max(horizon, path.size());
            for (std::size_t t = 0; t < path.size(); ++t)
            {
                if (!problem.grid->isFree(path[t]))
                    report(who + " enters a blocked cell at t=" + std::to_string(t));
                if (t > 0 && std::abs(path[t].x - path[t - 1].x) + std::abs(path[t].y - path[t - 1].y) > 1)
                    report(who + " jumps at t=" + std::to_string(t));
            }
            // Waypoints in order, each at its first visit after the previous one.
            std::size_t done = 0;
            const int task = solution.taskOfRobot[i];
            const std::vector<GridCell> none;
            const auto &waypoints = task >= 0 ? problem.tasks[static_cast<std::size_t>(task)] : none;
            std::vector<std::size_t> visitTime;
            for (std::size_t t = 0; t < path.size(); ++t)
                while (done < waypoints.size() && path[t] == waypoints[done])
                {
                    visitTime.push_back(t);
                    ++done;
                }
            if (done != waypoints.size())
                report(who + " misses a cell of its task");
            else if (!waypoints.empty() && path.back() != waypoints.back())
                report(who + " does not rest at its task's last cell");
            if (waypoints.size() >= 2 && problem.pickupBlocksCell && !visitTime.empty())
                pickupTime[i] = static_cast<int>(visitTime.front());

            // Cost: rest time, or paid steps when waiting at the goal is free.
            long cost = static_cast<long>(path.size()) - 1;
            if (problem.goalWaitsFree)
            {
                cost = 0;
                std::size_t reached = 0;
                for (std::size_t t = 1; t < path.size(); ++t)
                {
                    while (reached < waypoints.size() && path[t - 1] == waypoints[reached])
                        ++reached;
                    const bool complete = reached == waypoints.size();
                    const bool waitFree =
                        complete && path[t] == path[t - 1] && (waypoints.empty() || path[t] == waypoints.back());
                    cost += waitFree ? 0 : 1;
                }
            }
            if (cost != solution.pathCosts[i])
                report(who + " has cost " + std::to_string(solution.pathCosts[i]) + ", recomputed " +
                       std::to_string(cost));
            total += cost;
        }
        if (total != solution.cost)
            report("total cost " + std::to_string(solution.cost) + ", recomputed " + std::to_string(total));

        for (std::size_t t = 0; t < horizon + 1; ++t)
            for (std::size_t i = 0; i < n; ++i)
                for (std::size_t j = 0; j < n; ++j)
                {
                    if (i == j || solution.paths[i].empty() || solution.paths[j].empty())
                        continue;
                    const GridCell a = cellOfPath(solution.paths[i], t);
                    const GridCell b = cellOfPath(solution.paths[j], t);
                    if (i < j && a == b)
                        report("vertex conflict of robots " + std::to_string(i) + " and " + std::to_string(j) +
                               " at t=" + std::to_string(t));
                    if (i < j && a != cellOfPath(solution.paths[i], t + 1) &&
                        a == cellOfPath(solution.paths[j], t + 1) && b == cellOfPath(solution.paths[i], t + 1))
                        report("swap of robots " + std::to_string(i) + " and " + std::to_string(j) +
                               " at t=" + std::to_string(t));
                    if (pickupTime[i] >= 0 && t >= 1 && static_cast<int>(t) < pickupTime[i] &&
                        b == problem.tasks[static_cast<std::size_t>(solution.taskOfRobot[i])].front())
                        report("robot " + std::to_string(j) + " in robot " + std::to_string(i) +
                               "'s block cell before pickup at t=" + std::to_string(t));
                }
        return problems;
    }

    /** Every assignment of min(n, m) tasks to distinct robots that may take them. */
    inline std::vector<std::vector<int>> allAssignments(const TaskAssignmentProblem &problem)
    {
        const std::size_t robots = problem.robotCount();
        const std::size_t tasks = problem.taskCount();
        std::vector<std::vector<int>> result;
        const std::size_t quota = std::min(robots, tasks);
        std::vector<int> current(robots, -1);
        std::vector<char> used(tasks, 0);
        std::function<void(std::size_t, std::size_t)> recurse = [&](std::size_t robot, std::size_t given)
        {
            if (robot == robots)
            {
                if (given == quota)
                    result.push_back(current);
                return;
            }
            if (robots - robot > quota - given)
                recurse(robot + 1, given);
            if (given == quota)
                return;
            for (std::size_t j = 0; j < tasks; ++j)
                if (!used[j] && problem.isEligible(robot, j))
                {
                    used[j] = 1;
                    current[robot] = static_cast<int>(j);
                    recurse(robot + 1, given + 1);
                    current[robot] = -1;
                    used[j] = 0;
                }
        };
        recurse(0, 0);
        return result;
    }

    /** The optimal cost of a fixed assignment by Dijkstra over the joint state (every robot's cell,
        visited waypoints and, for the rest-time objective, whether it has stopped for good), with the
        same rules as the solver but none of its code. kInfeasible if no joint plan exists. Only for
        tiny grids and two or three robots. */
    constexpr long kInfeasible = std::numeric_limits<long>::max();

    inline long jointOptimum(const TaskAssignmentProblem &problem, const std::vector<int> &taskOfRobot)
    {
        const GridMap &grid = *problem.grid;
        const std::size_t n = problem.robotCount();
        const bool freeWaits = problem.goalWaitsFree;
        std::vector<std::vector<int>> waypoints(n);
        std::vector<bool> holdsBlock(n, false);
        for (std::size_t i = 0; i < n; ++i)
            if (taskOfRobot[i] >= 0)
            {
                for (const GridCell &cell : problem.tasks[static_cast<std::size_t>(taskOfRobot[i])])
                    waypoints[i].push_back(grid.indexOf(cell));
                holdsBlock[i] = problem.pickupBlocksCell && waypoints[i].size() >= 2;
            }
        // Per robot: cell, waypoints done, stopped (rest-time objective only).
        struct Robot
        {
            int cell;
            int done;
            bool stopped;
            bool operator<(const Robot &o) const
            {
                return std::tie(cell, done, stopped) < std::tie(o.cell, o.done, o.stopped);
            }
        };
        using Joint = std::vector<Robot>;
        const auto advance = [&](std::size_t i, int done, int cell)
        {
            while (done < static_cast<int>(waypoints[i].size()) && waypoints[i][done] == cell)
                ++done;
            return done;
        };
        const auto complete = [&](std::size_t i, const Robot &robot)
        {
            return robot.done == static_cast<int>(waypoints[i].size()) &&
                   (waypoints[i].empty() || robot.cell == waypoints[i].back());
        };
        Joint start(n);
        for (std::size_t i = 0; i < n; ++i)
            start[i] = {grid.indexOf(problem.starts[i]), advance(i, 0, grid.indexOf(problem.starts[i])), false};
        const auto isGoal = [&](const Joint &joint)
        {
            for (std::size_t i = 0; i < n; ++i)
                if (!(freeWaits ? complete(i, joint[i]) : joint[i].stopped))
                    return false;
            return true;
        };

        std::map<Joint, long> best;
        using Entry = std::pair<long, Joint>;
        std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
        best[start] = 0;
        queue.push({0, start});
        // Options per robot: stop for good (rest-time objective), wait, or one of four moves.
        const int dx[] = {0, 1, -1, 0, 0};
        const int dy[] = {0, 0, 0, 1, -1};
        while (!queue.empty())
        {
            auto [cost, joint] = queue.top();
            queue.pop();
            if (cost != best[joint])
                continue;
            if (isGoal(joint))
                return cost;
            std::vector<std::vector<std::pair<Robot, int>>> options(n);  // next robot state, step cost
            for (std::size_t i = 0; i < n; ++i)
            {
                const Robot &robot = joint[i];
                if (robot.stopped)
                {
                    options[i].push_back({robot, 0});
                    continue;
                }
                if (!freeWaits && complete(i, robot))
                    options[i].push_back({{robot.cell, robot.done, true}, 0});
                const GridCell here = grid.cellAt(robot.cell);
                for (int k = 0; k < 5; ++k)
                {
                    const GridCell there{here.x + dx[k], here.y + dy[k]};
                    if (!grid.isFree(there))
                        continue;
                    const int cell = grid.indexOf(there);
                    const bool freeWait = freeWaits && k == 0 && complete(i, robot);
                    options[i].push_back({{cell, advance(i, robot.done, cell), false}, freeWait ? 0 : 1});
                }
            }
            Joint next(n);
            std::function<void(std::size_t, long)> combine = [&](std::size_t i, long stepCost)
            {
                if (i == n)
                {
                    for (std::size_t a = 0; a < n; ++a)
                        for (std::size_t b = 0; b < n; ++b)
                        {
                            if (a == b)
                                continue;
                            if (a < b && next[a].cell == next[b].cell)
                                return;
                            if (a < b && next[a].cell == joint[b].cell && next[b].cell == joint[a].cell &&
                                next[a].cell != joint[a].cell)
                                return;
                            if (holdsBlock[a] && next[a].done == 0 && next[b].cell == waypoints[a][0])
                                return;  // in a's block cell before a has collected it
                        }
                    const long total = cost + stepCost;
                    auto found = best.find(next);
                    if (found == best.end() || total < found->second)
                    {
                        best[next] = total;
                        queue.push({total, next});
                    }
                    return;
                }
                for (const auto &[robot, step] : options[i])
                {
                    next[i] = robot;
                    combine(i + 1, stepCost + step);
                }
            };
            combine(0, 0);
        }
        return kInfeasible;
    }

    /** The optimum over all assignments, kInfeasible if none has a joint plan. */
    inline long bruteForceOptimum(const TaskAssignmentProblem &problem)
    {
        long best = kInfeasible;
        for (const auto &assignment : allAssignments(problem))
            best = std::min(best, jointOptimum(problem, assignment));
        return best;
    }

    /** A random small problem: distinct free start cells, tasks of one or two cells with distinct
        first cells (blocks) and distinct last cells. */
    inline TaskAssignmentProblem randomProblem(std::mt19937 &rng, int width, int height, std::size_t robots,
                                               std::size_t tasks, int obstacles, int cellsPerTask)
    {
        auto grid = std::make_shared<GridMap>(width, height);
        std::uniform_int_distribution<int> x(0, width - 1);
        std::uniform_int_distribution<int> y(0, height - 1);
        for (int k = 0; k < obstacles; ++k)
            grid->setBlocked({x(rng), y(rng)});
        std::vector<GridCell> free;
        for (int cy = 0; cy < height; ++cy)
            for (int cx = 0; cx < width; ++cx)
                if (grid->isFree({cx, cy}))
                    free.push_back({cx, cy});
        TaskAssignmentProblem problem;
        problem.grid = grid;
        std::shuffle(free.begin(), free.end(), rng);
        for (std::size_t i = 0; i < robots; ++i)
            problem.starts.push_back(free[i % free.size()]);
        std::shuffle(free.begin(), free.end(), rng);
        std::vector<GridCell> firsts(free.begin(), free.end());
        std::shuffle(free.begin(), free.end(), rng);
        for (std::size_t j = 0; j < tasks; ++j)
        {
            std::vector<GridCell> cells{firsts[j % firsts.size()]};
            if (cellsPerTask >= 2)
                cells.push_back(free[j % free.size()]);
            problem.tasks.push_back(cells);
        }
        return problem;
    }
}  // namespace ompl_pushr::test

#endif
