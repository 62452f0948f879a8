#include "ompl_pushr/assignment/ScenarioAssignment.h"

#include <chrono>
#include <stdexcept>

#include "ompl_pushr/assignment/ECBSTA.h"

namespace ompl_pushr
{
    std::shared_ptr<GridMap> scenarioGrid(const Scenario &scenario, double cellSize)
    {
        if (cellSize <= 0.0)
        {
            if (!(scenario.scale > 0.0))
                throw std::invalid_argument("scenarioGrid: the scenario's scale must be positive");
            cellSize = 1.0 / scenario.scale;
        }
        auto grid = std::make_shared<GridMap>(GridMap::covering(scenario.bounds, cellSize));
        grid->blockObstacles(scenario.boxObstacles, scenario.circleObstacles);
        // A valid scenario's robot starts, block starts and goals are free under the exact footprints; a cell
        // that an obstacle merely grazes must not make a task impossible on the coarse grid.
        const auto keepFree = [&grid](const Pose2 &pose)
        {
            const GridCell cell = grid->cellOf(pose.x, pose.y);
            if (grid->contains(cell))
                grid->setBlocked(cell, false);
        };
        for (const Robot &robot : scenario.robots)
            keepFree(robot.start);
        for (const Block &block : scenario.blocks)
        {
            keepFree(block.start);
            keepFree(block.goal);
        }
        return grid;
    }

    ScenarioAssignment assignScenario(const Scenario &scenario, const AssignmentOptions &options,
                                      const ompl::base::PlannerTerminationCondition &ptc)
    {
        const auto started = std::chrono::steady_clock::now();
        const auto finish = [&](ScenarioAssignment &result)
        {
            result.runtime = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
            return result;
        };

        ScenarioAssignment result;
        const std::size_t robots = scenario.robotCount();
        result.blocksOfRobot.assign(robots, {});
        const std::shared_ptr<const GridMap> grid = scenarioGrid(scenario, options.cellSize);
        result.grid = grid;

        std::vector<GridCell> current;
        for (const Robot &robot : scenario.robots)
            current.push_back(grid->cellOf(robot.start.x, robot.start.y));
        std::vector<std::vector<GridCell>> blockTasks;
        for (const Block &block : scenario.blocks)
            blockTasks.push_back(
                {grid->cellOf(block.start.x, block.start.y), grid->cellOf(block.goal.x, block.goal.y)});

        std::vector<int> remaining(scenario.blockCount());
        for (std::size_t j = 0; j < remaining.size(); ++j)
            remaining[j] = static_cast<int>(j);

        if (robots == 0)
        {
            result.status = remaining.empty() ? PlanningStatus::Solved : PlanningStatus::Infeasible;
            result.message = remaining.empty() ? "nothing to assign" : "the scenario has blocks but no robots";
            return finish(result);
        }

        while (!remaining.empty())
        {
            TaskAssignmentProblem problem;
            problem.grid = grid;
            problem.starts = current;
            for (int block : remaining)
                problem.tasks.push_back(blockTasks[static_cast<std::size_t>(block)]);
            problem.pickupBlocksCell = options.blocksAreObstacles;
            problem.goalWaitsFree = options.goalWaitsFree;

            ECBSTA solver(std::move(problem));
            solver.setSuboptimality(options.suboptimality);
            solver.setMaxAssignments(options.maxAssignments);
            const TaskAssignmentSolution solution = solver.solve(ptc);
            const std::string roundName = "round " + std::to_string(result.rounds.size() + 1);
            if (!solution.solved())
            {
                result.status = solution.status;
                result.message = roundName + ": " + solution.message;
                return finish(result);
            }

            AssignmentRound round;
            round.startCells = current;
            round.cost = static_cast<double>(solution.cost);
            round.assignmentCost = static_cast<double>(solution.assignmentCost);
            round.lowerBound = static_cast<double>(solution.lowerBound);
            round.paths = solution.paths;
            round.taskOfRobot.assign(robots, -1);
            std::vector<char> assigned(remaining.size(), 0);
            for (std::size_t i = 0; i < robots; ++i)
            {
                const int task = solution.taskOfRobot[i];
                if (task < 0)
                    continue;
                const int block = remaining[static_cast<std::size_t>(task)];
                round.taskOfRobot[i] = block;
                result.blocksOfRobot[i].push_back(block);
                current[i] = blockTasks[static_cast<std::size_t>(block)].back();
                assigned[static_cast<std::size_t>(task)] = 1;
            }
            std::vector<int> left;
            for (std::size_t k = 0; k < remaining.size(); ++k)
                if (!assigned[k])
                    left.push_back(remaining[k]);
            if (left.size() == remaining.size())
            {
                result.status = PlanningStatus::Infeasible;
                result.message = roundName + ": no block could be assigned";
                return finish(result);
            }
            remaining = std::move(left);
            result.cost += round.cost;
            result.rounds.push_back(std::move(round));
        }
        result.status = PlanningStatus::Solved;
        result.message =
            std::to_string(result.rounds.size()) + " round(s), cost " + std::to_string(static_cast<long>(result.cost));
        return finish(result);
    }
}  // namespace ompl_pushr
