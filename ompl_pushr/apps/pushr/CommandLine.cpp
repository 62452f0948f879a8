#include "CommandLine.h"

#include <iostream>
#include <new>

#include "Commands.h"
#include "ompl_pushr/io/InputError.h"

namespace po = boost::program_options;

namespace ompl_pushr::cli
{
    namespace
    {
        /** "output" of "output,o". */
        std::string longName(const char *name)
        {
            const std::string text(name);
            return text.substr(0, text.find(','));
        }

        po::typed_value<std::string> *pathValue(Presence presence)
        {
            po::typed_value<std::string> *value = po::value<std::string>();
            if (presence == Presence::Required)
                value->required();
            return value;
        }
    }  // namespace

    CommandLine::CommandLine(std::string command, const std::string &usage)
        : command_(std::move(command)), visible_(usage)
    {
        visible_.add_options()("help,h", "show this help");
    }

    CommandLine &CommandLine::flag(const char *name, const char *help)
    {
        visible_.add_options()(name, help);
        return *this;
    }

    CommandLine &CommandLine::choice(const char *name, std::string *store, std::vector<std::string> allowed,
                                     const char *help)
    {
        visible_.add_options()(name, cli::choice(store, std::move(allowed)), help);
        return *this;
    }

    CommandLine &CommandLine::timeLimit(double *seconds, const char *help)
    {
        return number("time-limit", seconds, Range<double>::seconds(limits::kUnlimitedTime), help);
    }

    CommandLine &CommandLine::jobs(unsigned *jobs, const char *help)
    {
        jobs_.emplace_back("jobs", jobs);
        return number("jobs", jobs, Range<unsigned>::between(1, limits::kMaxJobs), help);
    }

    CommandLine &CommandLine::input(const char *name, const char *help, Presence presence)
    {
        hidden_.add_options()(name, pathValue(presence), help);
        positional_.push_back(name);
        return *this;
    }

    CommandLine &CommandLine::output(const char *name, OutputKind kind, const char *help, Presence presence)
    {
        visible_.add_options()(name, pathValue(presence), help);
        outputs_.push_back({longName(name), kind});
        return *this;
    }

    bool CommandLine::parse(const std::vector<std::string> &arguments)
    {
        po::options_description all;
        all.add(visible_).add(hidden_);
        po::positional_options_description positional;
        for (const std::string &name : positional_)
            positional.add(name.c_str(), 1);
        po::store(po::command_line_parser(arguments).options(all).positional(positional).run(), values_);
        if (values_.count("help") != 0)
        {
            std::cout << visible_ << "\n";
            return false;
        }
        po::notify(values_);
        for (const auto &[name, store] : jobs_)
            *store = usableJobs(*store, "pushr " + command_);

        std::vector<OutputTarget> outputs;
        for (const FileArgument &output : outputs_)
            if (const std::optional<std::string> path = text(output.name))
                outputs.push_back({"--" + output.name, *path, output.kind});
        std::vector<std::string> inputs;
        for (const std::string &name : positional_)
            if (const std::optional<std::string> path = text(name))
                inputs.push_back(*path);
        checkOutputTargets(outputs, inputs);
        return true;
    }

    std::optional<std::string> CommandLine::text(const std::string &name) const
    {
        return values_.count(name) != 0 ? std::optional<std::string>(values_[name].as<std::string>()) : std::nullopt;
    }

    int runCommand(CommandLine &line, const std::vector<std::string> &arguments, const std::function<int()> &body)
    {
        const std::string prefix = "pushr " + line.command();
        try
        {
            if (!line.parse(arguments))
                return kExitOk;
            return body();
        }
        catch (const po::error &e)
        {
            std::cerr << prefix << ": " << e.what() << "\n"
                      << "usage: " << prefix << " [options]; see '" << prefix << " --help'\n";
            return kExitUsage;
        }
        catch (const OutputTargetError &e)
        {
            std::cerr << prefix << ": " << e.what() << "\n";
            return kExitUsage;
        }
        catch (const InputError &e)
        {
            std::cerr << prefix << ": error: " << e.what() << "\n";
            return kExitInputError;
        }
        catch (const std::bad_alloc &)
        {
            std::cerr << prefix << ": error: out of memory\n";
            return kExitInternalError;
        }
        catch (const std::exception &e)
        {
            std::cerr << prefix << ": error: " << e.what() << "\n";
            return kExitInternalError;
        }
    }
}  // namespace ompl_pushr::cli
