#include "ompl_pushr/pipeline/PushrPlanner.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <optional>
#include <utility>

#include <ompl/util/Console.h>

#include "ompl_pushr/assignment/ScenarioAssignment.h"
#include "ompl_pushr/pipeline/PendingBlocks.h"
#include "ompl_pushr/pipeline/PlanAssembly.h"
#include "ompl_pushr/pipeline/PushOrder.h"
#include "ompl_pushr/pipeline/RoundPlanner.h"
#include "ompl_pushr/pipeline/ScenarioFeasibility.h"
#include "ompl_pushr/plan/PlanChecker.h"
#include "ompl_pushr/plan/TimeLimit.h"

namespace ompl_pushr
{
    namespace
    {
        namespace ob = ompl::base;
        using Clock = std::chrono::steady_clock;

        // A push steering below this (a turning radius above 29 m) cannot line a block up with its goal.
        constexpr double kMinPushSteering = 0.01;

        double secondsSince(Clock::time_point start)
        {
            return std::chrono::duration<double>(Clock::now() - start).count();
        }

        bool validRounds(const std::vector<std::vector<int>> &rounds, std::size_t robots, std::size_t blocks,
                         std::string &problem)
        {
            std::vector<int> seen(blocks, 0);
            for (std::size_t r = 0; r < rounds.size(); ++r)
            {
                if (rounds[r].size() != robots)
                {
                    problem = "round " + std::to_string(r + 1) + " lists " + std::to_string(rounds[r].size()) +
                              " robots instead of " + std::to_string(robots);
                    return false;
                }
                for (int block : rounds[r])
                {
                    if (block < 0)
                        continue;
                    if (static_cast<std::size_t>(block) >= blocks)
                    {
                        problem = "round " + std::to_string(r + 1) + " names block " + std::to_string(block) + " of " +
                                  std::to_string(blocks);
                        return false;
                    }
                    ++seen[block];
                }
            }
            for (std::size_t b = 0; b < blocks; ++b)
                if (seen[b] != 1)
                {
                    problem = "block " + std::to_string(b) + " is assigned " + std::to_string(seen[b]) + " times";
                    return false;
                }
            return true;
        }
        /** The steering each block is pushed with (the stable limit minus the control margin), or why a
            block cannot be pushed at all. */
        std::optional<std::string> pushSteeringLimits(const Scenario &scenario, const PushrPlannerParameters &p,
                                                      std::vector<double> &steering)
        {
            for (const Block &block : scenario.blocks)
            {
                const double stable = scenario.physics.stableSteeringLimit(block.size);
                steering.push_back(stable - p.pushSteeringMargin);
                if (steering.back() < kMinPushSteering)
                {
                    char reason[200];
                    std::snprintf(reason, sizeof reason,
                                  "%s: the stable push steering %.4f rad minus the control margin %.4f rad leaves no "
                                  "turn to push with (bumper friction %.3f)",
                                  block.name.c_str(), stable, p.pushSteeringMargin,
                                  scenario.physics.contact.bumperFriction);
                    return std::string(reason);
                }
            }
            return std::nullopt;
        }
    }  // namespace

