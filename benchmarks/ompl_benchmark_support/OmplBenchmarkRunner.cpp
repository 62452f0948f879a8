#include "OmplBenchmarkRunner.h"

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <thread>

#include <ompl/config.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>
#include <ompl/util/RandomNumbers.h>

#include "PaperBenchmarkSupport.h"
#include "StrictOptions.h"
#include "ompl_pushr/io/AtomicFileWriter.h"
#include "ompl_pushr/io/ScenarioLoader.h"
#include "ompl_pushr/multirobot/MultiRobotPlanner.h"
#include "ompl_pushr/multirobot/PlannerRegistry.h"
#include "ompl_pushr/plan/PlanValidator.h"

namespace fs = std::filesystem;
namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace po = boost::program_options;
namespace ot = ompl::tools;

namespace ompl_pushr::benchmark
{
    namespace
    {
        using Clock = std::chrono::steady_clock;

        /** Exit codes of an experiment's child process. */
        constexpr int kChildNoPlanner = 3;
        constexpr int kChildFailed = 4;

        double secondsSince(Clock::time_point start)
        {
            return std::chrono::duration<double>(Clock::now() - start).count();
        }

        /** The planner of \e spec on \e si: the problem's search profile for ours, then the spec's values. */
        ob::PlannerPtr allocate(const PlannerSpec &spec, const ob::SpaceInformationPtr &si,
                                const CLCBSParameters &search)
        {
            ob::PlannerPtr planner = allocatePlanner(spec.name, si);
            if (auto *multiRobot = dynamic_cast<MultiRobotPlanner *>(planner.get()))
                multiRobot->setParameters(search);
            for (const auto &[key, value] : spec.parameters)
                if (!planner->params().setParam(key, value))
                    throw ompl::Exception(spec.label + ": " + spec.name + " rejects " + key + "=" + value);
            planner->setName(spec.label);
            return planner;
        }

        /** Adds the plan checker's verdict on the run's final path to its properties. */
        void addCheckerVerdict(const og::SimpleSetup &setup, const MultiRobotProblem &problem,
                               const TrajectoriesOfPath &trajectories, bool verbose, const ob::Planner &planner,
                               ot::Benchmark::RunProperties &run)
        {
            const ob::ProblemDefinitionPtr &pdef = setup.getProblemDefinition();
            if (!pdef->hasExactSolution())
                return;
            const auto *path = pdef->getSolutionPath()->as<og::PathGeometric>();
            const PlanValidationReport report = validatePlan(problem, trajectories(*path));
            run["checker verdict BOOLEAN"] = report.valid ? "1" : "0";
            run["checker violations INTEGER"] = std::to_string(report.violationCount);
            if (verbose && !report.valid)
                std::cerr << planner.getName() << ": the plan checker rejects the final path: "
                          << (report.violations.empty() ? "?" : report.violations.front()) << "\n";
        }

        /** \e log with Debian's empty version line ("OMPL version ": OMPL_VERSION is "" there) completed from
            the version numbers, which ompl_benchmark_statistics would otherwise read as version "version". */
        std::string withOmplVersion(std::string log)
        {
            const std::string emptyVersion = "OMPL version \n";
            if (log.compare(0, emptyVersion.size(), emptyVersion) == 0)
                log.replace(0, emptyVersion.size(),
                            "OMPL version " + std::to_string(OMPL_MAJOR_VERSION) + "." +
                                std::to_string(OMPL_MINOR_VERSION) + "." + std::to_string(OMPL_PATCH_VERSION) + "\n");
            return log;
        }

        /** Runs experiment \e index in this (child) process and returns its exit code. */
        int runChild(const Experiment &experiment, std::size_t index, const BenchmarkOptions &options,
                     const std::string &logPath)
        {
            ompl::RNG::setSeed(options.seed + static_cast<std::uint32_t>(index));
            try
            {
                return experiment.run(logPath) > 0 ? 0 : kChildNoPlanner;
            }
            catch (const std::exception &e)
            {
                std::cerr << experiment.name << ": " << e.what() << "\n";
                return kChildFailed;
            }
        }

        struct Child
        {
            std::size_t index;
            Clock::time_point started;
            bool killed{false};
        };
    }  // namespace

