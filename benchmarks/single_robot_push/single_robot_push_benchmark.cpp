/* ompl::tools::Benchmark of OMPL's stock planners (through the planner registry) on single-robot problems
   in PushReedsSheppStateSpace, derived from the bundled PuSHR scenarios: every approach of a car to its
   block and every push of a block to its goal that the PuSHR pipeline plans with CL-CBS, the car alone
   with the blocks it does not carry (and the cars that stay put) as box obstacles. Approaches drive freely
   (forward only in the first round, with reverse when backing off in later rounds), pushes forward only
   at the stable-pushing steering limit with the block in the footprint.

   One log per problem in --output; scripts/benchmark_database.sh turns them into a Planner Arena database.
   Besides OMPL's columns every run has "checker verdict BOOLEAN" and "checker violations INTEGER": the
   independent plan checker (validatePlan) on the final path, for exact solutions only. Planners that
   cannot return valid paths on a problem (plannerRefusal(): roadmaps on forward-only cars) are left out
   of it with a message. */
#include <iostream>

#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>

#include "BenchmarkProblems.h"
#include "OmplBenchmarkRunner.h"
#include "PaperBenchmarkSupport.h"
#include "ompl_pushr/multirobot/MultiRobotStateSpace.h"
#include "ompl_pushr/validity/CarSpaceSetup.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using namespace ompl_pushr;
using namespace ompl_pushr::benchmark;

namespace
{
    const char *kProgram = "single_robot_push_benchmark";

    /** The problem's car in PushReedsSheppStateSpace: Mode::Pushing for a push, Mode::Free otherwise. */
    std::shared_ptr<PushReedsSheppStateSpace> carSpace(const BenchmarkProblem &problem)
    {
        const auto mode =
            problem.phase == "push" ? PushReedsSheppStateSpace::Mode::Pushing : PushReedsSheppStateSpace::Mode::Free;
        auto space =
            std::make_shared<PushReedsSheppStateSpace>(carSpaceParameters(problem.problem.robots.front()), mode);
        space->setBounds(axleBoundsOf(problem.problem.environment));
        return space;
    }

    /** The one-robot timed trajectory of a path on the car space, as the plan checker reads it: the path's
        states copied into a one-robot MultiRobotStateSpace with the same car. */
    TrajectoriesOfPath trajectoriesOf(const MultiRobotProblem &problem)
    {
        auto joint = std::make_shared<MultiRobotStateSpace>(problem);
        auto si = std::make_shared<ob::SpaceInformation>(joint);
        return [joint, si](const og::PathGeometric &path)
        {
            og::PathGeometric copy(si);
            ob::ScopedState<> state(si);
            for (std::size_t k = 0; k < path.getStateCount(); ++k)
            {
                joint->setPose(state.get(), 0, PushReedsSheppStateSpace::poseOf(path.getState(k)));
                copy.append(state.get());
            }
            return joint->timedTrajectories(copy);
        };
    }

    std::size_t benchmarkCar(const BenchmarkProblem &problem, const BenchmarkOptions &options, const std::string &log)
    {
        const MultiRobotProblem &solo = problem.problem;
        auto space = carSpace(problem);
        og::SimpleSetup setup(space);
        const ob::SpaceInformationPtr &si = setup.getSpaceInformation();
        configureCarSpaceInformation(si, solo.environment, solo.robots.front().footprint);
        ob::ScopedState<> start(space), goal(space);
        PushReedsSheppStateSpace::setPose(start.get(), solo.starts.front());
        PushReedsSheppStateSpace::setPose(goal.get(), solo.goals.front());
        // The distance is the curve length: within the position tolerance of the goal means the pose is too.
        setup.setStartAndGoalStates(start, goal, solo.goalPositionTolerance);
        setup.setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si));
        setup.setup();
        return benchmarkProblem(setup, problem, trajectoriesOf(solo), options,
                                {{"reverse_allowed BOOLEAN", solo.robots.front().allowReverse ? "1" : "0"},
                                 {"turning_radius REAL", std::to_string(space->getTurningRadius())},
                                 {"box_obstacles INTEGER", std::to_string(solo.environment.boxObstacles.size())}},
                                log);
    }
}  // namespace

int main(int argc, char **argv)
{
    namespace po = boost::program_options;
    BenchmarkOptions options;
    options.output = "single_robot_push_logs";
    options.plannerNames = {"RRT", "RRTConnect", "RRTstar", "PRMstar", "BITstar", "KPIECE1", "SST"};
    std::string scenarioDir = OMPL_PUSHR_SCENARIO_DIR;
    po::options_description description("usage: " + std::string(kProgram) + " [options]");
    addScenarioOption(description, scenarioDir);
    addBenchmarkOptions(description, options);
    parseCommandLine(argc, argv, description, kProgram);
    finishBenchmarkOptions(options, kProgram);
    try
    {
        std::vector<BenchmarkProblem> problems;
        for (const BenchmarkProblem &joint : paperScenarioPhaseProblems(scenarioDir))
            for (BenchmarkProblem &solo : singleRobotProblems(joint))
                problems.push_back(std::move(solo));
        return runProblems(problems, options, kProgram, benchmarkCar);
    }
    catch (const std::exception &e)
    {
        std::cerr << kProgram << ": " << e.what() << "\n";
        return 1;
    }
}
