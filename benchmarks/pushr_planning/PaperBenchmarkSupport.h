#ifndef OMPL_PUSHR_BENCHMARKS_PUSHR_PLANNING_PAPER_BENCHMARK_SUPPORT_H
#define OMPL_PUSHR_BENCHMARKS_PUSHR_PLANNING_PAPER_BENCHMARK_SUPPORT_H

// What the two paper benchmarks (planning time, simulated trials) share: the scenario list in the
// paper's table order and how they read their command line.
#include <cstdlib>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

#include <boost/program_options.hpp>

#include "StrictOptions.h"
#include "ompl_pushr/io/ResourceLimits.h"

namespace ompl_pushr::benchmark
{
    /** The paper's eight scenarios as file stem and the paper's name, in the order of its tables (the
        inferred correspondence of docs/original-pushr.md §2.3 / data/scenarios/README.md). */
    inline const std::vector<std::pair<std::string, std::string>> kPaperScenarios = {
        {"ex1", "S2.a"}, {"ex4", "S2.b"}, {"ex2", "S3.a"}, {"ex5", "S3.b"},
        {"ex9", "S3.c"}, {"ex3", "S4.a"}, {"ex6", "S4.b"}, {"ex8", "S4.c"}};

    /** Stores the command line into the variables \e options binds. --help prints the options and exits
        0; a usage error prints one line and the options on stderr and exits 2. */
    inline void parseCommandLine(int argc, char **argv, const boost::program_options::options_description &options,
                                 const std::string &program)
    {
        namespace po = boost::program_options;
        try
        {
            po::variables_map values;
            po::store(po::parse_command_line(argc, argv, options), values);
            if (values.count("help") != 0)
            {
                std::cout << options << "\n";
                std::exit(0);
            }
            po::notify(values);
        }
        catch (const po::error &e)
        {
            std::cerr << program << ": " << e.what() << "\n" << options << "\n";
            std::exit(2);
        }
    }
}  // namespace ompl_pushr::benchmark

#endif