    PlannerSpec parsePlannerSpec(const std::string &text)
    {
        PlannerSpec spec;
        std::size_t colon = text.find(':');
        spec.name = canonicalPlannerName(text.substr(0, colon));
        if (spec.name.empty())
        {
            std::string known;
            for (const std::string &name : plannerNames())
                known += " " + name;
            throw std::invalid_argument("--planners " + text + ": no such planner; the registry has" + known);
        }
        spec.label = spec.name;
        std::string suffix;
        while (colon != std::string::npos)
        {
            const std::size_t next = text.find(':', colon + 1);
            const std::string assignment = text.substr(colon + 1, next == std::string::npos ? next : next - colon - 1);
            const std::size_t equals = assignment.find('=');
            if (equals == std::string::npos || equals == 0 || equals + 1 == assignment.size())
                throw std::invalid_argument("--planners " + text + ": '" + assignment + "' is not key=value");
            spec.parameters[assignment.substr(0, equals)] = assignment.substr(equals + 1);
            suffix += (suffix.empty() ? "" : ",") + assignment;
            colon = next;
        }
        if (!suffix.empty())
            spec.label += "[" + suffix + "]";
        return spec;
    }

    void addBenchmarkOptions(po::options_description &description, BenchmarkOptions &options)
    {
        std::string planners;
        for (const std::string &name : options.plannerNames)
            planners += (planners.empty() ? "" : " ") + name;
        description.add_options()("help,h", "show this help")(
            "runs", cli::number(&options.runs, cli::Range<unsigned>::between(1, 100000)),
            "runs per planner and problem")(
            "time-limit", cli::number(&options.timeLimit, cli::Range<double>::aboveUpTo(0.0, 86400.0)),
            "seconds per run")("memory-limit",
                               cli::number(&options.memoryLimitMb, cli::Range<double>::aboveUpTo(0.0, 1e6)),
                               "MB per run (ompl::tools::Benchmark's limit)")(
            "seed", cli::number(&options.seed, cli::Range<std::uint32_t>::atLeast(0)),
            "problem k (0-based) seeds OMPL's random numbers with seed + k")(
            "jobs", cli::number(&options.jobs, cli::Range<unsigned>::between(1, limits::kMaxJobs)),
            "problems benchmarked in parallel (one process each)")(
            "output", po::value(&options.output)->default_value(options.output),
            "folder for the logs, one per problem")(
            "planners", po::value(&options.plannerNames)->multitoken()->default_value(options.plannerNames, planners),
            "registry names, each optionally with :key=value parameters")(
            "filter", po::value(&options.filter)->default_value(options.filter),
            "regular expression searched in the problem names")(
            "no-simplify", po::bool_switch()->notifier([&options](bool off) { options.simplify = !off; }),
            "do not simplify solutions (no simplified-solution columns)")(
            "verbose", po::bool_switch(&options.verbose), "OMPL's log messages and Benchmark's progress bars")(
            "list", po::bool_switch(&options.list), "print the names of the problems and exit");
    }

    void finishBenchmarkOptions(BenchmarkOptions &options, const std::string &program)
    {
        try
        {
            std::regex(options.filter);
            options.planners.clear();
            for (const std::string &name : options.plannerNames)
                options.planners.push_back(parsePlannerSpec(name));
            if (options.planners.empty())
                throw std::invalid_argument("--planners: no planner given");
        }
        catch (const std::exception &e)
        {
            std::cerr << program << ": " << e.what() << "\n";
            std::exit(2);
        }
        options.jobs = cli::usableJobs(options.jobs, program);
        ompl::msg::setLogLevel(options.verbose ? ompl::msg::LOG_INFO : ompl::msg::LOG_ERROR);
    }

    int runExperiments(const std::vector<Experiment> &experiments, const BenchmarkOptions &options,
                       const std::string &program)
    {
        if (options.list)
        {
            for (const Experiment &experiment : experiments)
                std::cout << experiment.name << "\n";
            return 0;
        }
        fs::create_directories(options.output);
        const double budget =
            options.planners.size() * options.runs * 1.5 * options.timeLimit + 60.0;  // s per experiment
        std::map<pid_t, Child> running;
        std::size_t next = 0, finished = 0, failed = 0, empty = 0;
        const Clock::time_point started = Clock::now();
        std::cerr << program << ": " << experiments.size() << " problems x " << options.planners.size()
                  << " planners x " << options.runs << " runs, " << options.timeLimit << " s each, " << options.jobs
                  << " at a time; logs in " << options.output << "\n";
        std::cout.flush();
        while (finished < experiments.size())
        {
            while (running.size() < options.jobs && next < experiments.size())
            {
                const std::string log = (fs::path(options.output) / (experiments[next].name + ".log")).string();
                const pid_t pid = ::fork();
                if (pid < 0)
                    throw std::runtime_error(program + ": fork failed");
                if (pid == 0)
                    ::_exit(runChild(experiments[next], next, options, log));
                running[pid] = {next++, Clock::now()};
            }
            int status = 0;
            const pid_t pid = ::waitpid(-1, &status, WNOHANG);
            if (pid <= 0)
            {
                for (auto &[childPid, child] : running)
                    if (!child.killed && secondsSince(child.started) > budget)
                    {
                        ::kill(childPid, SIGKILL);
                        child.killed = true;
                    }
                std::this_thread::sleep_for(std::chrono::milliseconds(20));
                continue;
            }
            const Child child = running.at(pid);
            running.erase(pid);
            const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
            std::string outcome = "log written";
            if (code == kChildNoPlanner)
            {
                outcome = "no planner applies, no log";
                ++empty;
            }
            else if (code != 0)
            {
                outcome = child.killed
                              ? "killed after " + std::to_string(static_cast<int>(budget)) + " s"
                              : (WIFSIGNALED(status) ? "crashed (signal " + std::to_string(WTERMSIG(status)) + ")"
                                                     : "failed (exit " + std::to_string(code) + ")");
                ++failed;
            }
            char elapsed[64];
            std::snprintf(elapsed, sizeof elapsed, "%.1f s", secondsSince(child.started));
            std::cerr << program << ": [" << ++finished << "/" << experiments.size() << "] "
                      << experiments[child.index].name << ": " << outcome << " (" << elapsed << ")\n";
        }
        std::fprintf(stderr, "%s: %zu logs, %zu problems without an applicable planner, %zu failed, %.1f s\n",
                     program.c_str(), experiments.size() - failed - empty, empty, failed, secondsSince(started));
        return failed == 0 ? 0 : 1;
    }

