// pushr: the command-line front end of ompl_pushr. Every subcommand lives in its own file; this one
// only dispatches.
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include <ompl/util/Console.h>

#include "Commands.h"
#include "ompl_pushr/io/AtomicFileWriter.h"

namespace ompl_pushr::cli
{
    const std::vector<Command> &commands()
    {
        static const std::vector<Command> registered = {
            {"validate", "check a PuSHR scenario file and print a summary", runValidate},
            {"generate", "write random solvable PuSHR scenarios (both formats) into a folder", runGenerate},
            {"clcbs", "plan a CL-CBS benchmark instance and write the original's solution schema", runClcbs},
            {"assign", "ECBS-TA task assignment of a scenario or an ECBS-TA instance", runAssign},
            {"plan", "plan PuSHR on a scenario (assignment + CL-CBS), validate, write JSON/SVG", runPlan},
            {"check", "check a plan file against its scenario, independently of the planner", runCheck},
            {"simulate", "plan, then run Monte-Carlo trials in the pushing simulator", runSimulate},
            {"ablation", "the paper's ablation study: every algorithm on every scenario, Tables I-III", runAblation},
            {"run", "PuSHR end to end on a scenario (default: bundled S4.a); what `pushr` does", runRun},
        };
        return registered;
    }

    namespace
    {
        void printUsage(std::ostream &out)
        {
            out << "usage: pushr <command> [options]   (pushr <command> --help for its options)\n\ncommands:\n";
            for (const auto &command : commands())
                out << "  " << command.name
                    << std::string(12 - std::min<std::size_t>(11, std::strlen(command.name)), ' ') << command.summary
                    << "\n";
        }
    }  // namespace
}  // namespace ompl_pushr::cli

int main(int argc, char **argv)
{
    using namespace ompl_pushr::cli;
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    // An interrupt while an output is being written leaves neither a partial file nor a temporary.
    ompl_pushr::removeTemporariesOnSignals();
    std::vector<std::string> arguments(argv + 1, argv + argc);
    if (arguments.empty())
    {
        // The README's main job: PuSHR on the bundled default scenario.
        for (const auto &command : commands())
            if (std::strcmp(command.name, "run") == 0)
                return command.run({});
        printUsage(std::cerr);
        return kExitUsage;
    }
    if (arguments[0] == "--help" || arguments[0] == "-h" || arguments[0] == "help")
    {
        printUsage(std::cout);
        return kExitOk;
    }
    for (const auto &command : commands())
        if (arguments[0] == command.name)
            return command.run(std::vector<std::string>(arguments.begin() + 1, arguments.end()));
    std::cerr << "pushr: unknown command '" << arguments[0] << "'\n";
    printUsage(std::cerr);
    return kExitUsage;
}
