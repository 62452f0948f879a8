/* hostile_input: runs every hostile command line of the test catalogue (tests/hostile/HostileCases.cpp)
   against pushr, one at a time, and prints a table: case, command, exit code (and the expected ones),
   wall time, peak memory (wait4's ru_maxrss) and, for commands with a time limit, whether they ended
   within limit + max(10 %, 0.5 s).

   With --beyond-caps it also plans CL-CBS problems larger than pushr accepts, in process (each in a
   child process of its own, for its peak memory): set-up and tear-down of 1,000 and 10,000 agents under
   a 1 s limit.

   Usage: hostile_input [--filter REGEX] [--pushr PATH] [--beyond-caps] */
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <regex>
#include <string>

#include <boost/program_options.hpp>

#include "hostile/HostileCases.h"
#include "ompl_pushr/io/ClcbsInstanceFormat.h"
#include "ompl_pushr/io/ResourceLimits.h"
#include "ompl_pushr/multirobot/CLCBSSearch.h"
#include "ompl_pushr/plan/TimeLimit.h"

namespace po = boost::program_options;
using namespace ompl_pushr::hostile;

namespace
{
    std::string expected(const HostileCase &hostileCase)
    {
        std::string text;
        for (const int code : hostileCase.exitCodes)
            text += (text.empty() ? "" : "/") + std::to_string(code);
        return text;
    }

    /** "yes", "NO" or "-" (no limit): the deadline of the resource policy. */
    std::string withinLimit(const HostileCase &hostileCase, const ChildRun &run)
    {
        if (hostileCase.timeLimit <= 0.0)
            return "-";
        const double grace = std::max(ompl_pushr::limits::kTimeLimitGraceFraction * hostileCase.timeLimit,
                                      ompl_pushr::limits::kTimeLimitGraceSeconds);
        return run.wallSeconds <= hostileCase.timeLimit + grace ? "yes" : "NO";
    }

    /** CL-CBS with the original's car on a map with one obstacle, \e agents in rows 6 m apart driving
        up: the set-up (per-robot models, start and goal checks, grouping) and tear-down of a problem
        beyond pushr's cap, timed from construction to destruction with a 1 s limit. */
    void planManyAgents(std::size_t agents)
    {
        using namespace ompl_pushr;
        MultiRobotProblem problem;
        problem.environment.bounds = {0.0, 0.0, 600.0, 3000.0};
        problem.environment.boundsPolicy = BoundsPolicy::ReferencePointOnly;
        problem.environment.circleObstacles.push_back({150.0, 150.0, ClcbsOriginalCar::kObstacleRadius});
        problem.speed = ClcbsOriginalCar::kStepLength / ClcbsOriginalCar::kStepDuration;
        problem.stepDuration = ClcbsOriginalCar::kStepDuration;
        for (std::size_t i = 0; i < agents; ++i)
        {
            const double x = 3.0 + static_cast<double>(i % 100) * 6.0;
            const double y = 3.0 + static_cast<double>(i / 100) * 6.0;
            problem.starts.push_back({x, y, 0.0});
            problem.goals.push_back({x, 3000.0 - y, 0.0});
        }
        problem.robots.assign(agents, ClcbsOriginalCar::robotModel());
        const auto started = std::chrono::steady_clock::now();
        PlanningStatus status;
        {
            CLCBSSearch search(problem, CLCBSParameters::originalBenchmark());
            status = search.solve(timeLimitCondition(1.0)).status;
        }
        std::printf("| CLCBSSearch, %zu agents, 1 s limit | %s | %.2f |", agents, toString(status),
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
        std::fflush(stdout);
    }

    /** Runs \e work in a child process and appends its peak memory to the table row. */
    void inChild(const std::function<void()> &work)
    {
        std::cout.flush();
        std::fflush(stdout);  // or the child would print the parent's buffer again
        const pid_t child = ::fork();
        if (child == 0)
        {
            work();
            std::_Exit(0);
        }
        int status = 0;
        struct rusage usage
        {
        };
        ::wait4(child, &status, 0, &usage);
        std::printf(" %.0f |\n", static_cast<double>(usage.ru_maxrss) / 1024.0);
    }
}  // namespace

int main(int argc, char **argv)
{
    std::string filter = ".*";
    CaseEnvironment environment{OMPL_PUSHR_PUSHR_EXECUTABLE, OMPL_PUSHR_SOURCE_DIR "/data/scenarios"};
    po::options_description options("usage: hostile_input [--filter REGEX] [--pushr PATH]");
    options.add_options()("help,h", "show this help")("filter", po::value(&filter), "run the cases whose name matches")(
        "pushr", po::value(&environment.pushr), "the pushr executable")(
        "beyond-caps", "also time CL-CBS set-up and tear-down beyond pushr's agent cap, in process");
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
    }
    catch (const po::error &e)
    {
        std::cerr << "hostile_input: " << e.what() << "\n";
        return 2;
    }
    const std::regex selected(filter);
    bool beyondCaps = false;
    {
        po::variables_map values;
        po::store(po::parse_command_line(argc, argv, options), values);
        beyondCaps = values.count("beyond-caps") != 0;
    }

    const fs::path root = fs::temp_directory_path() / ("ompl_pushr_hostile_input_" + std::to_string(::getpid()));
    std::cout << "| case | command | exit (expected) | wall s | peak MB | within limit |\n|---|---|---|---|---|---|\n";
    std::size_t mismatches = 0;
    for (const HostileCase &hostileCase : hostileCases())
    {
        if (!std::regex_search(hostileCase.name, selected))
            continue;
        const fs::path dir = root / "case";
        fs::remove_all(root);
        fs::create_directories(dir);
        if (!hostileCase.prepare(dir))
        {
            std::cout << "| " << hostileCase.name << " | `" << commandLine(hostileCase) << "` | skipped | | | |\n";
            continue;
        }
        std::cerr << "hostile_input: " << hostileCase.name << "\n";
        const ChildRun run = runCase(hostileCase, dir, root, environment);
        const bool right = std::find(hostileCase.exitCodes.begin(), hostileCase.exitCodes.end(), run.exitCode) !=
                           hostileCase.exitCodes.end();
        mismatches += right && !run.timedOut ? 0 : 1;
        char figures[96];
        std::snprintf(figures, sizeof figures, "%.2f | %.0f", run.wallSeconds, run.peakKilobytes / 1024.0);
        std::cout << "| " << hostileCase.name << " | `" << commandLine(hostileCase) << "` | "
                  << (run.timedOut ? std::string("HANG") : std::to_string(run.exitCode)) << (right ? "" : " (!)")
                  << " (" << expected(hostileCase) << ") | " << figures << " | " << withinLimit(hostileCase, run)
                  << " |\n"
                  << std::flush;
        std::error_code error;
        fs::permissions(dir, fs::perms::owner_all, fs::perm_options::add, error);
    }
    fs::remove_all(root);
    if (beyondCaps)
    {
        std::printf("\n| library call | status | wall s | peak MB |\n|---|---|---|---|\n");
        for (const std::size_t agents : {std::size_t(1000), std::size_t(10000)})
            inChild([agents] { planManyAgents(agents); });
    }
    std::cerr << "hostile_input: " << mismatches << " case(s) with an unexpected exit code\n";
    return mismatches == 0 ? 0 : 1;
}
