// plan_check: how long the independent plan check takes on CL-CBS solutions, and what it costs in memory.
// For each car count it writes a seeded empty 500 x 500 m CL-CBS instance (EmptyInstance.h), solves it with
// CLCBSSearch as `pushr clcbs` does, and re-checks the solution with validatePlan() (best and median of
// --repeat runs), each size in a child process of its own so that peak memory is that size's; the re-check
// runs in a grandchild, so its extra memory is its peak minus the resident set it started with. Then it
// times `pushr clcbs` end to end on the same instance (search, re-check, output and tear-down).
//   build/bin/plan_check                              # 10, 100 and 1000 cars
//   build/bin/plan_check --agents 1000 --repeat 5
//   build/bin/plan_check --tiled --goal-radius 20   # 10-car tiles solved apart, re-checked as one plan
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <boost/program_options.hpp>
#include <ompl/util/Console.h>

#include "EmptyInstance.h"
#include "ompl_pushr/io/ClcbsInstanceFormat.h"
#include "ompl_pushr/multirobot/CLCBSSearch.h"
#include "ompl_pushr/plan/PlanValidator.h"

namespace po = boost::program_options;
using Clock = std::chrono::steady_clock;

namespace
{
    struct Settings
    {
        std::vector<unsigned> agents{10, 100, 1000};
        unsigned size{500};
        unsigned seed{1};
        double goalRadius{0.0};
        bool tiled{false};
        double timeLimit{120.0};
        unsigned repeat{3};
        std::string pushr;
        std::string folder;
    };

    double seconds(Clock::time_point since)
    {
        return std::chrono::duration<double>(Clock::now() - since).count();
    }

    /** Resident set size now, kB (from /proc/self/statm). */
    long residentKb()
    {
        std::ifstream statm("/proc/self/statm");
        long pages = 0, resident = 0;
        statm >> pages >> resident;
        return resident * (sysconf(_SC_PAGESIZE) / 1024);
    }

