#include "ConflictDetection.h"

#include <algorithm>

namespace ompl_pushr::ecbsta
{
    namespace
    {
        int latestRest(const PlanSet &plans)
        {
            int latest = 0;
            for (const auto &plan : plans)
                latest = std::max(latest, plan->restTime());
            return latest;
        }

        bool blockPending(const AgentPlan &plan, const std::vector<TaskCells> &tasks, int time)
        {
            return plan.task >= 0 && tasks[static_cast<std::size_t>(plan.task)].holdsBlock && time >= 1 &&
                   time < plan.pickupTime;
        }
    }  // namespace

    ConflictScanner::ConflictScanner(std::size_t cellCount)
        : stamp_(cellCount, -1), owner_(cellCount, -1), count_(cellCount, 0)
    {
    }

    int ConflictScanner::beginStep()
    {
        if (++currentStamp_ == INT_MAX)
        {
            std::fill(stamp_.begin(), stamp_.end(), -1);
            currentStamp_ = 0;
        }
        return currentStamp_;
    }

    std::optional<Conflict> ConflictScanner::firstConflict(const PlanSet &plans, const std::vector<TaskCells> &tasks)
    {
        const int robots = static_cast<int>(plans.size());
        const int horizon = latestRest(plans);
        for (int t = 0; t <= horizon; ++t)
        {
            const int stamp = beginStep();
            for (int i = 0; i < robots; ++i)
            {
                const int cell = plans[i]->cellAt(t);
                if (stamp_[cell] == stamp)
                    return Conflict{Conflict::Kind::Vertex, t, owner_[cell], i, cell, cell};
                stamp_[cell] = stamp;
                owner_[cell] = i;
            }
            for (int i = 0; i < robots; ++i)
            {
                if (!blockPending(*plans[i], tasks, t))
                    continue;
                const int cell = tasks[static_cast<std::size_t>(plans[i]->task)].pickupCell();
                if (stamp_[cell] == stamp && owner_[cell] != i)
                    return Conflict{Conflict::Kind::Block, t, i, owner_[cell], cell, cell};
            }
            if (t == horizon)
                break;
            for (int i = 0; i < robots; ++i)
            {
                const int from = plans[i]->cellAt(t);
                const int to = plans[i]->cellAt(t + 1);
                if (from == to || stamp_[to] != stamp)
                    continue;
                const int j = owner_[to];
                if (j > i && plans[j]->cellAt(t + 1) == from)
                    return Conflict{Conflict::Kind::Edge, t, i, j, from, to};
            }
        }
        return std::nullopt;
    }

    int ConflictScanner::countConflicts(const PlanSet &plans, const std::vector<TaskCells> &tasks,
                                        std::vector<bool> *involved)
    {
        const int robots = static_cast<int>(plans.size());
        const int horizon = latestRest(plans);
        int conflicts = 0;
        if (involved)
            involved->assign(plans.size(), false);
        const auto involve = [involved](int a, int b)
        {
            if (involved)
                (*involved)[static_cast<std::size_t>(a)] = (*involved)[static_cast<std::size_t>(b)] = true;
        };
        for (int t = 0; t <= horizon; ++t)
        {
            const int stamp = beginStep();
            for (int i = 0; i < robots; ++i)
            {
                const int cell = plans[i]->cellAt(t);
                if (stamp_[cell] != stamp)
                {
                    stamp_[cell] = stamp;
                    owner_[cell] = i;
                    count_[cell] = 0;
                }
                else
                    involve(i, owner_[cell]);
                conflicts += count_[cell]++;
            }
            for (int i = 0; i < robots; ++i)
                if (blockPending(*plans[i], tasks, t))
                {
                    const int cell = tasks[static_cast<std::size_t>(plans[i]->task)].pickupCell();
                    if (stamp_[cell] == stamp)
                    {
                        conflicts += count_[cell];
                        involve(i, owner_[cell]);
                    }
                }
            if (t == horizon)
                break;
            for (int i = 0; i < robots; ++i)
            {
                const int from = plans[i]->cellAt(t);
                const int to = plans[i]->cellAt(t + 1);
                if (from == to || stamp_[to] != stamp)
                    continue;
                const int j = owner_[to];
                if (j > i && plans[j]->cellAt(t + 1) == from)
                {
                    ++conflicts;
                    involve(i, j);
                }
            }
        }
        return conflicts;
    }
}  // namespace ompl_pushr::ecbsta
