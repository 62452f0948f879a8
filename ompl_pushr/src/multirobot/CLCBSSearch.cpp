#include "ompl_pushr/multirobot/CLCBSSearch.h"

#include <chrono>

#include <ompl/util/Exception.h>

#include "detail/GroupedSearch.h"
#include "detail/PlanningContext.h"
#include "ompl_pushr/plan/TimeLimit.h"

namespace ompl_pushr
{
    CLCBSSearch::CLCBSSearch(MultiRobotProblem problem, CLCBSParameters parameters)
        : problem_(std::move(problem)), parameters_(parameters)
    {
        detail::checkProblem(problem_, "CLCBSSearch");
        const std::string invalid = parameters_.validate();
        if (!invalid.empty())
            throw ompl::Exception("CLCBSSearch", invalid);
    }

    CLCBSSearch::~CLCBSSearch() = default;

    MultiRobotSolution CLCBSSearch::solve(const ompl::base::PlannerTerminationCondition &ptc)
    {
        const auto begin = std::chrono::steady_clock::now();
        // Batches keep robots whose start lies on another's goal ahead of it and merge a batch that
        // finds no way through the fixed robots with its neighbour.
        const detail::GroupingPolicy grouping{parameters_.batchSize, true, parameters_.batchSize > 0};
        MultiRobotSolution solution =
            detail::searchGroups(problem_, parameters_, "CLCBSSearch", grouping, ptc, reason_);
        solution.runtime = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
        return solution;
    }

    MultiRobotSolution CLCBSSearch::solve(double timeLimit)
    {
        return solve(timeLimitCondition(timeLimit));
    }
}  // namespace ompl_pushr
