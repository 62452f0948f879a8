#include "GroupedSearch.h"

#include <cstdio>

#include "ConstraintTreeSearch.h"
#include "PriorityTreeSearch.h"

namespace ompl_pushr::detail
{
    namespace
    {
        /** \e metres as "2.118 m". */
        std::string formatMetres(double metres)
        {
            char buffer[32];
            std::snprintf(buffer, sizeof(buffer), "%.3f m", metres);
            return buffer;
        }

        struct AloneVerdict
        {
            LowLevelOutcome outcome{LowLevelOutcome::Found};  ///< Exhausted: \e robot is unreachable alone
            int robot{-1};
            std::size_t expansions{0};
        };

        /** Plans each of \e robots alone in the static world (no other robot, no constraint) until
            one runs out of states (unreachable on the search's lattice of motions, up to its closed-set
            cells), stops at its node limit (unknown) or the
            termination condition fires; Found if all of them reach their goals. */
        AloneVerdict searchAlone(PlanningContext &context, const std::vector<int> &robots,
                                 const ompl::base::PlannerTerminationCondition &ptc)
        {
            const ConstraintTable none;
            const MovingObstacles nobody;
            AloneVerdict verdict;
            for (const int robot : robots)
            {
                // Its cached static checks were made with other robots parked at their starts.
                context.forgetStaticChecks(robot);
                const LowLevelResult alone = context.plan(context.query(robot, context.obstacles(), none, nobody), ptc);
                context.forgetStaticChecks(robot);
                if (alone.outcome == LowLevelOutcome::Found)
                    continue;
                // Unknown (node limit): keep looking for a robot that is provably unreachable.
                verdict = {alone.outcome, robot, alone.expansions};
                if (alone.outcome != LowLevelOutcome::NodeLimit)
                    return verdict;
            }
            return verdict;
        }

        /** The constraint tree; where it stalls (CLCBSParameters::priorityAfterExpansions) or runs dry,
            the priority-based search; if that finds nothing, the stalled constraint tree again without a
            budget (a dry one's failure stands). */
        GroupResult searchGroup(PlanningContext &context, const std::vector<int> &group,
                                const StaticObstacleIndex &obstacles, const MovingObstacles &moving,
                                const ompl::base::PlannerTerminationCondition &ptc)
        {
            const CLCBSParameters &parameters = context.settings().parameters;
            const std::size_t budget = parameters.priorityAfterExpansions;
            if (budget == 0 || group.size() < 2)
                return searchConstraintTree(context, group, obstacles, moving, 0, ptc);
            GroupResult result = searchConstraintTree(context, group, obstacles, moving, budget, ptc);
            if (result.status != GroupResult::Status::OutOfBudget && result.status != GroupResult::Status::Failed)
                return result;
            // A tree that ran dry proves nothing either (its constraints are windows, not a complete
            // split): an ordering may still get every robot through.
            const bool ranDry = result.status == GroupResult::Status::Failed;
            GroupResult ordered =
                searchPriorityTree(context, group, obstacles, moving, parameters.priorityNodeBudget, ptc);
            if (ordered.status == GroupResult::Status::Solved || ordered.status == GroupResult::Status::Timeout)
                return ordered;
            if (ranDry)
                return result;
            return searchConstraintTree(context, group, obstacles, moving, 0, ptc);
        }
    }  // namespace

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
            return finish(reason == InfeasibilityReason::None ? PlanningStatus::Timeout : PlanningStatus::Infeasible,
                          message);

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

            GroupResult result = searchGroup(context, groups[g], obstacles, moving, ptc);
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
                case GroupResult::Status::OutOfBudget:  // not from searchGroup(): its last search has no budget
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
            // No plan, but other robots (fixed ones, or constraints) may be the cause: infeasible only
            // if a robot finds no way even alone.
            const std::vector<int> suspects = result.rootFailure ? std::vector<int>{result.failedRobot} : groups[g];
            const AloneVerdict verdict = searchAlone(context, suspects, ptc);
            if (verdict.outcome == LowLevelOutcome::Terminated)
                return finish(PlanningStatus::Timeout, "the termination condition fired" + where);
            if (verdict.outcome == LowLevelOutcome::Exhausted)
            {
                reason = InfeasibilityReason::Unreachable;
                return finish(PlanningStatus::Infeasible,
                              "robot " + std::to_string(verdict.robot) +
                                  ": unreachable alone on the search's motion lattice: a search of its motions "
                                  "(steps of " +
                                  formatMetres(context.settings().stepLength) +
                                  ", one state per closed-set cell, no other robot) ran out of states after " +
                                  std::to_string(verdict.expansions) + " expansions");
            }
            const std::string excuse = verdict.outcome == LowLevelOutcome::NodeLimit
                                           ? "; robot " + std::to_string(verdict.robot) +
                                                 "'s search alone stopped at its node limit, so unknown"
                                           : "; each reaches its goal alone, so not infeasible";
            const std::string behind =
                groups.size() > 1 ? where + " behind the robots planned before it (the order may be at fault)" : "";
            return finish(PlanningStatus::Timeout, "gave up: " + result.message + behind + excuse);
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
