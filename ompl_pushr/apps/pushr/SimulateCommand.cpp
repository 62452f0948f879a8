// pushr simulate: plans a scenario once, then runs the paper's Monte-Carlo study of the plan in the
// pushing simulator (every trial with perturbed starts, tracked by the shared MPC).
#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "Commands.h"
#include "PipelineSupport.h"
#include "ompl_pushr/ablation/AblationStudy.h"
#include "ompl_pushr/ablation/AlgorithmRegistry.h"
#include "ompl_pushr/io/ScenarioLoader.h"

namespace ompl_pushr::cli
{
    namespace
    {
        /** "mean ± std unit", or why there is none. */
        std::string meanStd(double mean, double deviation, const char *unit, const MonteCarloSummary &summary,
                            const Scenario &scenario)
        {
            if (!std::isfinite(mean))
                return summary.successes == 0       ? "n/a (no successful trial)"
                       : scenario.robotCount() == 1 ? "n/a (a single robot)"
                                                    : "n/a";
            std::ostringstream out;
            out << std::fixed << std::setprecision(2) << mean << " ± " << deviation << " " << unit;
            return out.str();
        }

        /** `pushr simulate --algorithm NAME`: the ablation study's cell of one algorithm on one scenario
            (the same trials, seeds and figures as `pushr ablation` with the same seed). */
        int simulateAlgorithm(const AblationAlgorithmPtr &algorithm, const Scenario &scenario,
                              const PipelineInvocation &invocation, const MonteCarloOptions &trials,
                              const ActuationError &actuation)
        {
            AblationOptions options;
            options.trials = trials.trials;
            options.seed = trials.seed;
            options.jobs = trials.jobs;
            options.perturbRadius = trials.perturbRadius;
            options.context.planner = invocation.parameters;
            options.context.planner.useGivenAssignment = false;  // the algorithm chooses its assignment
            options.context.trial.actuation = {actuation};
            options.context.plans = std::make_shared<PlanCache>();
            std::cerr << "pushr simulate: " << algorithm->label() << " (" << algorithm->description() << ") on "
                      << scenario.name << "...\n";
            const AblationRun run = runAblation({scenario}, {algorithm}, options);
            const PreparedAlgorithm &prepared = run.prepared.at({scenario.name, algorithm->name()});
            if (!prepared.runner)
                return reportPlanFailure("pushr simulate", scenario, prepared.failure, invocation.json,
                                         {{"command", "simulate"},
                                          {"scenario", scenario.name},
                                          {"algorithm", algorithm->name()},
                                          {"message", prepared.failure}});
            const AblationCell cell = summarizeAblation(run.trials, {scenario.name}, {algorithm->name()}).front();
            const MonteCarloSummary &summary = cell.summary;
            if (invocation.json)
            {
                nlohmann::json result = trialSummaryJson(summary);
                result["command"] = "simulate";
                result["scenario"] = scenario.name;
                result["algorithm"] = algorithm->name();
                result["seed"] = options.seed;
                result["perturb_m"] = options.perturbRadius;
                result["crashes"] = cell.crashes;
                result["plan"] = prepared.plan ? planSummaryJson(scenario, *prepared.plan) : nlohmann::json(nullptr);
                std::cout << result.dump(2) << "\n";
                return static_cast<int>(kExitOk);
            }
            std::cout << std::fixed << std::setprecision(3) << algorithm->label() << " on " << scenario.name << ": "
                      << scenario.robotCount() << " robots, " << scenario.blockCount() << " blocks; "
                      << (prepared.plan ? "plan makespan " + figureText(prepared.plan->makespan) + " s"
                                        : std::string("no global plan"))
                      << "\n"
                      << summary.trials << " trials (start perturbation " << options.perturbRadius << " m, seed "
                      << options.seed << "):\n"
                      << "  success rate   " << summary.successRate << " (" << summary.successes << "/"
                      << summary.trials << "; " << summary.collisions << " collisions, " << summary.timeouts
                      << " timeouts, " << cell.crashes << " crashes)\n"
                      << "  makespan       "
                      << meanStd(summary.makespanMean, summary.makespanStd, "s", summary, scenario) << "\n"
                      << "  min distance   "
                      << meanStd(summary.minDistanceMean, summary.minDistanceStd, "m", summary, scenario) << "\n";
            return static_cast<int>(kExitOk);
        }
    }  // namespace

