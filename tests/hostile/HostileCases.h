#ifndef OMPL_PUSHR_TESTS_HOSTILE_HOSTILE_CASES_H
#define OMPL_PUSHR_TESTS_HOSTILE_HOSTILE_CASES_H

// The catalogue of hostile command lines: what a careless user or an attacker gives every pushr
// subcommand (issue 12), each with the exit code and the message pushr must answer with. The GoogleTest
// suite in this folder asserts them; benchmarks/hostile_input runs the same cases and prints wall time
// and peak memory. Every case works in a folder of its own: special files (symbolic links, FIFOs,
// read-only files, links to /dev/null or /dev/zero) are made there, never in the system's folders.
#include <filesystem>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "ChildProcess.h"

namespace ompl_pushr::hostile
{
    namespace fs = std::filesystem;

    /** \brief Where a case finds pushr and the bundled data. */
    struct CaseEnvironment
    {
        std::string pushr;      ///< the pushr executable
        std::string scenarios;  ///< data/scenarios, for {data}
    };

    /** \brief One hostile command line and what pushr must do with it. */
    struct HostileCase
    {
        std::string name;  ///< unique, a valid test name
        /** \brief Arguments after "pushr"; "{dir}" is the case's folder, "{data}" the bundled scenarios. */
        std::vector<std::string> arguments;
        /** \brief The exit codes that are right (one, or {0, 3} where only the machine's speed decides
            whether a search finishes within its limit). */
        std::vector<int> exitCodes;
        /** \brief Text stderr must contain ("stdout:" first: stdout must). */
        std::string message;
        /** \brief The command's own time limit, seconds (0: none); the benchmark checks the deadline
            limit + max(10 %, 0.5 s) against it. */
        double timeLimit{0.0};
        /** \brief Makes the case's files in its folder; false if the case cannot run here (skipped). */
        std::function<bool(const fs::path &dir)> prepare;
        /** \brief After the run: what is wrong with the folder or the output, or "" (nothing changed that
            should not have, the outputs are what they should be). */
        std::function<std::string(const fs::path &dir, const ChildRun &run)> check;
        ChildOptions child;
    };

    /** \brief How GoogleTest prints a case: by its name. */
    inline void PrintTo(const HostileCase &hostileCase, std::ostream *out)
    {
        *out << hostileCase.name;
    }

    /** \brief Every case, in a fixed order. */
    const std::vector<HostileCase> &hostileCases();

    /** \brief The case's arguments with {dir} and {data} filled in. */
    std::vector<std::string> expandedArguments(const HostileCase &hostileCase, const fs::path &dir,
                                               const CaseEnvironment &environment);

    /** \brief "pushr validate {dir}/zero": the command line as the table shows it. */
    std::string commandLine(const HostileCase &hostileCase);

    /** \brief Runs the case (prepared already) with \e dir as its folder; stdout and stderr are captured
        beside it, in \e captureDirectory. */
    ChildRun runCase(const HostileCase &hostileCase, const fs::path &dir, const fs::path &captureDirectory,
                     const CaseEnvironment &environment);

    /** \brief Names of files in \e dir (recursively) that look like AtomicFileWriter temporaries. */
    std::vector<std::string> leftoverTemporaries(const fs::path &dir);
}  // namespace ompl_pushr::hostile

#endif
