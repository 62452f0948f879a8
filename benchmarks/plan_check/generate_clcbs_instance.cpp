// clcbs_empty_instance: writes a seeded, obstacle-free CL-CBS benchmark instance (see EmptyInstance.h), e.g.
// the 1000-car 500 x 500 m map plan_check re-checks:
//   build/bin/clcbs_empty_instance --agents 1000 --size 500 --seed 1 -o empty_1000.yaml
#include <iostream>
#include <stdexcept>

#include <boost/program_options.hpp>

#include "EmptyInstance.h"

namespace po = boost::program_options;

int main(int argc, char **argv)
{
    po::options_description options(
        "usage: clcbs_empty_instance --agents N [--size S] [--seed K] [--goal-radius R] -o FILE");
    options.add_options()("help,h", "show this help")("agents", po::value<unsigned>()->required(), "number of cars")(
        "size", po::value<unsigned>()->default_value(500), "side of the square map, metres")(
        "seed", po::value<unsigned>()->default_value(1), "random seed")(
        "goal-radius", po::value<double>()->default_value(0.0),
        "goals within this many metres of the starts (0: anywhere)")("output,o", po::value<std::string>()->required(),
                                                                     "instance file to write");
    try
    {
        po::variables_map values;
        po::store(po::parse_command_line(argc, argv, options), values);
        if (values.count("help") != 0)
        {
            std::cout << options << "\n";
            return 0;
        }
        po::notify(values);
        ompl_pushr::benchmark::writeEmptyClcbsInstance(
            values["output"].as<std::string>(), values["agents"].as<unsigned>(), values["size"].as<unsigned>(),
            values["seed"].as<unsigned>(), values["goal-radius"].as<double>());
        return 0;
    }
    catch (const po::error &e)
    {
        std::cerr << "clcbs_empty_instance: " << e.what() << "\n" << options << "\n";
        return 2;
    }
    catch (const std::exception &e)
    {
        std::cerr << "clcbs_empty_instance: error: " << e.what() << "\n";
        return 1;
    }
}