    int runSimulate(const std::vector<std::string> &arguments)
    {
        CommandLine line(
            "simulate",
            "usage: pushr simulate SCENARIO.yaml [--trials N] [--seed S] [--jobs J] [--perturb R] [--svg RUN.svg] "
            "[--json]\n\n"
            "Plans PuSHR once, then runs N simulated trials of the plan (one MPC per robot, quasistatic block\n"
            "pushing), each with every robot's start moved uniformly within R metres (the paper's Sec. V-A);\n"
            "prints the success rate, makespan and minimum distance (mean ± std over successful trials)");
        MonteCarloOptions options;
        ActuationError actuation;
        line.number("trials", &options.trials, Range<std::size_t>::between(1, limits::kMaxTrials), "number of trials");
        line.number("seed", &options.seed, Range<std::uint64_t>::atLeast(0), "base seed of the perturbations");
        line.jobs(&options.jobs, "trials run in parallel");
        line.number("perturb", &options.perturbRadius, Range<double>::between(0.0, 1.0),
                    "start perturbation radius, metres");
        line.number("speed-gain", &actuation.speedGain, Range<double>::aboveUpTo(0.0, 10.0),
                    "actuation error: applied / commanded speed");
        line.number("steering-offset", &actuation.steeringOffset, Range<double>::between(-0.5, 0.5),
                    "actuation error: steering offset, rad");
        line.number("command-delay", &actuation.commandDelay, Range<unsigned>::between(0, 100),
                    "actuation error: delay, control periods");
        line.output("svg", OutputKind::File, "draw the plan and the executed trial 1 as SVG", Presence::Optional);
        line.flag("json", "print one JSON object instead of the summary");
        const AlgorithmRegistry registry = AlgorithmRegistry::standard();
        std::string algorithm;
        line.choice("algorithm", &algorithm, registry.names(),
                    "run one algorithm of the ablation study (pushr, gp-ca, gp, ta-lc, lc) as `pushr ablation` does, "
                    "with its own assignment (--assignment is ignored); without it, PuSHR's plan is simulated");
        return runPipelineCommand(
            line, arguments, ScenarioArgument::Required,
            [&](const PipelineInvocation &invocation)
            {
                options.trial.actuation = {actuation};
                options.keepResults = false;  // memory independent of --trials
                const Scenario scenario = invocation.loadScenario(*line.text("scenario"));
                const std::optional<std::string> svgPath = line.text("svg");
                if (!algorithm.empty())
                {
                    if (svgPath)
                        throw boost::program_options::error("--svg is not available with --algorithm");
                    return simulateAlgorithm(registry.find(algorithm), scenario, invocation, options, actuation);
                }

                std::cerr << "pushr simulate: planning " << scenario.name << "...\n";
                const Plan plan = PushrPlanner(invocation.parameters).plan(scenario, invocation.deadline);
                const nlohmann::json planJson = planSummaryJson(scenario, plan);
                const std::string failure = planFailure(plan);
                if (!failure.empty())
                    return reportPlanFailure("pushr simulate", scenario, failure, invocation.json,
                                             {{"command", "simulate"},
                                              {"scenario", scenario.name},
                                              {"plan", planJson},
                                              {"message", failure}});

                if (svgPath)
                    options.traceTrial = 0;
                options.progress = stderrProgress("pushr simulate: " + scenario.name);
                const MonteCarloSummary summary = runTrials(plan, scenario, options);
                if (svgPath)
                {
                    const ExecutedTraces traces = executedTraces(summary.traced->metrics.trace);
                    writeOutput(*svgPath, "--svg", renderPlanSvg(scenario, plan, &traces));
                }

                if (invocation.json)
                {
                    nlohmann::json result = trialSummaryJson(summary);
                    result["command"] = "simulate";
                    result["scenario"] = scenario.name;
                    result["seed"] = options.seed;
                    result["perturb_m"] = options.perturbRadius;
                    result["plan"] = planJson;
                    result["physics"] = physicsJson(scenario, plan, options.trial.mpc);
                    result["svg"] = svgPath ? nlohmann::json(*svgPath) : nlohmann::json(nullptr);
                    std::cout << result.dump(2) << "\n";
                    return static_cast<int>(kExitOk);
                }
                const std::string paper = paperScenarioName(scenario.name);
                std::cout << std::fixed << std::setprecision(3) << "PuSHR on " << scenario.name
                          << (paper.empty() ? "" : " (" + paper + ")") << ": " << scenario.robotCount() << " robots, "
                          << scenario.blockCount() << " blocks; planned in " << plan.planningTime
                          << " s, plan makespan " << std::setprecision(2) << plan.makespan << " s\n"
                          << summary.trials << " trials (start perturbation " << options.perturbRadius << " m, seed "
                          << options.seed << "):\n"
                          << "  success rate   " << summary.successRate << " (" << summary.successes << "/"
                          << summary.trials << "; " << summary.collisions << " collisions, " << summary.timeouts
                          << " timeouts)\n"
                          << "  makespan       "
                          << meanStd(summary.makespanMean, summary.makespanStd, "s", summary, scenario) << "\n"
                          << "  min distance   "
                          << meanStd(summary.minDistanceMean, summary.minDistanceStd, "m", summary, scenario) << "\n"
                          << "  worst block    " << std::setprecision(3) << summary.worstBlockError
                          << " m from its goal\n";
                if (svgPath)
                    std::cout << "  wrote          " << *svgPath << "\n";
                return static_cast<int>(kExitOk);
            });
    }
}  // namespace ompl_pushr::cli
