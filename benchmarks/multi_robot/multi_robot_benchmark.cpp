/* ompl::tools::Benchmark of multi-robot planners on joint-space problems (MultiRobotSetup): the approach and
   push phases of the bundled PuSHR scenarios (every CL-CBS segment of the plan PushrPlanner makes, all robots
   of the team, idle ones staying put) and a subset of the CL-CBS benchmark instances
   (benchmarks/data/clcbs). Planners come from the registry: CLCBS with and without batching, Prioritized
   and stock OMPL planners as centralised baselines (those plannerRefusal() refuses on a problem are left
   out of it with a message).

   One log per problem in --output; scripts/benchmark_database.sh turns them into a Planner Arena database.
   Our planners add planner-data columns (makespan, flowtime, cost, conflicts, high- and low-level
   expansions, infeasible: an ABORT with infeasible = 1 is a search that ended without a plan before its
   time limit, a TIMEOUT is one that ran out of time; makespan and friends are absent, NULL in the
   database, when unsolved). Every run of every planner gets "checker verdict BOOLEAN" and
   "checker violations INTEGER": the independent plan checker (validatePlan) on the final path, for exact
   solutions only. */
#include <iostream>

#include "BenchmarkProblems.h"
#include "OmplBenchmarkRunner.h"
#include "PaperBenchmarkSupport.h"
#include "ompl_pushr/multirobot/MultiRobotSetup.h"
#include "ompl_pushr/multirobot/MultiRobotStateSpace.h"

namespace og = ompl::geometric;
using namespace ompl_pushr;
using namespace ompl_pushr::benchmark;

namespace
{
    const char *kProgram = "multi_robot_benchmark";

    std::size_t benchmarkTeam(const BenchmarkProblem &problem, const BenchmarkOptions &options, const std::string &log)
    {
        MultiRobotSetup setup(problem.problem);
        // SimpleSetup::setup() without a planner would allocate CLCBS; the benchmark sets up its own.
        setup.getSpaceInformation()->setup();
        auto space = std::static_pointer_cast<MultiRobotStateSpace>(setup.getStateSpace());
        std::size_t moving = 0;
        for (std::size_t i = 0; i < problem.problem.robotCount(); ++i)
            moving += robotMoves(problem.problem, i) ? 1 : 0;
        return benchmarkProblem(
            setup, problem, [space](const og::PathGeometric &path) { return space->timedTrajectories(path); }, options,
            {{"robots INTEGER", std::to_string(problem.problem.robotCount())},
             {"moving_robots INTEGER", std::to_string(moving)},
             {"forward_only BOOLEAN", space->hasSymmetricDistance() ? "0" : "1"}},
            log);
    }
}  // namespace

int main(int argc, char **argv)
{
    namespace po = boost::program_options;
    BenchmarkOptions options;
    options.output = "multi_robot_logs";
    options.plannerNames = {"CLCBS:batch_size=0", "CLCBS:batch_size=2", "Prioritized", "RRTConnect", "RRT", "KPIECE1"};
    std::string scenarioDir = OMPL_PUSHR_SCENARIO_DIR;
    std::string instanceDir = OMPL_PUSHR_CLCBS_DIR;
    std::string instanceFilter = R"(map50by50/agents(5|10)/.*_ex0\.yaml$)";
    bool noScenarios = false;
    po::options_description description("usage: " + std::string(kProgram) + " [options]");
    addScenarioOption(description, scenarioDir);
    description.add_options()("no-scenarios", po::bool_switch(&noScenarios), "leave out the scenarios' problems")(
        "instances", po::value(&instanceDir)->default_value(instanceDir), "folder of CL-CBS benchmark instances")(
        "instance-filter", po::value(&instanceFilter)->default_value(instanceFilter),
        "regular expression searched in the instances' paths below --instances; empty string: none");
    addBenchmarkOptions(description, options);
    parseCommandLine(argc, argv, description, kProgram);
    finishBenchmarkOptions(options, kProgram);
    try
    {
        std::vector<BenchmarkProblem> problems;
        if (!noScenarios)
            problems = paperScenarioPhaseProblems(scenarioDir);
        if (!instanceFilter.empty())
            for (BenchmarkProblem &instance : clcbsInstanceProblems(instanceDir, instanceFilter))
                problems.push_back(std::move(instance));
        return runProblems(problems, options, kProgram, benchmarkTeam);
    }
    catch (const std::exception &e)
    {
        std::cerr << kProgram << ": " << e.what() << "\n";
        return 1;
    }
}
