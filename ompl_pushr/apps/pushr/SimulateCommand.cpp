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
#include "ompl_pushr/io/ScenarioLoader.h"

namespace po = boost::program_options;

namespace ompl_pushr::cli
{
    namespace
    {
        std::string meanStd(double mean, double deviation, const char *unit)
        {
            if (!std::isfinite(mean))
                return "n/a (no successful trial)";
            std::ostringstream out;
            out << std::fixed << std::setprecision(2) << mean << " ± " << deviation << " " << unit;
            return out.str();
        }
    }  // namespace

    int runSimulate(const std::vector<std::string> &arguments)
    {
        po::options_description visible(
            "usage: pushr simulate SCENARIO.yaml [--trials N] [--seed S] [--jobs J] [--perturb R] [--svg RUN.svg] "
            "[--json]\n\n"
            "Plans PuSHR once, then runs N simulated trials of the plan (one MPC per robot, quasistatic block\n"
            "pushing), each with every robot's start moved uniformly within R metres (the paper's Sec. V-A);\n"
            "prints the success rate, makespan and minimum distance (mean ± std over successful trials)");
        MonteCarloOptions defaults;
        visible.add_options()("help,h", "show this help")(
            "trials", po::value<std::size_t>()->default_value(defaults.trials), "number of trials")(
            "seed", po::value<std::uint64_t>()->default_value(defaults.seed), "base seed of the perturbations")(
            "jobs", po::value<unsigned>()->default_value(1), "trials run in parallel")(
            "perturb", po::value<double>()->default_value(defaults.perturbRadius), "start perturbation radius, metres")(
            "speed-gain", po::value<double>()->default_value(1.0), "actuation error: applied / commanded speed")(
            "steering-offset", po::value<double>()->default_value(0.0), "actuation error: steering offset, rad")(
            "command-delay", po::value<unsigned>()->default_value(0), "actuation error: delay, control periods")(
            "svg", po::value<std::string>(), "draw the plan and the executed trial 1 as SVG")(
            "json", "print one JSON object instead of the summary");
        return runPipelineCommand(
            "simulate", arguments, visible, ScenarioArgument::Required,
            [&](const PipelineInvocation &invocation)
            {
                const po::variables_map &values = invocation.values;
                MonteCarloOptions options;
                options.trials = values["trials"].as<std::size_t>();
                options.seed = values["seed"].as<std::uint64_t>();
                options.jobs = values["jobs"].as<unsigned>();
                options.perturbRadius = values["perturb"].as<double>();
                if (options.trials == 0)
                    throw po::invalid_option_value("--trials 0 (must be at least 1)");
                if (options.jobs == 0)
                    throw po::invalid_option_value("--jobs 0 (must be at least 1)");
                if (!(options.perturbRadius >= 0.0) || !std::isfinite(options.perturbRadius))
                    throw po::invalid_option_value("--perturb (must be a non-negative number of metres)");
                ActuationError actuation;
                actuation.speedGain = values["speed-gain"].as<double>();
                actuation.steeringOffset = values["steering-offset"].as<double>();
                actuation.commandDelay = values["command-delay"].as<unsigned>();
                if (!(actuation.speedGain > 0.0) || !std::isfinite(actuation.speedGain) ||
                    !std::isfinite(actuation.steeringOffset))
                    throw po::invalid_option_value("--speed-gain / --steering-offset (must be finite, gain positive)");
                options.trial.actuation = {actuation};

                const Scenario scenario = invocation.loadScenario(values["scenario"].as<std::string>());
                const std::optional<std::string> svgPath = optionalString(values, "svg");
                std::unique_ptr<AtomicFileWriter> svgWriter = svgPath ? openOutput(*svgPath, "--svg") : nullptr;

                std::cerr << "pushr simulate: planning " << scenario.name << "...\n";
                const Plan plan = PushrPlanner(invocation.parameters).plan(scenario);
                const nlohmann::json planJson = planSummaryJson(scenario, plan);
                const std::string failure = planFailure(plan);
                if (!failure.empty())
                    return reportPlanFailure("pushr simulate", scenario, failure, invocation.json,
                                             {{"command", "simulate"},
                                              {"scenario", scenario.name},
                                              {"plan", planJson},
                                              {"message", failure}});

                if (svgWriter)
                    options.traceTrial = 0;
                options.progress = stderrProgress("pushr simulate: " + scenario.name);
                const MonteCarloSummary summary = runTrials(plan, scenario, options);
                if (svgWriter)
                {
                    const ExecutedTraces traces = executedTraces(summary.results.front().metrics.trace);
                    svgWriter->stream() << renderPlanSvg(scenario, plan, &traces);
                    svgWriter->commit();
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
                          << "  makespan       " << meanStd(summary.makespanMean, summary.makespanStd, "s") << "\n"
                          << "  min distance   " << meanStd(summary.minDistanceMean, summary.minDistanceStd, "m")
                          << "\n"
                          << "  worst block    " << std::setprecision(3) << summary.worstBlockError
                          << " m from its goal\n";
                if (svgPath)
                    std::cout << "  wrote          " << *svgPath << "\n";
                return static_cast<int>(kExitOk);
            });
    }
}  // namespace ompl_pushr::cli
