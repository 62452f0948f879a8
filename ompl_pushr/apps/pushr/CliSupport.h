#ifndef OMPL_PUSHR_APPS_PUSHR_CLI_SUPPORT_H
#define OMPL_PUSHR_APPS_PUSHR_CLI_SUPPORT_H

#include <functional>
#include <string>
#include <vector>

#include <boost/program_options.hpp>

namespace ompl_pushr::cli
{
    /** \brief Parses a subcommand's arguments with Boost.Program_options; positional names are
        given in order. Throws boost::program_options::error on bad usage. */
    boost::program_options::variables_map parseArguments(const std::vector<std::string> &arguments,
                                                         const boost::program_options::options_description &options,
                                                         const std::vector<std::string> &positionalNames);

    /** \brief Runs a subcommand body and turns every exception into a short message on stderr and an
        exit code: usage errors 2, input errors 1, anything else 4. Prints usage on --help. */
    int runGuarded(const std::string &commandName, const boost::program_options::options_description &options,
                   const std::function<int()> &body);

    /** \brief The folder with the bundled scenarios: $OMPL_PUSHR_DATA_DIR, else the source tree's
        data/scenarios, else the installed share/ompl_pushr/scenarios. */
    std::string bundledScenarioDir();
}  // namespace ompl_pushr::cli

#endif
