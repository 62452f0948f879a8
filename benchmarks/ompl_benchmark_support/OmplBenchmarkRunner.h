#ifndef OMPL_PUSHR_BENCHMARKS_OMPL_BENCHMARK_SUPPORT_OMPL_BENCHMARK_RUNNER_H
#define OMPL_PUSHR_BENCHMARKS_OMPL_BENCHMARK_SUPPORT_OMPL_BENCHMARK_RUNNER_H

// What benchmarks/single_robot_push and benchmarks/multi_robot share: the command line (runs, time limit,
// seed, --jobs, planners by registry name), one ompl::tools::Benchmark per problem in its own child process,
// and the plan checker's verdict as an extra column of every run.
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include <boost/program_options.hpp>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/tools/benchmark/Benchmark.h>

#include "BenchmarkProblems.h"
#include "ompl_pushr/multirobot/CLCBSParameters.h"
#include "ompl_pushr/multirobot/MultiRobotProblem.h"

namespace ompl_pushr::benchmark
{
    /** A planner of the registry with declared-parameter values: "RRTConnect", "CLCBS:batch_size=0",
        "RRTstar:range=0.5:goal_bias=0.1". */
    struct PlannerSpec
    {
        std::string name;  ///< the registry's spelling
        std::map<std::string, std::string> parameters;
        /** The planner's name in the log: the name, then "[key=value,...]" if parameters are set. */
        std::string label;
    };

    /** Parses one planner spec; throws std::invalid_argument naming it for an unknown planner or a
        malformed parameter. */
    PlannerSpec parsePlannerSpec(const std::string &text);

    /** The options every OMPL benchmark program of ours takes. */
    struct BenchmarkOptions
    {
        unsigned runs{20};
        double timeLimit{10.0};        ///< s per run
        double memoryLimitMb{4096.0};  ///< per run, ompl::tools::Benchmark's limit
        std::uint32_t seed{1};         ///< experiment k (0-based) seeds OMPL's generator with seed + k
        unsigned jobs{1};              ///< experiments (problems) in parallel, one child process each
        std::string output;            ///< folder of the logs, one per problem
        std::vector<std::string> plannerNames;
        std::vector<PlannerSpec> planners;
        std::string filter;  ///< regular expression searched in the problem names
        bool simplify{true};
        bool verbose{false};
        bool list{false};  ///< print the problem names (after --filter) and run nothing
    };

    /** Declares --runs, --time-limit, --memory-limit, --seed, --jobs, --output, --planners, --filter,
        --no-simplify, --verbose and --list, with \e options' values as defaults. */
    void addBenchmarkOptions(boost::program_options::options_description &description, BenchmarkOptions &options);

    /** Checks and completes the options after parsing (planner specs, --jobs); a usage error prints one line
        naming \e program and exits 2. */
    void finishBenchmarkOptions(BenchmarkOptions &options, const std::string &program);

    /** One benchmark problem as a function that runs ompl::tools::Benchmark on it and writes the log to
        the given path. It returns the number of planners it benchmarked (0: none applies; no log). */
    struct Experiment
    {
        std::string name;
        std::function<std::size_t(const std::string &logPath)> run;
    };

    /** Runs every experiment in a child process of its own (--jobs at a time): OMPL's generator is seeded
        with seed + index before anything else, so the outcome does not depend on --jobs or on the other
        experiments, and a planner that crashes or hangs takes only its experiment down (a child still
        running at planners x runs x 1.5 x time limit + 60 s is killed). Progress goes to stderr. With --list it
        prints the experiments' names instead. Returns
        the program's exit code: 0 when every experiment wrote its log or had no applicable planner, 1
        otherwise. */
    int runExperiments(const std::vector<Experiment> &experiments, const BenchmarkOptions &options,
                       const std::string &program);

    /** Runs \e benchmarkOne (which writes the log of one problem to the path it is given and returns the number of
        planners it benchmarked) on every problem whose name --filter matches, with runExperiments(). Returns its
        exit code, or 2 with a message when no problem matches. */
    int runProblems(const std::vector<BenchmarkProblem> &problems, const BenchmarkOptions &options,
                    const std::string &program,
                    const std::function<std::size_t(const BenchmarkProblem &, const BenchmarkOptions &,
                                                    const std::string &)> &benchmarkOne);

    /** The plan checker's view of a solution path: the robots' timed trajectories on \e problem. */
    using TrajectoriesOfPath = std::function<std::vector<Trajectory>(const ompl::geometric::PathGeometric &)>;

    /** ompl::tools::Benchmark on \e setup (whose problem is \e problem) for \e options' planners, written to
        \e logPath. CLCBS and Prioritized get the problem's search parameters before their spec's parameters; a
        planner that plannerRefusal() refuses here is left out with a message on stderr. Every run gets
        "checker verdict BOOLEAN" (the final path passes validatePlan() on the problem) and
        "checker violations INTEGER" when it ended with an exact solution, and nothing otherwise. The problem's
        phase and source, and \e parameters ("name TYPE" -> value), become experiment parameters. Returns the
        number of planners benchmarked. */
    std::size_t benchmarkProblem(ompl::geometric::SimpleSetup &setup, const BenchmarkProblem &problem,
                                 const TrajectoriesOfPath &trajectories, const BenchmarkOptions &options,
                                 std::map<std::string, std::string> parameters, const std::string &logPath);

    /** Declares --scenarios (the folder of the paper's eight scenario files) with \e folder's value as default. */
    void addScenarioOption(boost::program_options::options_description &description, std::string &folder);

    /** scenarioPhaseProblems() of the paper's eight scenarios in \e folder, in the paper's table order. */
    std::vector<BenchmarkProblem> paperScenarioPhaseProblems(const std::string &folder);
}  // namespace ompl_pushr::benchmark

#endif
