#include "PriorityRepair.h"

#include <algorithm>
#include <climits>
#include <numeric>

#include "LowLevelSearch.h"

namespace ompl_pushr::ecbsta
{
    PriorityRepair::PriorityRepair(const GridDistanceCache &distances, const std::vector<TaskCells> &tasks,
                                   std::vector<int> startCells, bool goalWaitsFree,
                                   const ompl::base::PlannerTerminationCondition &ptc)
        : distances_(distances),
          tasks_(tasks),
          startCells_(std::move(startCells)),
          goalWaitsFree_(goalWaitsFree),
          ptc_(ptc),
          nobody_(distances.grid().cellCount(), PlanSet{}, 0, tasks)
    {
    }

    std::optional<OccupancyGrid> PriorityRepair::obstaclesOf(const PlanSet &plans, std::size_t except) const
    {
        int horizon = 0;
        for (const auto &plan : plans)
            if (plan)
                horizon = std::max(horizon, plan->restTime());
        if (!OccupancyGrid::fits(distances_.grid().cellCount(), horizon))
            return std::nullopt;
        std::optional<OccupancyGrid> obstacles(std::in_place, distances_.grid().cellCount(), tasks_);
        for (std::size_t robot = 0; robot < plans.size(); ++robot)
            if (robot != except && plans[robot])
                obstacles->add(robot, *plans[robot]);
        return obstacles;
    }

    std::shared_ptr<AgentPlan> PriorityRepair::replan(const OccupancyGrid &obstacles, std::size_t robot, int task,
                                                      long costLimit)
    {
        static const Constraints kNone;
        LowLevelRequest request;
        request.distances = &distances_;
        request.start = startCells_[robot];
        request.task = task >= 0 ? &tasks_[static_cast<std::size_t>(task)] : nullptr;
        request.constraints = &kNone;
        request.others = &nobody_;
        request.obstacles = &obstacles;
        request.suboptimality = 1.0;
        request.goalWaitsFree = goalWaitsFree_;
        request.costLimit = static_cast<int>(std::clamp<long>(costLimit, -1, INT_MAX));
        request.ptc = &ptc_;
        LowLevelResult result = planAgent(request);
        expansions_ += result.expansions;
        if (result.outcome == LowLevelResult::Outcome::Aborted)
            aborted_ = true;
        if (result.outcome != LowLevelResult::Outcome::Found)
            return nullptr;
        auto plan = std::make_shared<AgentPlan>(std::move(result.plan));
        plan->task = task;
        plan->constraints = std::make_shared<const Constraints>();
        return plan;
    }

    bool PriorityRepair::replanInOrder(PlanSet &plans, const std::vector<std::size_t> &order, long budget,
                                       const std::vector<long> &leastCost, std::size_t *failed)
    {
        std::vector<int> taskOf;
        taskOf.reserve(order.size());
        long pending = 0;  // least cost of the robots still to replan
        for (std::size_t robot : order)
        {
            taskOf.push_back(plans[robot]->task);
            plans[robot] = nullptr;
            pending += leastCost[robot];
        }
        std::optional<OccupancyGrid> obstacles = obstaclesOf(plans, plans.size());
        for (std::size_t k = 0; k < order.size(); ++k)
        {
            const std::size_t robot = order[k];
            pending -= leastCost[robot];
            if (obstacles)
                plans[robot] = replan(*obstacles, robot, taskOf[k], budget - pending);
            if (!obstacles || !plans[robot] || !OccupancyGrid::fits(obstacles->cellCount(), plans[robot]->restTime()))
            {
                if (failed)
                    *failed = obstacles ? k : 0;
                return false;
            }
            obstacles->add(robot, *plans[robot]);
            budget -= plans[robot]->cost;
        }
        return true;
    }

