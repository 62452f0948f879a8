// pushr clcbs: plans a CL-CBS benchmark instance with the original's car, re-checks the plan with
// the independent validator and writes it in the original's output schema.
#include <time.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <stdexcept>
#include <optional>

#include <nlohmann/json.hpp>
#include <ompl/base/PlannerTerminationCondition.h>

#include "CommandLine.h"
#include "Commands.h"
#include "ompl_pushr/io/ClcbsInstanceFormat.h"
#include "ompl_pushr/io/InputError.h"
#include "ompl_pushr/io/ScenarioJson.h"
#include "ompl_pushr/multirobot/CLCBSSearch.h"
#include "ompl_pushr/multirobot/MultiRobotSetup.h"
#include "ompl_pushr/multirobot/MultiRobotShortcutter.h"
#include "ompl_pushr/multirobot/MultiRobotStateSpace.h"
#include "ompl_pushr/multirobot/PlannerRegistry.h"
#include "ompl_pushr/multirobot/PrioritizedSearch.h"
#include "ompl_pushr/plan/TimeLimit.h"
#include "ompl_pushr/plan/PlanValidator.h"

namespace ompl_pushr::cli
{
    namespace
    {
        nlohmann::json nullable(bool present, double value)
        {
            return present ? nlohmann::json(value) : nlohmann::json(nullptr);
        }

        /** The planners --planner takes: ours by their short names, then the registry's names. */
        std::vector<std::string> plannerChoices()
        {
            std::vector<std::string> choices{"clcbs", "pp"};
            for (const std::string &name : plannerNames())
                choices.push_back(name);
            return choices;
        }

        /** A stock OMPL planner of the registry on the instance's MultiRobotSetup: a centralised baseline. Its
            joint path becomes the robots' timed trajectories; cost is the path length. Throws
            std::invalid_argument with plannerRefusal()'s message for a planner that cannot work here. */
        MultiRobotSolution solveWithStockPlanner(const std::string &name, const MultiRobotProblem &problem,
                                                 const ompl::base::PlannerTerminationCondition &ptc)
        {
            MultiRobotSetup setup(problem);
            const ompl::base::PlannerPtr planner = allocatePlanner(name, setup.getSpaceInformation());
            if (const std::string refusal = plannerRefusal(*planner, setup.getGoal().get()); !refusal.empty())
                throw std::invalid_argument(refusal);
            setup.setPlanner(planner);
            const auto started = std::chrono::steady_clock::now();
            const ompl::base::PlannerStatus status = setup.solve(ptc);
            MultiRobotSolution solution;
            solution.runtime = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
            solution.message = status.asString();
            if (status == ompl::base::PlannerStatus::INVALID_START || status == ompl::base::PlannerStatus::INVALID_GOAL)
                solution.status = PlanningStatus::Infeasible;
            if (status != ompl::base::PlannerStatus::EXACT_SOLUTION)
                return solution;
            const ompl::geometric::PathGeometric &path = setup.getSolutionPath();
            solution.status = PlanningStatus::Solved;
            solution.trajectories = setup.getStateSpace()->as<MultiRobotStateSpace>()->timedTrajectories(path);
            solution.cost = path.length();
            for (const double arrival : arrivalTimes(solution.trajectories))
            {
                solution.makespan = std::max(solution.makespan, arrival);
                solution.flowtime += arrival;
            }
            return solution;
        }

        /** CPU seconds this process has used (all threads). */
        double processCpuSeconds()
        {
            timespec now{};
            ::clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
            return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
        }

        /** A limit on this process's CPU time from now: on a machine shared with other work, runs
            compare by the work they did rather than by the share of the machine they got. */
        ompl::base::PlannerTerminationCondition cpuTimeLimitCondition(double seconds)
        {
            if (isUnlimited(seconds))
                return ompl::base::plannerNonTerminatingCondition();
            const double start = processCpuSeconds();
            return ompl::base::PlannerTerminationCondition([start, seconds]
                                                           { return processCpuSeconds() - start >= seconds; });
        }
    }  // namespace

