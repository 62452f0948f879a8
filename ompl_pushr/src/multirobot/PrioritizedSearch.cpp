#include "ompl_pushr/multirobot/PrioritizedSearch.h"

#include <chrono>

#include <ompl/util/Exception.h>

#include "detail/GroupedSearch.h"
#include "detail/PlanningContext.h"
#include "ompl_pushr/plan/TimeLimit.h"

namespace ompl_pushr
{
    PrioritizedSearch::PrioritizedSearch(MultiRobotProblem problem, CLCBSParameters parameters)
        : problem_(std::move(problem)), parameters_(parameters)
    {
        detail::checkProblem(problem_, "PrioritizedSearch");
        const std::string invalid = parameters_.validate();
        if (!invalid.empty())
            throw ompl::Exception("PrioritizedSearch", invalid);
    }

    MultiRobotSolution PrioritizedSearch::solve(const ompl::base::PlannerTerminationCondition &ptc)
    {
        const auto begin = std::chrono::steady_clock::now();
        const detail::GroupingPolicy grouping{1, false, false};
        MultiRobotSolution solution =
            detail::searchGroups(problem_, parameters_, "PrioritizedSearch", grouping, ptc, reason_);
        solution.runtime = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
        return solution;
    }

    MultiRobotSolution PrioritizedSearch::solve(double timeLimit)
    {
        return solve(timeLimitCondition(timeLimit));
    }
}  // namespace ompl_pushr
