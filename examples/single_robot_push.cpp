/* One MuSHR car pushes one block of a PuSHR scenario to its goal with a stock OMPL pipeline:
   SimpleSetup + PushReedsSheppStateSpace in pushing mode (forward-only Dubins curves, stable-pushing
   radius) + FootprintValidityChecker/CurveMotionValidator + RRT*. The other blocks are box obstacles.

   Usage: single_robot_push [--scenario FILE] [--block K] [--time SECONDS] [--iterations N] [--seed S]
                            [--output FILE.csv]

   Prints the planned path and writes it, sampled every 5 cm along the driven curves, as CSV (x,y,yaw).
   Same seed, same output, as long as the iteration budget (not the time limit) ends the search. */

#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <ompl/base/ScopedState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "ompl_pushr/io/AtomicFileWriter.h"
#include "ompl_pushr/io/ScenarioLoader.h"
#include "ompl_pushr/state_spaces/PushReedsSheppStateSpace.h"
#include "ompl_pushr/validity/CarSpaceSetup.h"
#include "ompl_pushr/validity/Footprint.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using ompl_pushr::Pose2;
using ompl_pushr::PushReedsSheppStateSpace;

namespace
{
    struct Options
    {
        std::string scenario{OMPL_PUSHR_DATA_DIR "/scenarios/ex1.yaml"};
        std::size_t block{0};
        double time{10.0};
        unsigned int iterations{3000};
        unsigned int seed{1};
        std::string output{"single_robot_push.csv"};
    };

    /** Spacing of the CSV samples along the curves, metres. */
    constexpr double kSampleSpacing = 0.05;

    template <typename T>
    T parseNumber(const std::string &flag, const std::string &text)
    {
        std::istringstream in(text);
        T value{};
        if (!(in >> value) || !in.eof())
            throw std::invalid_argument(flag + ": not a number: '" + text + "'");
        return value;
    }

    Options parseOptions(int argc, char **argv)
    {
        Options options;
        for (int i = 1; i < argc; ++i)
        {
            const std::string flag = argv[i];
            if (flag == "--help" || flag == "-h")
            {
                std::cout << "usage: single_robot_push [--scenario FILE] [--block K] [--time SECONDS] "
                             "[--iterations N] [--seed S] [--output FILE.csv]\n";
                std::exit(0);
            }
            if (i + 1 >= argc)
                throw std::invalid_argument(flag + ": missing value");
            const std::string value = argv[++i];
            if (flag == "--scenario")
                options.scenario = value;
            else if (flag == "--block")
                options.block = parseNumber<std::size_t>(flag, value);
            else if (flag == "--time")
                options.time = parseNumber<double>(flag, value);
            else if (flag == "--iterations")
                options.iterations = parseNumber<unsigned int>(flag, value);
            else if (flag == "--seed")
                options.seed = parseNumber<unsigned int>(flag, value);
            else if (flag == "--output")
                options.output = value;
            else
                throw std::invalid_argument("unknown option '" + flag + "'");
        }
        if (!(options.time > 0.0))
            throw std::invalid_argument("--time must be positive");
        if (options.iterations == 0)
            throw std::invalid_argument("--iterations must be positive");
        return options;
    }

    ob::ScopedState<> stateAt(const ob::StateSpacePtr &space, const Pose2 &pose)
    {
        ob::ScopedState<> state(space);
        PushReedsSheppStateSpace::setPose(state.get(), pose);
        return state;
    }

    std::string describe(const Pose2 &pose)
    {
        std::ostringstream out;
        out << std::fixed << std::setprecision(3) << "(" << pose.x << ", " << pose.y << ", " << pose.yaw << ")";
        return out.str();
    }