    long PriorityRepair::improve(PlanSet &plans, unsigned int sweeps)
    {
        long saved = 0;
        for (unsigned int sweep = 0; sweep < sweeps; ++sweep)
        {
            bool changed = false;
            std::optional<OccupancyGrid> obstacles = obstaclesOf(plans, plans.size());
            if (!obstacles)
                return saved;
            for (std::size_t robot = 0; robot < plans.size(); ++robot)
            {
                obstacles->remove(robot, *plans[robot]);
                auto better = replan(*obstacles, robot, plans[robot]->task, plans[robot]->cost - 1);
                if (aborted_)
                    return saved;
                // The current path avoids the same obstacles, so the optimum is never dearer. (With free
                // goal waits a cheaper path may rest later; the grid must still hold it.)
                if (better && OccupancyGrid::fits(obstacles->cellCount(), better->restTime()))
                {
                    saved += plans[robot]->cost - better->cost;
                    plans[robot] = std::move(better);
                    changed = true;
                }
                obstacles->add(robot, *plans[robot]);
            }
            if (!changed)
                break;
        }
        return saved;
    }

    std::vector<std::size_t> PriorityRepair::neighbourhood(const PlanSet &plans, std::size_t size, std::mt19937 &random,
                                                           const std::vector<long> &leastCost)
    {
        // Mostly the robots around the one that is delayed most (MAPF-LNS's agent-based
        // neighbourhood); every other time a random group, to leave local minima.
        std::vector<std::size_t> robots(plans.size());
        std::iota(robots.begin(), robots.end(), 0);
        std::shuffle(robots.begin(), robots.end(), random);
        if (++neighbourhoodsDrawn_ % 2 == 0)
            return {robots.begin(), robots.begin() + static_cast<long>(size)};

        std::vector<double> delays;
        for (std::size_t robot = 0; robot < plans.size(); ++robot)
            delays.push_back(static_cast<double>(std::max(0L, plans[robot]->cost - leastCost[robot])));
        if (std::all_of(delays.begin(), delays.end(), [](double delay) { return delay == 0.0; }))
            return {robots.begin(), robots.begin() + static_cast<long>(size)};
        const std::size_t delayed = std::discrete_distribution<std::size_t>(delays.begin(), delays.end())(random);

        // Who stands on the delayed robot's way: the robots in the cells of its path when nobody else
        // is around, at any time.
        std::vector<std::size_t> group{delayed};
        const auto alone = replan(OccupancyGrid(distances_.grid().cellCount(), tasks_), delayed, plans[delayed]->task);
        if (!alone)
            return group;
        std::vector<bool> onPath(distances_.grid().cellCount(), false);
        for (int cell : alone->cells)
            onPath[static_cast<std::size_t>(cell)] = true;
        for (std::size_t robot : robots)
        {
            if (group.size() >= size)
                break;
            if (robot == delayed)
                continue;
            const auto &cells = plans[robot]->cells;
            if (std::any_of(cells.begin(), cells.end(),
                            [&](int cell) { return onPath[static_cast<std::size_t>(cell)]; }))
                group.push_back(robot);
        }
        return group;
    }

    long PriorityRepair::reduce(PlanSet &plans, long target, unsigned int iterations, std::mt19937 &random,
                                const std::vector<long> &leastCost)
    {
        constexpr std::size_t kGroupSize = 8;
        long total = 0;
        for (const auto &plan : plans)
            total += plan->cost;
        const long start = total;
        const std::size_t groupSize = std::min(kGroupSize, plans.size());
        if (!obstaclesOf(plans, plans.size()))
            return 0;
        // With few robots every group is all of them, and a few orders are all there is to try.
        if (groupSize == plans.size())
            iterations = std::min<unsigned int>(iterations, static_cast<unsigned int>(plans.size()));
        for (unsigned int iteration = 0; iteration < iterations && total > target && groupSize > 1; ++iteration)
        {
            std::vector<std::size_t> group = neighbourhood(plans, groupSize, random, leastCost);
            if (aborted_)
                break;
            if (group.size() < 2)
                continue;
            long groupCost = 0;
            for (std::size_t robot : group)
                groupCost += plans[robot]->cost;
            PlanSet candidate = plans;
            const bool replanned = replanInOrder(candidate, group, groupCost - 1, leastCost);
            if (aborted_)
                break;
            if (!replanned)
            {
                // The delayed robot first failed; the same group in another order may not.
                std::shuffle(group.begin(), group.end(), random);
                candidate = plans;
                if (!replanInOrder(candidate, group, groupCost - 1, leastCost))
                    continue;
            }
            long newCost = 0;
            for (std::size_t robot : group)
                newCost += candidate[robot]->cost;
            total -= groupCost - newCost;
            plans = std::move(candidate);
        }
        return start - total;
    }
}  // namespace ompl_pushr::ecbsta