    std::vector<std::vector<int>> givenAssignmentRounds(const Scenario &scenario)
    {
        const std::size_t n = scenario.robotCount();
        std::vector<std::vector<int>> blocksOfRobot(n);
        if (scenario.givenAssignment)
            blocksOfRobot = *scenario.givenAssignment;
        else if (n > 0)
            for (std::size_t j = 0; j < scenario.blockCount(); ++j)
                blocksOfRobot[j % n].push_back(static_cast<int>(j));
        blocksOfRobot.resize(n);
        std::size_t roundCount = 0;
        for (const auto &blocks : blocksOfRobot)
            roundCount = std::max(roundCount, blocks.size());
        std::vector<std::vector<int>> rounds(roundCount, std::vector<int>(n, -1));
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t r = 0; r < blocksOfRobot[i].size(); ++r)
                rounds[r][i] = blocksOfRobot[i][r];
        return rounds;
    }

    PushrPlanner::PushrPlanner(PushrPlannerParameters parameters) : parameters_(std::move(parameters)) {}

    namespace
    {
        std::size_t tasksIn(const std::vector<int> &round)
        {
            return static_cast<std::size_t>(std::count_if(round.begin(), round.end(), [](int b) { return b >= 0; }));
        }

        /** Moves the second half of round \e r's pushes (in robot order) to a new round right after it. */
        void splitRound(std::vector<std::vector<int>> &rounds, std::size_t r)
        {
            std::vector<int> later(rounds[r].size(), -1);
            std::size_t kept = 0;
            const std::size_t keep = (tasksIn(rounds[r]) + 1) / 2;
            for (std::size_t i = 0; i < rounds[r].size(); ++i)
                if (rounds[r][i] >= 0 && kept++ >= keep)
                    std::swap(later[i], rounds[r][i]);
            rounds.insert(rounds.begin() + static_cast<std::ptrdiff_t>(r) + 1, std::move(later));
        }
    }  // namespace

    Plan PushrPlanner::plan(const Scenario &scenario) const
    {
        return plan(scenario, ob::plannerNonTerminatingCondition());
    }

    PlanningStatus PushrPlanner::assignRounds(const Scenario &scenario, const ob::PlannerTerminationCondition &ptc,
                                              Plan &plan) const
    {
        const Clock::time_point started = Clock::now();
        if (parameters_.useGivenAssignment)
        {
            plan.assignmentSource = "given";
            plan.rounds = givenAssignmentRounds(scenario);
        }
        else
        {
            plan.assignmentSource = "ecbs-ta";
            const ScenarioAssignment assignment = assignScenario(scenario, parameters_.assignment, ptc);
            plan.assignmentTime = secondsSince(started);
            if (assignment.status != PlanningStatus::Solved)
            {
                plan.message = std::string("task assignment ") + toString(assignment.status) +
                               (assignment.message.empty() ? std::string() : ": " + assignment.message);
                return assignment.status == PlanningStatus::Approximate ? PlanningStatus::Timeout : assignment.status;
            }
            for (const AssignmentRound &round : assignment.rounds)
                plan.rounds.push_back(round.taskOfRobot);
        }
        plan.assignmentTime = secondsSince(started);
        std::string problem;
        if (!validRounds(plan.rounds, scenario.robotCount(), scenario.blockCount(), problem))
        {
            plan.message = "unusable task assignment: " + problem;
            return PlanningStatus::Infeasible;
        }
        // Pushes that need the same place (or one before the other) go in consecutive rounds.
        plan.rounds = PushOrder(scenario, parameters_.finalStraightLength).splitRounds(plan.rounds);
        plan.blocksOfRobot.assign(scenario.robotCount(), {});
        for (const auto &round : plan.rounds)
            for (std::size_t i = 0; i < round.size(); ++i)
                if (round[i] >= 0)
                    plan.blocksOfRobot[i].push_back(round[i]);
        return PlanningStatus::Solved;
    }

    Plan PushrPlanner::plan(const Scenario &scenario, const ob::PlannerTerminationCondition &ptc) const
    {
        // Blocks that start on their goals are done: plan the others around them.
        if (const PendingScenario pending = pendingBlocks(scenario); !pending.delivered.empty())
            return pending.scenario.blocks.empty() ? nothingToMovePlan(scenario)
                                                   : withOriginalBlocks(plan(pending.scenario, ptc), pending);
        const Clock::time_point started = Clock::now();
        const ob::PlannerTerminationCondition total =
            ob::plannerOrTerminationCondition(ptc, timeLimitCondition(parameters_.totalTimeLimit));

        Plan plan;
        plan.scenarioName = scenario.name;
        plan.physics = scenario.physics;
        auto finish = [&](PlanningStatus status, std::string message) -> Plan
        {
            plan.status = status;
            plan.message = std::move(message);
            plan.planningTime = secondsSince(started);
            if (plan.status != PlanningStatus::Solved)
                OMPL_WARN("%s: %s: %s", name_.c_str(), scenario.name.c_str(), plan.message.c_str());
            return std::move(plan);
        };
        if (scenario.robotCount() == 0)
            return finish(PlanningStatus::Infeasible, "the scenario has no robots");
        if (const auto reason = pushSteeringLimits(scenario, parameters_, plan.pushSteering))
            return finish(PlanningStatus::Infeasible, *reason);
        if (const auto reason = findInfeasibility(scenario))
            return finish(PlanningStatus::Infeasible, *reason);
        if (total.eval())
            return finish(PlanningStatus::Timeout, "the time limit was over before the task assignment");
        if (const PlanningStatus status = assignRounds(scenario, total, plan); status != PlanningStatus::Solved)
            return finish(status, plan.message);

        PlanAssembly assembly(scenario, plan);
        const RoundPlanner rounds(scenario, parameters_, name_, plan.pushSteering);
        std::vector<bool> delivered(scenario.blockCount(), false);
        for (unsigned r = 0; r < plan.rounds.size();)
        {
            PlanningStatus status = PlanningStatus::Infeasible;
            std::string message;
            const bool splittable = tasksIn(plan.rounds[r]) > 1;
            const ob::PlannerTerminationCondition attempt =
                splittable ? ob::plannerOrTerminationCondition(total, timeLimitCondition(parameters_.roundAttemptLimit))
                           : total;
            std::optional<PlanAssembly::Checkpoint> checkpoint;
            if (splittable)
                checkpoint = assembly.checkpoint();
            if (!rounds.plan(r, plan.blocksOfRobot, plan.rounds[r], delivered, assembly, attempt, status, message))
            {
                if (!splittable || total.eval())
                    return finish(status, message);
                OMPL_INFORM("%s: %s: round %u: %s; splitting the round", name_.c_str(), scenario.name.c_str(), r + 1,
                            message.c_str());
                assembly.restore(std::move(*checkpoint));
                splitRound(plan.rounds, r);
                continue;  // round r again, with half its pushes
            }
            for (int block : plan.rounds[r])
                if (block >= 0)
                    delivered[block] = true;
            ++r;
        }
        assembly.finish();
        return finish(PlanningStatus::Solved, checkedSummary(scenario, plan));
    }

    std::string PushrPlanner::checkedSummary(const Scenario &scenario, Plan &plan) const
    {
        const PlanValidationReport report = validatePlan(scenario, plan, parameters_.validation);
        plan.valid = report.valid;
        plan.violations = report.violations;
        plan.minRobotDistance = report.minRobotDistance;
        if (!plan.valid)
            OMPL_WARN("%s: %s: the plan fails validation: %s", name_.c_str(), scenario.name.c_str(),
                      plan.violations.empty() ? "?" : plan.violations.front().c_str());
        char summary[160];
        std::snprintf(summary, sizeof summary, "%zu round(s), %zu segments, makespan %.2f s, %s", plan.rounds.size(),
                      plan.segments.size(), plan.makespan, plan.valid ? "validated" : "FAILS validation");
        return summary;
    }
}  // namespace ompl_pushr
