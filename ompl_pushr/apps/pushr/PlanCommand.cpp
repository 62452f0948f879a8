// pushr plan: the offline half of PuSHR (assignment, CL-CBS approach and push), validated and saved.
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>

#include "Commands.h"
#include "PipelineSupport.h"
#include "ompl_pushr/io/PlanJson.h"
#include "ompl_pushr/io/ScenarioLoader.h"

namespace ompl_pushr::cli
{
    int runPlan(const std::vector<std::string> &arguments)
    {
        CommandLine line(
            "plan",
            "usage: pushr plan SCENARIO.yaml -o PLAN.json [--svg PLAN.svg] [--time-limit S] [--assignment ta|given] "
            "[--json]\n\n"
            "Plans PuSHR on a scenario (task assignment, then CL-CBS to the blocks and CL-CBS pushing them),\n"
            "re-checks every segment with the plan validator and writes the plan; exits 3 if planning fails");
        line.output("output,o", OutputKind::File, "the plan file to write (JSON)", Presence::Required);
        line.output("svg", OutputKind::File, "also draw the plan as SVG", Presence::Optional);
        line.flag("json", "print one JSON object instead of the summary");
        return runPipelineCommand(
            line, arguments, ScenarioArgument::Required,
            [&](const PipelineInvocation &invocation)
            {
                const bool json = invocation.json;
                const Scenario scenario = invocation.loadScenario(*line.text("scenario"));
                const std::string outputPath = *line.text("output");
                const std::optional<std::string> svgPath = line.text("svg");

                const Plan plan = PushrPlanner(invocation.parameters).plan(scenario, invocation.deadline);
                const std::string failure = planFailure(plan);
                nlohmann::json summary = planSummaryJson(scenario, plan);
                summary["command"] = "plan";
                summary["scenario"] = scenario.name;
                summary["message"] = failure.empty() ? plan.message : failure;
                if (!failure.empty())  // nothing is written
                    return reportPlanFailure("pushr plan", scenario, failure, json, summary);

                writeOutput(outputPath, "--output", toJson(plan).dump(1) + "\n");
                if (svgPath)
                    writeOutput(*svgPath, "--svg", renderPlanSvg(scenario, plan));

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
