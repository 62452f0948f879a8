#include "GroupedSearch.h"

#include "ConstraintTreeSearch.h"

namespace ompl_pushr::detail
{
    MultiRobotSolution runGroupedSearch(PlanningContext &context, std::vector<std::vector<int>> groups,
                                        bool mergeOnFailure, const ompl::base::PlannerTerminationCondition &ptc,
                                        InfeasibilityReason &reason)
    {
        MultiRobotSolution solution;
        reason = InfeasibilityReason::None;
        auto finish = [&](PlanningStatus status, std::string message)
        {
            solution.status = status;
            solution.message = std::move(message);
            const SearchStatistics &statistics = context.statistics();
            solution.highLevelExpansions = statistics.highLevelExpansions;
            solution.conflicts = statistics.conflicts;
            solution.lowLevelExpansions = statistics.lowLevelExpansions;
            return solution;
        };

        std::string message;
        if (!context.checkFeasible(reason, message))
            return finish(PlanningStatus::Infeasible, message);

        const int robots = context.robotCount();
        std::vector<std::shared_ptr<const AgentPath>> paths(robots);
        std::size_t g = 0;
        while (g < groups.size())
        {
            std::vector<int> later;
            for (std::size_t h = g + 1; h < groups.size(); ++h)
                later.insert(later.end(), groups[h].begin(), groups[h].end());
            std::unique_ptr<StaticObstacleIndex> withStarts;
            if (!later.empty())
                withStarts = context.obstaclesWithStarts(later);
            const StaticObstacleIndex &obstacles = withStarts ? *withStarts : context.obstacles();
            MovingObstacles moving;
            for (std::size_t h = 0; h < g; ++h)
                for (const int robot : groups[h])
                    moving.add(*paths[robot], context.problem().robots[robot].footprint,
                               context.robot(robot).robotInflation);

            GroupResult result = searchConstraintTree(context, groups[g], obstacles, moving, ptc);
            const std::string where =
                groups.size() > 1 ? " (group " + std::to_string(g + 1) + " of " + std::to_string(groups.size()) + ")"
                                  : std::string();
            switch (result.status)
            {
                case GroupResult::Status::Solved:
                    for (std::size_t m = 0; m < groups[g].size(); ++m)
                        paths[groups[g][m]] = result.paths[m];
                    ++g;
                    continue;
                case GroupResult::Status::Timeout:
                    return finish(PlanningStatus::Timeout, "the termination condition fired" + where);
                case GroupResult::Status::MemoryLimit:
                    return finish(PlanningStatus::Timeout, result.message + where);
                case GroupResult::Status::Failed:
                    break;
            }
            if (mergeOnFailure && groups.size() > 1)
            {
                // The robots fixed around this group left it no way through: plan it jointly with
                // its neighbour instead.
                const std::size_t into = g > 0 ? g - 1 : 0;
                const std::size_t from = g > 0 ? g : 1;
                groups[into].insert(groups[into].end(), groups[from].begin(), groups[from].end());
                groups.erase(groups.begin() + static_cast<std::ptrdiff_t>(from));
                // The merged group no longer sees its own robots parked at their starts.
                for (const int robot : groups[into])
                    context.forgetStaticChecks(robot);
                g = into;
                continue;
            }
            reason = InfeasibilityReason::Unreachable;
            if (groups.size() == 1)
                return finish(PlanningStatus::Infeasible,
                              result.rootFailure ? result.message + " (alone, before any constraint)" : result.message);
            return finish(PlanningStatus::Infeasible,
                          result.message + where + " behind the robots planned before it (the order may be at fault)");
        }

        solution = context.assemble(paths);
        solution.message = "solved " + std::to_string(robots) + " robots";
        return solution;
    }

    MultiRobotSolution searchGroups(const MultiRobotProblem &problem, const CLCBSParameters &parameters,
                                    const char *who, const GroupingPolicy &grouping,
                                    const ompl::base::PlannerTerminationCondition &ptc, InfeasibilityReason &reason)
    {
        PlanningContext context(problem, parameters, who);
        return runGroupedSearch(context, context.planningGroups(grouping.batchSize, grouping.startsFirst),
                                grouping.mergeOnFailure, ptc, reason);
    }
}  // namespace ompl_pushr::detail