    int runClcbs(const std::vector<std::string> &arguments)
    {
        CommandLine line(
            "clcbs",
            "usage: pushr clcbs INSTANCE.yaml -o SOLUTION.yaml [--time-limit S] [--batch K] [--planner NAME] "
            "[--priority-after N] [--format auto|clcbs|csdo] [--clock wall|cpu] [--shortcut] [--shortcut-cost "
            "keep|any] [--json]\n\n"
            "Plans a CL-CBS benchmark instance (APRIL-ZJU/CL-CBS format, or CSDO's: obstacles [x, y, r], yaw "
            "counter-clockwise) with the original's car, checks the plan with the independent plan validator and "
            "writes it in the original's output schema, yaw in the instance's convention (makespan and flowtime in "
            "its units: steps * 2.118). --planner takes clcbs, pp (prioritized) or any planner of the registry "
            "(ompl_pushr/multirobot/PlannerRegistry.h); a stock OMPL planner then plans the joint space as a "
            "centralised baseline. --shortcut shortens the plan of clcbs or pp afterwards (MultiRobotShortcutter: "
            "steering-curve shortcuts, each re-checked against every other car; no car arrives later) within the "
            "same time limit; makespan and flowtime are then the shortened plan's. Exit 0 solved and "
            "validated, 3 timeout or infeasible (no "
            "output file), 4 if the plan fails validation (a planner bug)");
        double timeLimit = 60.0;
        unsigned batch = CLCBSParameters::originalBenchmark().batchSize;
        std::string planner = "clcbs";
        std::string formatName = "auto";
        std::string clock = "wall";
        unsigned priorityAfter = CLCBSParameters::originalBenchmark().priorityAfterExpansions;
        line.output("output,o", OutputKind::File, "solution file to write (only when solved)", Presence::Optional);
        line.timeLimit(&timeLimit, "seconds of the whole run, reading the instance included");
        line.number("batch", &batch, Range<unsigned>::between(0, static_cast<unsigned>(limits::kMaxRobots)),
                    "agents planned jointly per batch; later batches avoid earlier ones (0 = all at once)");
        line.choice(
            "planner", &planner, plannerChoices(),
            "clcbs, pp (prioritized planning) or a planner of the registry as it spells them (CLCBS, RRTConnect, ...)");
        line.number("priority-after", &priorityAfter, Range<unsigned>::between(0, 1000000),
                    "constraint-tree expansions of a batch before a priority-based search takes over (0 = never)");
        line.choice("format", &formatName, {"auto", "clcbs", "csdo"},
                    "instance convention: clcbs, csdo, or auto (obstacles [x, y, r] or none: csdo)");
        line.choice("clock", &clock, {"wall", "cpu"},
                    "what the time limit counts: wall-clock seconds, or this process's CPU seconds (for "
                    "comparisons on a shared machine)");
        std::string shortcutCost = "keep";
        line.flag("shortcut", "shorten the plan after the search (clcbs and pp plans; see MultiRobotShortcutter.h)");
        line.choice("shortcut-cost", &shortcutCost, {"keep", "any"},
                    "with --shortcut: keep every car's search cost (penalties on turning, reversing, gear changes) "
                    "from rising, or let it rise for time (any)");
        line.flag("json", "print one JSON object instead of the summary");
        line.input("instance", "instance file");

        return runCommand(
            line, arguments,
            [&]
            {
                // The limit covers reading the instance and setting the search up too.
                const ompl::base::PlannerTerminationCondition ptc =
                    clock == "cpu" ? cpuTimeLimitCondition(timeLimit) : timeLimitCondition(timeLimit);
                const std::string path = *line.text("instance");
                const bool json = line.has("json");
                const ClcbsFormat format = *parseClcbsFormat(formatName);

                ClcbsInstance instance;
                try
                {
                    instance = readClcbsInstance(path, format);
                }
                catch (const InputError &error)
                {
                    if (json)
                        std::cout << nlohmann::json{{"command", "clcbs"},
                                                    {"status", "input_error"},
                                                    {"error", toJson(error)}}
                                         .dump()
                                  << "\n";
                    throw;
                }
                CLCBSParameters parameters = instance.parameters;
                parameters.batchSize = batch;
                parameters.priorityAfterExpansions = priorityAfter;

                const double cpuBefore = processCpuSeconds();
                const std::string canonical = canonicalPlannerName(planner);
                MultiRobotSolution solution;
                if (canonical == "CLCBS")
                    solution = CLCBSSearch(instance.problem, parameters).solve(ptc);
                else if (canonical == "Prioritized")
                    solution = PrioritizedSearch(instance.problem, parameters).solve(ptc);
                else
                    try
                    {
                        solution = solveWithStockPlanner(canonical, instance.problem, ptc);
                    }
                    catch (const std::invalid_argument &refusal)
                    {
                        std::cerr << "pushr clcbs: --planner " << planner << ": " << refusal.what() << "\n";
                        return static_cast<int>(kExitUsage);
                    }

                const double searchCpu = processCpuSeconds() - cpuBefore;
                const bool shortcut = line.has("shortcut") && solution.solved();
                ShortcutStatistics shortcutStatistics;
                if (shortcut)
                {
                    MultiRobotShortcutter shortcutter(instance.problem, parameters);
                    shortcutter.setKeepCost(shortcutCost == "keep");
                    solution = shortcutter.shortcut(solution, ptc);
                    shortcutStatistics = shortcutter.getStatistics();
                }
                PlanValidationReport report;
                if (solution.solved())
                    report = validatePlan(instance.problem, solution.trajectories);
                const bool accepted = solution.solved() && report.valid;
                const ClcbsStatistics statistics = clcbsStatistics(instance, solution);

                if (accepted && line.has("output"))
                    writeClcbsSolution(*line.text("output"), instance, solution);

                if (json)
                {
                    nlohmann::json out{
                        {"command", "clcbs"},
                        {"instance", path},
                        {"format", toString(instance.format)},
                        {"planner", planner},
                        {"batch", parameters.batchSize},
                        {"agents", instance.problem.robotCount()},
                        {"status", toString(solution.status)},
                        {"message", solution.message},
                        {"runtime_s", solution.runtime},
                        {"search_cpu_s", searchCpu},
                        {"makespan", nullable(solution.solved(), statistics.makespan)},
                        {"flowtime", nullable(solution.solved(), statistics.flowtime)},
                        {"cost", nullable(solution.solved(), statistics.cost)},
                        {"makespan_s", nullable(solution.solved(), statistics.makespan / instance.problem.speed)},
                        {"validated", accepted},
                        {"high_level_expansions", solution.highLevelExpansions},
                        {"low_level_expansions", solution.lowLevelExpansions},
                        {"conflicts", solution.conflicts}};
                    if (shortcut)
                    {
                        // In the original's units, as makespan and flowtime above.
                        const double speed = instance.problem.speed;
                        out["shortcut"] = {{"seconds", shortcutStatistics.runtime},
                                           {"attempts", shortcutStatistics.attempts},
                                           {"accepted", shortcutStatistics.accepted},
                                           {"steps_saved", shortcutStatistics.stepsSaved},
                                           {"makespan_before", shortcutStatistics.makespanBefore * speed},
                                           {"flowtime_before", shortcutStatistics.flowtimeBefore * speed},
                                           {"reverted", shortcutStatistics.reverted},
                                           {"skipped", shortcutStatistics.skipped}};
                    }
                    if (solution.solved())
                    {
                        out["violations"] = report.violations;
                        out["violation_count"] = report.violationCount;
                        out["min_robot_distance"] =
                            nullable(std::isfinite(report.minRobotDistance), report.minRobotDistance);
                    }
                    std::cout << out.dump() << "\n";
                }
                else
                {
                    std::cout << path << ": " << toString(solution.status) << " by " << planner << " in "
                              << solution.runtime << " s";
                    if (!solution.message.empty())
                        std::cout << " (" << solution.message << ")";
                    std::cout << "\n";
                    if (shortcut)
                        std::cout << "shortcut: " << shortcutStatistics.accepted << " of "
                                  << shortcutStatistics.attempts << " tried in " << shortcutStatistics.runtime
                                  << " s, makespan " << shortcutStatistics.makespanBefore * instance.problem.speed
                                  << " -> " << statistics.makespan << ", flowtime "
                                  << shortcutStatistics.flowtimeBefore * instance.problem.speed << " -> "
                                  << statistics.flowtime
                                  << (shortcutStatistics.skipped.empty()
                                          ? ""
                                          : " (skipped: " + shortcutStatistics.skipped + ")")
                                  << "\n";
                    if (solution.solved())
                        std::cout << "makespan " << statistics.makespan << ", flowtime " << statistics.flowtime
                                  << ", cost " << statistics.cost << " (the original's units)\n"
                                  << "validated: " << (report.valid ? "yes" : "NO") << "\n";
                }

                if (!solution.solved())
                    return static_cast<int>(kExitNotSolved);
                if (!report.valid)
                {
                    std::cerr << "pushr clcbs: error: the plan failed validation (" << report.violationCount
                              << " violations; a planner bug, please report):\n";
                    for (const auto &violation : report.violations)
                        std::cerr << "  " << violation << "\n";
                    return static_cast<int>(kExitInternalError);
                }
                return static_cast<int>(kExitOk);
            });
    }
}  // namespace ompl_pushr::cli
