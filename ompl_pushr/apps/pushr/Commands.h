#ifndef OMPL_PUSHR_APPS_PUSHR_COMMANDS_H
#define OMPL_PUSHR_APPS_PUSHR_COMMANDS_H

#include <string>
#include <vector>

namespace ompl_pushr::cli
{
    /** \brief Exit codes shared by every subcommand. */
    enum ExitCode : int
    {
        kExitOk = 0,
        kExitInputError = 1,     ///< bad file, bad value, unknown option
        kExitUsage = 2,          ///< wrong command line: a bad option value, or an output that would destroy a file
        kExitNotSolved = 3,      ///< planning ended in timeout or infeasibility
        kExitInternalError = 4,  ///< a bug (please report), or out of memory
        kExitInvalidPlan = 5,    ///< pushr check: the plan violates the scenario
    };

    /** \brief A subcommand: receives its arguments without the program and command names. */
    using CommandFunction = int (*)(const std::vector<std::string> &arguments);

    struct Command
    {
        const char *name;
        const char *summary;
        CommandFunction run;
    };

    /** \brief The registered subcommands, in the order `pushr --help` lists them. */
    const std::vector<Command> &commands();

    // One function per subcommand, each in its own <Name>Command.cpp.
    int runValidate(const std::vector<std::string> &arguments);
    int runGenerate(const std::vector<std::string> &arguments);
    int runClcbs(const std::vector<std::string> &arguments);
    int runAssign(const std::vector<std::string> &arguments);
    int runPlan(const std::vector<std::string> &arguments);
    int runSimulate(const std::vector<std::string> &arguments);
    int runRun(const std::vector<std::string> &arguments);
    int runCheck(const std::vector<std::string> &arguments);
    int runAblation(const std::vector<std::string> &arguments);

    /** \brief A number in 4 significant digits, for messages and figures. */
    std::string figureText(double value);
}  // namespace ompl_pushr::cli

#endif
