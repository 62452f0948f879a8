// pushr clcbs: plans a CL-CBS benchmark instance with the original's car, re-checks the plan with
// the independent validator and writes it in the original's output schema.
#include <cmath>
#include <iostream>
#include <optional>

#include <nlohmann/json.hpp>
#include <ompl/base/PlannerTerminationCondition.h>

#include "CommandLine.h"
#include "Commands.h"
#include "ompl_pushr/io/ClcbsInstanceFormat.h"
#include "ompl_pushr/io/InputError.h"
#include "ompl_pushr/io/ScenarioJson.h"
#include "ompl_pushr/multirobot/CLCBSSearch.h"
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
    }  // namespace

    int runClcbs(const std::vector<std::string> &arguments)
    {
        CommandLine line(
            "clcbs",
            "usage: pushr clcbs INSTANCE.yaml -o SOLUTION.yaml [--time-limit S] [--batch K] [--planner clcbs|pp] "
            "[--format auto|clcbs|csdo] [--json]\n\n"
            "Plans a CL-CBS benchmark instance (APRIL-ZJU/CL-CBS format, or CSDO's: obstacles [x, y, r], yaw "
            "counter-clockwise) with the original's car, checks the plan with the independent plan validator and "
            "writes it in the original's output schema, yaw in the instance's convention (makespan and flowtime in "
            "its units: steps * 2.118). Exit 0 solved and validated, 3 timeout or infeasible (no "
            "output file), 4 if the plan fails validation (a planner bug)");
        double timeLimit = 60.0;
        unsigned batch = CLCBSParameters::originalBenchmark().batchSize;
        std::string planner = "clcbs";
        std::string formatName = "auto";
        line.output("output,o", OutputKind::File, "solution file to write (only when solved)", Presence::Optional);
        line.timeLimit(&timeLimit, "seconds of the whole run, reading the instance included");
        line.number("batch", &batch, Range<unsigned>::between(0, static_cast<unsigned>(limits::kMaxRobots)),
                    "agents planned jointly per batch; later batches avoid earlier ones (0 = all at once)");
        line.choice("planner", &planner, {"clcbs", "pp"}, "clcbs or pp (prioritized planning)");
        line.choice("format", &formatName, {"auto", "clcbs", "csdo"},
                    "instance convention: clcbs, csdo, or auto (obstacles [x, y, r] or none: csdo)");
        line.flag("json", "print one JSON object instead of the summary");
        line.input("instance", "instance file");

        return runCommand(
            line, arguments,
            [&]
            {
                // The limit covers reading the instance and setting the search up too.
                const ompl::base::PlannerTerminationCondition ptc = timeLimitCondition(timeLimit);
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

                MultiRobotSolution solution = planner == "clcbs"
                                                  ? CLCBSSearch(instance.problem, parameters).solve(ptc)
                                                  : PrioritizedSearch(instance.problem, parameters).solve(ptc);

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
                        {"makespan", nullable(solution.solved(), statistics.makespan)},
                        {"flowtime", nullable(solution.solved(), statistics.flowtime)},
                        {"cost", nullable(solution.solved(), statistics.cost)},
                        {"makespan_s", nullable(solution.solved(), statistics.makespan / instance.problem.speed)},
                        {"validated", accepted},
                        {"high_level_expansions", solution.highLevelExpansions},
                        {"low_level_expansions", solution.lowLevelExpansions},
                        {"conflicts", solution.conflicts}};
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