    int runProblems(const std::vector<BenchmarkProblem> &problems, const BenchmarkOptions &options,
                    const std::string &program,
                    const std::function<std::size_t(const BenchmarkProblem &, const BenchmarkOptions &,
                                                    const std::string &)> &benchmarkOne)
    {
        const std::regex filter(options.filter);
        std::vector<Experiment> experiments;
        for (const BenchmarkProblem &problem : problems)
            if (std::regex_search(problem.name, filter))
                experiments.push_back({problem.name, [&problem, &options, &benchmarkOne](const std::string &log)
                                       { return benchmarkOne(problem, options, log); }});
        if (experiments.empty())
        {
            std::cerr << program << ": no problem matches --filter " << options.filter << "\n";
            return 2;
        }
        return runExperiments(experiments, options, program);
    }

    void addScenarioOption(po::options_description &description, std::string &folder)
    {
        description.add_options()("scenarios", po::value(&folder)->default_value(folder),
                                  "folder of the PuSHR scenario files (the eight of the paper are read)");
    }

    std::vector<BenchmarkProblem> paperScenarioPhaseProblems(const std::string &folder)
    {
        std::vector<BenchmarkProblem> problems;
        for (const auto &[file, paperName] : kPaperScenarios)
            for (BenchmarkProblem &problem : scenarioPhaseProblems(loadScenario(folder + "/" + file + ".yaml")))
                problems.push_back(std::move(problem));
        return problems;
    }

    std::size_t benchmarkProblem(og::SimpleSetup &setup, const BenchmarkProblem &problem,
                                 const TrajectoriesOfPath &trajectories, const BenchmarkOptions &options,
                                 std::map<std::string, std::string> parameters, const std::string &logPath)
    {
        const std::string &experiment = problem.name;
        parameters["phase TEXT"] = problem.phase;
        parameters["source TEXT"] = fs::path(problem.source).filename().string();
        ot::Benchmark benchmark(setup, experiment);
        std::size_t planners = 0;
        for (const PlannerSpec &spec : options.planners)
        {
            const ob::PlannerPtr planner = allocate(spec, setup.getSpaceInformation(), problem.search);
            if (const std::string refusal = plannerRefusal(*planner, setup.getGoal().get()); !refusal.empty())
            {
                std::cerr << experiment << ": leaving out " << spec.label << ": " << refusal << "\n";
                continue;
            }
            benchmark.addPlanner(planner);
            ++planners;
        }
        if (planners == 0)
            return 0;
        for (const auto &[key, value] : parameters)
        {
            const std::size_t space = key.rfind(' ');
            benchmark.addExperimentParameter(key.substr(0, space), key.substr(space + 1), value);
        }
        benchmark.setPostRunEvent(
            [&](const ob::PlannerPtr &planner, ot::Benchmark::RunProperties &run)
            { addCheckerVerdict(setup, problem.problem, trajectories, options.verbose, *planner, run); });
        ot::Benchmark::Request request(options.timeLimit, options.memoryLimitMb, options.runs, 0.05, options.verbose,
                                       false, options.simplify);
        benchmark.benchmark(request);
        std::ostringstream text;
        if (!benchmark.saveResultsToStream(text))
            throw ompl::Exception(experiment + ": ompl::tools::Benchmark recorded nothing");
        AtomicFileWriter log(logPath);
        log.stream() << withOmplVersion(text.str());
        log.commit();
        return planners;
    }
}  // namespace ompl_pushr::benchmark
