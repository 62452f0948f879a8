#include "CliSupport.h"

#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "Commands.h"
#include "ompl_pushr/io/InputError.h"

namespace po = boost::program_options;

namespace ompl_pushr::cli
{
    po::variables_map parseArguments(const std::vector<std::string> &arguments, const po::options_description &options,
                                     const std::vector<std::string> &positionalNames)
    {
        po::positional_options_description positional;
        for (const auto &name : positionalNames)
            positional.add(name.c_str(), 1);
        po::variables_map values;
        po::store(po::command_line_parser(arguments).options(options).positional(positional).run(), values);
        if (values.count("help") == 0)
            po::notify(values);
        return values;
    }

    int runGuarded(const std::string &commandName, const po::options_description &options,
                   const std::function<int()> &body)
    {
        try
        {
            return body();
        }
        catch (const po::error &e)
        {
            std::cerr << "pushr " << commandName << ": " << e.what() << "\n"
                      << "usage: pushr " << commandName << " [options]; see 'pushr " << commandName
                      << " --help'\n";
            return kExitUsage;
        }
        catch (const InputError &e)
        {
            std::cerr << "pushr " << commandName << ": error: " << e.what() << "\n";
            return kExitInputError;
        }
        catch (const std::exception &e)
        {
            std::cerr << "pushr " << commandName << ": error: " << e.what() << "\n";
            return kExitInternalError;
        }
        (void)options;
    }

    std::string bundledScenarioDir()
    {
        if (const char *fromEnvironment = std::getenv("OMPL_PUSHR_DATA_DIR"))
            return std::string(fromEnvironment) + "/scenarios";
        if (std::filesystem::is_directory(OMPL_PUSHR_SOURCE_DATA_DIR "/scenarios"))
            return OMPL_PUSHR_SOURCE_DATA_DIR "/scenarios";
        return OMPL_PUSHR_INSTALLED_DATA_DIR "/scenarios";
    }
}  // namespace ompl_pushr::cli
