// pushr run (and `pushr` without arguments): PuSHR end to end on one scenario, by default the bundled
// S4.a (ex3): plan, then one unperturbed simulated trial, and a short human-readable account.
#include <cmath>
#include <iomanip>
#include <iostream>

#include "CliSupport.h"
#include "Commands.h"
#include "PipelineSupport.h"
#include "ompl_pushr/io/ScenarioLoader.h"

namespace ompl_pushr::cli
{
    int runRun(const std::vector<std::string> &arguments)
    {
        CommandLine line(
            "run",
            "usage: pushr [run [SCENARIO.yaml]] [--json]\n\n"
            "PuSHR end to end: ECBS-TA assigns the blocks, CL-CBS plans the approach and the push, the "
            "plan\nvalidator re-checks it, and one MPC per robot executes it in the pushing simulator (no "
            "start\nperturbation). Without a scenario: the bundled paper scenario S4.a (4 robots, 4 blocks)");
        line.flag("json", "print one JSON object instead of the account");
        return runPipelineCommand(
            line, arguments, ScenarioArgument::Optional,
            [&](const PipelineInvocation &invocation)
            {
                const bool json = invocation.json;
                const std::string path = line.text("scenario").value_or(bundledScenarioDir() + "/ex3.yaml");
                const Scenario scenario = invocation.loadScenario(path);
                const std::string paper = paperScenarioName(scenario.name);

                const Plan plan = PushrPlanner(invocation.parameters).plan(scenario, invocation.deadline);
                const std::string failure = planFailure(plan);
                nlohmann::json result = {{"command", "run"},
                                         {"scenario", scenario.name},
                                         {"scenario_file", path},
                                         {"status", planStatusName(plan)},
                                         {"planning_time_s", plan.planningTime},
                                         {"plan_makespan_s", plan.makespan},
                                         {"assignment", assignmentJson(scenario, plan)}};
                if (!failure.empty())
                {
                    result["message"] = failure;
                    return reportPlanFailure("pushr", scenario, failure, json, result);
                }

                MonteCarloOptions options;
                options.trials = 1;
                options.perturbRadius = 0.0;
                const MonteCarloSummary summary = runTrials(plan, scenario, options);
                const TrialMetrics &trial = summary.results.front().metrics;
                result["success"] = trial.success;
                result["collision"] = trial.collision;
                result["makespan_s"] = std::isfinite(trial.makespan) ? nlohmann::json(trial.makespan) : nullptr;
                result["min_distance_m"] =
                    std::isfinite(trial.minDistance) ? nlohmann::json(trial.minDistance) : nullptr;
                result["block_errors_m"] = trial.blockErrors;
                if (json)
                {
                    std::cout << result.dump(2) << "\n";
                    return static_cast<int>(trial.success ? kExitOk : kExitNotSolved);
                }

                std::cout << std::fixed << std::setprecision(2);
                std::cout << "PuSHR: " << scenario.robotCount() << " robots push " << scenario.blockCount()
                          << " blocks to their goals  (" << scenario.name
                          << (paper.empty() ? "" : ", paper scenario " + paper) << ")\n\n"
                          << "  assignment    "
                          << (plan.assignmentSource == "given"  ? "given by the file"
                              : plan.assignmentSource == "none" ? "none needed"
                                                                : "ECBS-TA")
                          << ", " << plan.rounds.size() << " round" << (plan.rounds.size() == 1 ? "" : "s") << "\n"
                          << describeAssignment(scenario, plan, "                ") << "  planning      "
                          << std::setprecision(3) << plan.planningTime << " s  (" << plan.segments.size()
                          << " synchronised segments, each re-checked by the plan validator)\n"
                          << std::setprecision(2) << "  plan          makespan " << plan.makespan << " s\n\n"
                          << "  simulated     one trial, unperturbed starts, MPC at 20 Hz, quasistatic block pushing\n";
                if (trial.success)
                    std::cout << "  result        SUCCESS: every block within 0.10 m of its goal, no collision\n";
                else
                    std::cout << "  result        FAILED: "
                              << (trial.collision ? "two robots collided"
                                                  : (trial.timeout ? "time ran out" : "a block missed its goal"))
                              << "\n";
                if (std::isfinite(trial.makespan))
                    std::cout << "  makespan      " << trial.makespan
                              << " s  (until the last block reached its goal)\n";
                if (std::isfinite(trial.minDistance))
                    std::cout << "  min distance  " << trial.minDistance << " m  (closest two robots came)\n";
                std::cout << "  block errors ";
                for (double error : trial.blockErrors)
                    std::cout << " " << std::setprecision(3) << error;
                std::cout << " m\n\n"
                          << "  next: pushr simulate " << path << " --trials 100 --jobs 2\n"
                          << "        pushr plan " << path << " -o plan.json --svg plan.svg\n";
                return static_cast<int>(trial.success ? kExitOk : kExitNotSolved);
            });
    }
}  // namespace ompl_pushr::cli
