// pushr validate: loads a scenario with every check the planners rely on and prints what it holds.
#include <iostream>

#include "CliSupport.h"
#include "Commands.h"
#include "ompl_pushr/io/InputError.h"
#include "ompl_pushr/io/ScenarioJson.h"
#include "ompl_pushr/io/ScenarioLoader.h"
#include "ompl_pushr/io/ScenarioSummary.h"

namespace po = boost::program_options;

namespace ompl_pushr::cli
{
    int runValidate(const std::vector<std::string> &arguments)
    {
        po::options_description visible(
            "usage: pushr validate SCENARIO.yaml [--json]\n\n"
            "Checks a PuSHR scenario file (format A or B) and prints a summary; "
            "exits 1 on the first error");
        visible.add_options()("help,h", "show this help")("json", "print one JSON object instead of the summary");
        po::options_description all;
        all.add(visible).add_options()("scenario", po::value<std::string>()->required(), "scenario file");

        return runGuarded(
            "validate", visible,
            [&]
            {
                const po::variables_map values = parseArguments(arguments, all, {"scenario"});
                if (values.count("help") != 0)
                {
                    std::cout << visible << "\n";
                    return static_cast<int>(kExitOk);
                }
                const std::string path = values["scenario"].as<std::string>();
                const bool json = values.count("json") != 0;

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
                    throw;  // runGuarded prints the one-line message on stderr and picks the exit code
                }
            });
    }
}  // namespace ompl_pushr::cli