    int run(const Options &options)
    {
        ompl::RNG::setSeed(options.seed);  // before anything draws a random number
        const ompl_pushr::Scenario scenario = ompl_pushr::loadScenario(options.scenario);
        if (options.block >= scenario.blocks.size())
            throw std::invalid_argument("--block " + std::to_string(options.block) + ": the scenario has " +
                                        std::to_string(scenario.blocks.size()) + " blocks");
        const ompl_pushr::Block &block = scenario.blocks[options.block];

        // The block rides on the bumper: the car's rear axle is the free footprint's front plus half a
        // block behind the block centre (PuSHR's 0.45 m), and the carried block extends the footprint.
        const ompl_pushr::Footprint carrying = ompl_pushr::Footprint::mushrCarrying(block.size);
        const double axleToBlockCentre = ompl_pushr::Footprint::mushrCar().front + 0.5 * block.size;
        const Pose2 carStart = ompl_pushr::offsetAlongHeading(block.start, -axleToBlockCentre);
        const Pose2 carGoal = ompl_pushr::offsetAlongHeading(block.goal, -axleToBlockCentre);

        ompl_pushr::Environment environment = scenario.staticEnvironment();
        for (std::size_t i = 0; i < scenario.blocks.size(); ++i)
            if (i != options.block)
            {
                const ompl_pushr::Block &other = scenario.blocks[i];
                environment.boxObstacles.push_back(
                    {other.start.x, other.start.y, other.start.yaw, 0.5 * other.size, 0.5 * other.size});
            }

        auto space = std::make_shared<PushReedsSheppStateSpace>(PushReedsSheppStateSpace::Parameters{},
                                                                PushReedsSheppStateSpace::Mode::Pushing);
        // The reference point may leave the workspace by the margin the footprint is allowed to.
        ob::RealVectorBounds bounds(2);
        bounds.setLow(0, environment.bounds.minX - environment.boundsMargin);
        bounds.setHigh(0, environment.bounds.maxX + environment.boundsMargin);
        bounds.setLow(1, environment.bounds.minY - environment.boundsMargin);
        bounds.setHigh(1, environment.bounds.maxY + environment.boundsMargin);
        space->setBounds(bounds);

        og::SimpleSetup setup(space);
        const ob::SpaceInformationPtr &si = setup.getSpaceInformation();
        ompl_pushr::configureCarSpaceInformation(si, environment, carrying);
        setup.setStartAndGoalStates(stateAt(space, carStart), stateAt(space, carGoal), 0.02);
        setup.setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si));
        // RRT* warns that it wants symmetric distances; forward-only curves are not, which costs some
        // optimality, never validity: it checks and costs every edge in the direction it is driven.
        auto planner = std::make_shared<og::RRTstar>(si);
        setup.setPlanner(planner);
        setup.setup();

        std::cout << "scenario " << scenario.name << ", block " << options.block << " " << describe(block.start)
                  << " -> " << describe(block.goal) << "; car " << describe(carStart) << " -> " << describe(carGoal)
                  << "; pushing radius " << space->getTurningRadius() << " m, forward only; "
                  << environment.boxObstacles.size() << " box obstacles\n";

        // An iteration budget makes the result a function of the seed; the time limit only guards.
        const ob::PlannerTerminationCondition budget([&planner, &options]
                                                     { return planner->numIterations() >= options.iterations; });
        const ob::PlannerStatus status =
            setup.solve(ob::plannerOrTerminationCondition(budget, ob::timedPlannerTerminationCondition(options.time)));
        if (planner->numIterations() < options.iterations)
            std::cerr << "single_robot_push: time limit reached after " << planner->numIterations()
                      << " iterations; the result depends on the machine's speed\n";
        if (status != ob::PlannerStatus::EXACT_SOLUTION)
        {
            std::cerr << "single_robot_push: no path found (" << status.asString() << ")\n";
            return 2;
        }

        const og::PathGeometric &path = setup.getSolutionPath();
        std::cout << "RRT*: " << planner->numIterations() << " iterations, path of " << path.getStateCount()
                  << " states, " << std::setprecision(4) << path.length() << " m\n";
        for (std::size_t i = 0; i < path.getStateCount(); ++i)
            std::cout << "  " << i << " " << describe(PushReedsSheppStateSpace::poseOf(path.getState(i))) << "\n";

        ompl_pushr::AtomicFileWriter csv(options.output);
        csv.stream() << "x,y,yaw\n" << std::setprecision(std::numeric_limits<double>::max_digits10);
        auto writeRow = [&csv](const ob::State *state)
        {
            const Pose2 pose = PushReedsSheppStateSpace::poseOf(state);
            csv.stream() << pose.x << "," << pose.y << "," << pose.yaw << "\n";
        };
        ob::ScopedState<> sample(space);
        writeRow(path.getState(0));
        for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
        {
            const auto segments = space->curveSegments(path.getState(i), path.getState(i + 1));
            const double length = ompl_pushr::curveLength(segments);
            const auto pieces = static_cast<unsigned int>(std::ceil(length / kSampleSpacing));
            for (unsigned int k = 1; k < pieces; ++k)
            {
                space->stateAlongCurve(path.getState(i), segments, length * k / pieces, sample.get());
                writeRow(sample.get());
            }
            writeRow(path.getState(i + 1));
        }
        csv.commit();
        std::cout << "wrote " << options.output << "\n";
        return 0;
    }
}  // namespace

int main(int argc, char **argv)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    try
    {
        return run(parseOptions(argc, argv));
    }
    catch (const std::exception &error)
    {
        std::cerr << "single_robot_push: " << error.what() << "\n";
        return 1;
    }
}
