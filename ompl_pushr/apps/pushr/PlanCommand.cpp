// pushr plan: the offline half of PuSHR (assignment, CL-CBS approach and push), validated and saved.
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>

#include "Commands.h"
#include "PipelineSupport.h"
#include "ompl_pushr/io/AtomicFileWriter.h"
#include "ompl_pushr/io/PlanJson.h"
#include "ompl_pushr/io/ScenarioLoader.h"

namespace po = boost::program_options;

namespace ompl_pushr::cli
{
    int runPlan(const std::vector<std::string> &arguments)
    {
        po::options_description visible(
            "usage: pushr plan SCENARIO.yaml -o PLAN.json [--svg PLAN.svg] [--time-limit S] [--assignment ta|given] "
            "[--json]\n\n"
            "Plans PuSHR on a scenario (task assignment, then CL-CBS to the blocks and CL-CBS pushing them),\n"
            "re-checks every segment with the plan validator and writes the plan; exits 3 if planning fails");
        visible.add_options()("help,h", "show this help")("output,o", po::value<std::string>()->required(),
                                                          "the plan file to write (JSON)")(
            "svg", po::value<std::string>(), "also draw the plan as SVG")(
            "json", "print one JSON object instead of the summary");
        return runPipelineCommand(
            "plan", arguments, visible, ScenarioArgument::Required,
            [&](const PipelineInvocation &invocation)
            {
                const po::variables_map &values = invocation.values;
                const bool json = invocation.json;
                const Scenario scenario = invocation.loadScenario(values["scenario"].as<std::string>());
                const std::string outputPath = values["output"].as<std::string>();
                const std::optional<std::string> svgPath = optionalString(values, "svg");
                // Opening the writers first reports an unwritable path before minutes of planning.
                std::unique_ptr<AtomicFileWriter> planWriter = openOutput(outputPath, "--output");
                std::unique_ptr<AtomicFileWriter> svgWriter = svgPath ? openOutput(*svgPath, "--svg") : nullptr;

                const Plan plan = PushrPlanner(invocation.parameters).plan(scenario);
                const std::string failure = planFailure(plan);
                nlohmann::json summary = planSummaryJson(scenario, plan);
                summary["command"] = "plan";
                summary["scenario"] = scenario.name;
                summary["message"] = failure.empty() ? plan.message : failure;
                if (!failure.empty())  // the writers remove their temporaries
                    return reportPlanFailure("pushr plan", scenario, failure, json, summary);

                planWriter->stream() << toJson(plan).dump(1) << "\n";
                if (svgWriter)
                    svgWriter->stream() << renderPlanSvg(scenario, plan);
                planWriter->commit();
                if (svgWriter)
                    svgWriter->commit();

                summary["output"] = outputPath;
                summary["svg"] = svgPath ? nlohmann::json(*svgPath) : nlohmann::json(nullptr);
                summary["segments"] = plan.segments.size();
                if (json)
                {
                    std::cout << summary.dump(2) << "\n";
                    return static_cast<int>(kExitOk);
                }
                std::cout << std::fixed << std::setprecision(2) << "PuSHR plan for " << scenario.name << " ("
                          << scenario.robotCount() << " robots, " << scenario.blockCount() << " blocks)\n"
                          << "  assignment (" << plan.assignmentSource << ", " << plan.rounds.size() << " round"
                          << (plan.rounds.size() == 1 ? "" : "s") << "):\n"
                          << describeAssignment(scenario, plan, "    ") << "  planning time  " << std::setprecision(3)
                          << plan.planningTime << " s\n"
                          << "  makespan       " << std::setprecision(2) << plan.makespan << " s ("
                          << plan.segments.size() << " synchronised segments, all validated)\n"
                          << "  wrote          " << outputPath << (svgPath ? ", " + *svgPath : std::string()) << "\n";
                return static_cast<int>(kExitOk);
            });
    }
}  // namespace ompl_pushr::cli
