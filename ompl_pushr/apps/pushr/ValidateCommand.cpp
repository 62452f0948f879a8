// pushr validate: loads a scenario with every check the planners rely on and prints what it holds.
#include <iostream>

#include "CommandLine.h"
#include "Commands.h"
#include "ompl_pushr/io/InputError.h"
#include "ompl_pushr/io/ScenarioJson.h"
#include "ompl_pushr/io/ScenarioLoader.h"
#include "ompl_pushr/io/ScenarioSummary.h"

namespace ompl_pushr::cli
{
    int runValidate(const std::vector<std::string> &arguments)
    {
        CommandLine line("validate",
                         "usage: pushr validate SCENARIO.yaml [--json]\n\n"
                         "Checks a PuSHR scenario file (format A or B) and prints a summary; "
                         "exits 1 on the first error");
        line.flag("json", "print one JSON object instead of the summary");
        line.input("scenario", "scenario file");

        return runCommand(
            line, arguments,
            [&]
            {
                const std::string path = *line.text("scenario");
                const bool json = line.has("json");
                std::vector<std::string> warnings;
                try
                {
                    const Scenario scenario = loadScenario(path, &warnings);
                    if (json)
                        std::cout << nlohmann::json{{"command", "validate"},
                                                    {"valid", true},
                                                    {"scenario", toJson(scenario)},
                                                    {"warnings", warnings}}
                                         .dump(2)
                                  << "\n";
                    else
                        std::cout << formatScenarioSummary(scenario, warnings) << "valid: " << scenario.robotCount()
                                  << " robots, " << scenario.blockCount() << " blocks\n";
                    return static_cast<int>(kExitOk);
                }
                catch (const InputError &error)
                {
                    if (json)
                        std::cout << nlohmann::json{{"command", "validate"}, {"valid", false}, {"error", toJson(error)}}
                                         .dump(2)
                                  << "\n";
                    throw;  // runCommand prints the one-line message and picks the exit code
                }
            });
    }
}  // namespace ompl_pushr::cli