    /** Runs \e body in a child process; returns its exit status and peak memory (kB). */
    template <typename Body>
    std::pair<int, long> inChild(Body &&body)
    {
        std::cout.flush();
        const pid_t pid = fork();
        if (pid == 0)
        {
            const int code = body();
            std::cout.flush();
            std::_Exit(code);
        }
        int status = 0;
        rusage usage{};
        wait4(pid, &status, 0, &usage);
        return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, usage.ru_maxrss};
    }

    /** In the grandchild: re-checks \e repeat times, prints best and median seconds and the violations. */
    int recheck(const ompl_pushr::ClcbsInstance &instance, const ompl_pushr::MultiRobotSolution &solution,
                unsigned repeat)
    {
        std::vector<double> times;
        ompl_pushr::PlanValidationReport report;
        for (unsigned k = 0; k < std::max(1u, repeat); ++k)
        {
            const Clock::time_point started = Clock::now();
            report = ompl_pushr::validatePlan(instance.problem, solution.trajectories);
            times.push_back(seconds(started));
        }
        std::sort(times.begin(), times.end());
        std::printf("%10.3f %10.3f %10zu", times.front(), times[times.size() / 2], report.violationCount);
        return report.valid ? 0 : 5;
    }

    /** The map as a grid of independent tiles of ten cars each, every tile solved on its own and shifted
        into place: one instance and one solution of all the cars, for when the joint search is too slow. */
    ompl_pushr::MultiRobotSolution tiledSolution(const Settings &settings, unsigned agents, const std::string &path,
                                                 ompl_pushr::ClcbsInstance &whole)
    {
        const auto perSide = static_cast<unsigned>(std::ceil(std::sqrt(std::ceil(agents / 10.0))));
        const double tile = static_cast<double>(settings.size) / perSide;
        const double gap = 3.0;
        whole = ompl_pushr::readClcbsInstance(path);  // for the map; its cars are replaced
        whole.problem.robots.clear();
        whole.problem.starts.clear();
        whole.problem.goals.clear();
        ompl_pushr::MultiRobotSolution solution;
        solution.status = ompl_pushr::PlanningStatus::Solved;
        for (unsigned k = 0; k * 10 < agents; ++k)
        {
            const std::string tilePath = path + ".tile";
            ompl_pushr::benchmark::writeEmptyClcbsInstance(tilePath, std::min(10u, agents - 10 * k),
                                                           static_cast<unsigned>(tile - 2.0 * gap), settings.seed + k,
                                                           settings.goalRadius);
            const ompl_pushr::ClcbsInstance part = ompl_pushr::readClcbsInstance(tilePath);
            ompl_pushr::MultiRobotSolution partSolution =
                ompl_pushr::CLCBSSearch(part.problem, part.parameters).solve(settings.timeLimit);
            if (!partSolution.solved())
                return partSolution;
            const double dx = (k % perSide) * tile + gap, dy = (k / perSide) * tile + gap;
            for (std::size_t i = 0; i < part.problem.robotCount(); ++i)
            {
                whole.problem.robots.push_back(part.problem.robots[i]);
                whole.problem.starts.push_back(
                    {part.problem.starts[i].x + dx, part.problem.starts[i].y + dy, part.problem.starts[i].yaw});
                whole.problem.goals.push_back(
                    {part.problem.goals[i].x + dx, part.problem.goals[i].y + dy, part.problem.goals[i].yaw});
                for (ompl_pushr::TrajectoryPoint &point : partSolution.trajectories[i])
                {
                    point.pose.x += dx;
                    point.pose.y += dy;
                }
                solution.trajectories.push_back(std::move(partSolution.trajectories[i]));
            }
        }
        return solution;
    }

    /** One car count, in its own process: instance, search, re-check. */
    int measure(const Settings &settings, unsigned agents, const std::string &path)
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
        ompl_pushr::ClcbsInstance instance = ompl_pushr::readClcbsInstance(path);
        const Clock::time_point started = Clock::now();
        const ompl_pushr::MultiRobotSolution solution =
            settings.tiled ? tiledSolution(settings, agents, path, instance)
                           : ompl_pushr::CLCBSSearch(instance.problem, instance.parameters).solve(settings.timeLimit);
        const double search = seconds(started);
        std::printf("%7u %10.3f %10s", agents, search, ompl_pushr::toString(solution.status));
        if (!solution.solved())
        {
            std::printf("\n");
            return 3;
        }
        const long before = residentKb();
        const auto [code, peak] = inChild([&] { return recheck(instance, solution, settings.repeat); });
        std::printf(" %14ld", std::max(0L, peak - before));
        return code;
    }

    /** Wall-clock seconds of `pushr clcbs PATH` and its peak memory. */
    void endToEnd(const Settings &settings, const std::string &path)
    {
        const std::string command = "'" + settings.pushr + "' clcbs '" + path + "' --json --time-limit " +
                                    std::to_string(settings.timeLimit) + " > /dev/null 2>&1";
        const Clock::time_point started = Clock::now();
        const auto [code, peak] = inChild([&] { return WEXITSTATUS(std::system(command.c_str())); });
        std::printf(" %12.3f %6d %12ld\n", seconds(started), code, peak);
    }

    Settings parse(int argc, char **argv)
    {
        Settings settings;
        std::string agents;
        po::options_description options(
            "usage: plan_check [--agents 10,100,1000] [--size 500] [--seed 1] "
            "[--goal-radius R] [--time-limit 120] [--repeat 3] [--pushr PATH]");
        options.add_options()("help,h", "show this help")("agents", po::value<std::string>(&agents),
                                                          "comma-separated car counts")(
            "size", po::value<unsigned>(&settings.size)->default_value(500), "side of the map, metres")(
            "seed", po::value<unsigned>(&settings.seed)->default_value(1), "instance seed")(
            "goal-radius", po::value<double>(&settings.goalRadius)->default_value(0.0),
            "goals within this many metres of the starts (0: anywhere)")(
            "tiled", po::bool_switch(&settings.tiled),
            "solve the map as independent 10-car tiles (3 m apart) and re-check their union as one plan")(
            "time-limit", po::value<double>(&settings.timeLimit)->default_value(120.0), "search seconds")(
            "repeat", po::value<unsigned>(&settings.repeat)->default_value(3), "re-checks per instance")(
            "pushr", po::value<std::string>(&settings.pushr)->default_value(OMPL_PUSHR_PUSHR_EXECUTABLE),
            "the pushr binary to time end to end");
        po::variables_map values;
        po::store(po::parse_command_line(argc, argv, options), values);
        po::notify(values);
        if (values.count("help") != 0)
        {
            std::cout << options << "\n";
            std::exit(0);
        }
        if (!agents.empty())
        {
            settings.agents.clear();
            std::stringstream list(agents);
            for (std::string item; std::getline(list, item, ',');)
                settings.agents.push_back(static_cast<unsigned>(std::stoul(item)));
        }
        return settings;
    }
}  // namespace

int main(int argc, char **argv)
{
    Settings settings;
    try
    {
        settings = parse(argc, argv);
    }
    catch (const std::exception &e)
    {
        std::cerr << "plan_check: " << e.what() << "\n";
        return 2;
    }
    const std::filesystem::path folder =
        std::filesystem::temp_directory_path() / ("ompl_pushr_plan_check_" + std::to_string(getpid()));
    std::filesystem::create_directories(folder);
    std::printf(
        "Re-check of CL-CBS solutions on empty %u x %u m maps (seed %u): validatePlan(), best and median of "
        "%u; `pushr clcbs` end to end\n\n",
        settings.size, settings.size, settings.seed, settings.repeat);
    std::printf("%7s %10s %10s %10s %10s %10s %14s %12s %12s %6s %12s\n", "cars", "search_s", "status", "check_s",
                "median_s", "violations", "check_mem_kB", "peak_mem_kB", "pushr_s", "exit", "pushr_mem_kB");
    int worst = 0;
    for (const unsigned agents : settings.agents)
    {
        const std::string path = (folder / ("empty_" + std::to_string(agents) + ".yaml")).string();
        ompl_pushr::benchmark::writeEmptyClcbsInstance(path, agents, settings.size, settings.seed, settings.goalRadius);
        const auto [code, peak] = inChild([&] { return measure(settings, agents, path); });
        std::printf(" %12ld", peak);
        worst = std::max(worst, code);
        if (settings.tiled)
            std::printf("\n");
        else
            endToEnd(settings, path);
    }
    std::filesystem::remove_all(folder);
    return worst;
}
