#ifndef OMPL_PUSHR_TESTS_HOSTILE_CHILD_PROCESS_H
#define OMPL_PUSHR_TESTS_HOSTILE_CHILD_PROCESS_H

// Runs a program as a child process the way a user's shell would, and measures it: exit status (or
// the signal that ended it), wall time and peak memory (wait4's ru_maxrss). Shared by the hostile-input
// tests and the hostile_input benchmark.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace ompl_pushr::hostile
{
    /** \brief How to run the child. */
    struct ChildOptions
    {
        /** \brief Killed (SIGKILL) after this many seconds: a hang, reported as timedOut. */
        double timeoutSeconds{60.0};
        /** \brief Send \e signal after this many seconds (negative: never): an interrupted run. */
        double signalAfterSeconds{-1.0};
        int signal{2};  // SIGINT
        /** \brief RLIMIT_STACK of the child, bytes (0: inherited). glibc sizes thread stacks by it, so a
            huge value makes every std::thread fail to start. */
        std::uintmax_t stackLimitBytes{0};
    };

    /** \brief What one run did. */
    struct ChildRun
    {
        /** \brief The exit status, or 128 + the signal that ended the child (as a shell reports it). */
        int exitCode{-1};
        bool timedOut{false};
        double wallSeconds{0.0};
        long peakKilobytes{0};  ///< ru_maxrss of the child
        std::string out;
        std::string err;
    };

    /** \brief Runs \e program with \e arguments in \e workingDirectory, stdin from /dev/null, stdout and
        stderr captured through files in \e captureDirectory (keep it apart from the working directory,
        whose contents the caller may inspect). */
    ChildRun runChild(const std::string &program, const std::vector<std::string> &arguments,
                      const std::filesystem::path &workingDirectory, const std::filesystem::path &captureDirectory,
                      const ChildOptions &options = {});
}  // namespace ompl_pushr::hostile

#endif
