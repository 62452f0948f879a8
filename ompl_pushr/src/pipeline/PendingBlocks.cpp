#include "ompl_pushr/pipeline/PendingBlocks.h"

namespace ompl_pushr
{
    PendingScenario pendingBlocks(const Scenario &scenario, double tolerance)
    {
        PendingScenario pending;
        pending.scenario = scenario;
        pending.scenario.blocks.clear();
        std::vector<int> newIndex(scenario.blockCount(), -1);
        for (std::size_t j = 0; j < scenario.blockCount(); ++j)
        {
            const Block &block = scenario.blocks[j];
            if (isAtGoal(block, tolerance))
            {
                pending.delivered.push_back(static_cast<int>(j));
                pending.scenario.boxObstacles.push_back(
                    {block.start.x, block.start.y, block.start.yaw, 0.5 * block.size, 0.5 * block.size});
                continue;
            }
            newIndex[j] = static_cast<int>(pending.scenario.blocks.size());
            pending.originalBlock.push_back(static_cast<int>(j));
            pending.scenario.blocks.push_back(block);
        }
        if (scenario.givenAssignment)
            for (std::vector<int> &blocks : *pending.scenario.givenAssignment)
            {
                std::vector<int> kept;
                for (const int block : blocks)
                    if (block >= 0 && static_cast<std::size_t>(block) < newIndex.size() && newIndex[block] >= 0)
                        kept.push_back(newIndex[block]);
                blocks = std::move(kept);
            }
        return pending;
    }

    Plan nothingToMovePlan(const Scenario &scenario)
    {
        Plan plan;
        plan.scenarioName = scenario.name;
        plan.status = PlanningStatus::Solved;
        plan.message = "every block starts on its goal: nothing to move";
        plan.assignmentSource = "none";
        plan.blocksOfRobot.assign(scenario.robotCount(), {});
        for (const Robot &robot : scenario.robots)
            plan.trajectories.push_back({{0.0, robot.start, Direction::Stopped, Phase::Wait}});
        plan.valid = true;  // nothing moves, and the loader checked that the starts are free
        return plan;
    }

    Plan withOriginalBlocks(Plan plan, const PendingScenario &pending)
    {
        const auto original = [&](int block)
        {
            return block >= 0 && static_cast<std::size_t>(block) < pending.originalBlock.size()
                       ? pending.originalBlock[static_cast<std::size_t>(block)]
                       : block;
        };
        for (std::vector<int> &round : plan.rounds)
            for (int &block : round)
                block = original(block);
        for (std::vector<int> &blocks : plan.blocksOfRobot)
            for (int &block : blocks)
                block = original(block);
        return plan;
    }
}  // namespace ompl_pushr
