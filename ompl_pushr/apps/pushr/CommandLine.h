#ifndef OMPL_PUSHR_APPS_PUSHR_COMMAND_LINE_H
#define OMPL_PUSHR_APPS_PUSHR_COMMAND_LINE_H

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <boost/program_options.hpp>

#include "StrictOptions.h"
#include "ompl_pushr/io/OutputTarget.h"
#include "ompl_pushr/io/ResourceLimits.h"

namespace ompl_pushr::cli
{
    /** \brief Whether a file argument must be given. */
    enum class Presence
    {
        Required,
        Optional
    };

    /** \brief The command line of one pushr subcommand: every number parsed strictly against its range
        (StrictOptions.h), input files and output targets declared as such, and all of it checked
        before the command does any work. A new subcommand adopts it like this:
        \code
        int runFrob(const std::vector<std::string> &arguments)
        {
            CommandLine line("frob", "usage: pushr frob SCENARIO.yaml -o OUT.json [--trials N]\n\nWhat it does");
            std::size_t trials = 10;
            double timeLimit = 60.0;
            line.input("scenario", "scenario file");  // positional, in declaration order
            line.output("output,o", OutputKind::File, "the file to write", Presence::Required);
            line.number("trials", &trials, Range<std::size_t>::between(1, limits::kMaxTrials), "trials");
            line.timeLimit(&timeLimit, "seconds of planning");
            line.flag("json", "print one JSON object");
            return runCommand(line, arguments, [&] { ...; return static_cast<int>(kExitOk); });
        }
        \endcode
        runCommand() answers --help, and turns a bad value, a missing argument, an output that equals
        an input or would destroy something (checkOutputTargets()) into a one-line message and exit
        2, a bad input file (InputError) into exit 1, and anything else into exit 4; nothing is left
        to std::terminate. The caps of numeric options come from io/ResourceLimits.h. */
    class CommandLine
    {
    public:
        /** \brief \e command is the subcommand's name for messages ("plan"), \e usage the --help caption. */
        CommandLine(std::string command, const std::string &usage);

        /** \brief Adds ordinary options (strings, flags), as options_description::add_options(). */
        boost::program_options::options_description_easy_init add() { return visible_.add_options(); }

        /** \brief A flag without a value. */
        CommandLine &flag(const char *name, const char *help);

        /** \brief A number in \e range stored in \e store, whose current value is the default. */
        template <typename T>
        CommandLine &number(const char *name, T *store, Range<T> range, const char *help)
        {
            const std::string described = std::string(help) + "; " + range.describe();
            visible_.add_options()(name, cli::number(store, range), described.c_str());
            return *this;
        }

        /** \brief One of \e allowed, stored in \e store, whose current value is the default. */
        CommandLine &choice(const char *name, std::string *store, std::vector<std::string> allowed, const char *help);

        /** \brief --time-limit in seconds: > 0; inf or limits::kUnlimitedTime and more mean no limit. */
        CommandLine &timeLimit(double *seconds, const char *help);

        /** \brief --jobs: 1 to limits::kMaxJobs, lowered to the hardware threads with a warning. */
        CommandLine &jobs(unsigned *jobs, const char *help);

        /** \brief A positional input file (in declaration order); an output may not be the same file. */
        CommandLine &input(const char *name, const char *help, Presence presence = Presence::Required);

        /** \brief An output option, checked against its kind before any work (checkOutputTargets()). */
        CommandLine &output(const char *name, OutputKind kind, const char *help, Presence presence);

        /** \brief Parses and checks; false if --help was answered. Throws boost::program_options::error
            or OutputTargetError. */
        bool parse(const std::vector<std::string> &arguments);

        /** \brief Whether an option or flag was given (or has a default). */
        bool has(const std::string &name) const { return values_.count(name) != 0; }

        /** \brief The value of a string option or file argument, if given. */
        std::optional<std::string> text(const std::string &name) const;

        const std::string &command() const { return command_; }
        const boost::program_options::variables_map &values() const { return values_; }

    private:
        struct FileArgument
        {
            std::string name;  ///< the long name ("output" of "output,o")
            OutputKind kind{OutputKind::File};
        };

        std::string command_;
        boost::program_options::options_description visible_;
        boost::program_options::options_description hidden_;
        std::vector<std::string> positional_;
        std::vector<FileArgument> outputs_;
        std::vector<std::pair<std::string, unsigned *>> jobs_;
        boost::program_options::variables_map values_;
    };

    /** \brief Parses \e line and runs \e body under pushr's exit-code policy (see CommandLine). */
    int runCommand(CommandLine &line, const std::vector<std::string> &arguments, const std::function<int()> &body);
}  // namespace ompl_pushr::cli

#endif
