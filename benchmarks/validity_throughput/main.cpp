/* State checks and Reeds-Shepp motion checks per second for the two collision backends.

   A seeded random layout of 1, 10 and 100 obstacles (0.1 m blocks, larger boxes and discs) in the 4 x 6 m
   workspace; query poses uniform over the workspace, so hits come from obstacles (the MuSHR footprint never
   reaches past the default 0.5 m bounds margin from an in-bounds pose). Each figure is the best of several
   repetitions of thread CPU time, SAT and FCL interleaved, because the machine is shared. Prints a table
   and the SAT / FCL speed ratio; progress goes to stderr.

   Usage: validity_throughput [--seed N] [--queries N] [--motions N] [--repetitions N] [--jobs N]
   With --jobs N > 1, N threads query the same checker at once and the figures are aggregate throughput. */

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <functional>
#include <limits>
#include <optional>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/ReedsSheppStateSpace.h>
#include <ompl/util/Console.h>

#include "StrictOptions.h"
#include "ompl_pushr/io/ResourceLimits.h"
#include "ompl_pushr/state_spaces/PushReedsSheppStateSpace.h"
#include "ompl_pushr/validity/CarSpaceSetup.h"
#include "ompl_pushr/validity/CollisionBackend.h"
#include "ompl_pushr/validity/FootprintValidityChecker.h"

namespace ob = ompl::base;
using namespace ompl_pushr;

namespace
{
    struct Options
    {
        unsigned int seed{1};
        std::size_t queries{200000};
        std::size_t motions{5000};
        unsigned int repetitions{7};
        unsigned int jobs{1};
    };

    Options parseOptions(int argc, char **argv)
    {
        Options options;
        for (int i = 1; i < argc; ++i)
        {
            const std::string flag = argv[i];
            // Whole numbers only: strtoul would read "-1" as the largest unsigned long.
            const std::optional<unsigned> parsed =
                i + 1 < argc ? cli::parseNumber<unsigned>(argv[i + 1]) : std::optional<unsigned>();
            const unsigned long value = parsed.value_or(0);
            if (!parsed || (value == 0 && flag != "--seed") || (flag == "--jobs" && value > limits::kMaxJobs))
            {
                std::fprintf(stderr, "%s needs a whole number from %d to %u\n", flag.c_str(), flag == "--seed" ? 0 : 1,
                             flag == "--jobs" ? limits::kMaxJobs : std::numeric_limits<unsigned>::max());
                std::exit(2);
            }
            ++i;
            if (flag == "--seed")
                options.seed = static_cast<unsigned int>(value);
            else if (flag == "--queries")
                options.queries = value;
            else if (flag == "--motions")
                options.motions = value;
            else if (flag == "--repetitions")
                options.repetitions = static_cast<unsigned int>(value);
            else if (flag == "--jobs")
                options.jobs = cli::usableJobs(static_cast<unsigned int>(value), "validity_throughput");
            else
            {
                std::fprintf(stderr, "unknown option %s (use --seed, --queries, --motions, --repetitions, --jobs)\n",
                             flag.c_str());
                std::exit(2);
            }
        }
        return options;
    }

    /** Obstacles like a PuSHR scene: half 0.1 m blocks, a quarter larger boxes, a quarter discs. */
    Environment makeEnvironment(std::size_t obstacleCount, unsigned int seed)
    {
        std::mt19937 rng(seed * 1000003u + static_cast<unsigned int>(obstacleCount));
        Environment environment;
        std::uniform_real_distribution<double> x(environment.bounds.minX, environment.bounds.maxX);
        std::uniform_real_distribution<double> y(environment.bounds.minY, environment.bounds.maxY);
        std::uniform_real_distribution<double> yaw(-M_PI, M_PI);
        std::uniform_real_distribution<double> half(0.05, 0.3);
        std::uniform_real_distribution<double> radius(0.05, 0.2);
        for (std::size_t i = 0; i < obstacleCount; ++i)
        {
            const std::size_t kind = i % 4;
            if (kind <= 1)
                environment.boxObstacles.push_back({x(rng), y(rng), yaw(rng), 0.05, 0.05});
            else if (kind == 2)
                environment.boxObstacles.push_back({x(rng), y(rng), yaw(rng), half(rng), half(rng)});
            else
                environment.circleObstacles.push_back({x(rng), y(rng), radius(rng)});
        }
        return environment;
    }

    std::vector<Pose2> makePoses(std::size_t count, const WorkspaceBounds &bounds, unsigned int seed)
    {
        std::mt19937 rng(seed + 17u);
        std::uniform_real_distribution<double> x(bounds.minX, bounds.maxX);
        std::uniform_real_distribution<double> y(bounds.minY, bounds.maxY);
        std::uniform_real_distribution<double> yaw(-M_PI, M_PI);
        std::vector<Pose2> poses(count);
        for (Pose2 &pose : poses)
            pose = {x(rng), y(rng), yaw(rng)};
        return poses;
    }

    double threadCpuSeconds()
    {
        timespec now{};
        clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
        return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
    }

    /** Seconds of \e run(thread) on \e jobs threads at once: this thread's CPU time for one job (robust on
        a shared machine), wall-clock time otherwise. */
    double timed(unsigned int jobs, const std::function<void(unsigned int)> &run)
    {
        if (jobs == 1)
        {
            const double start = threadCpuSeconds();
            run(0);
            return threadCpuSeconds() - start;
        }
        const auto start = std::chrono::steady_clock::now();
        {
            std::vector<std::thread> threads;
            for (unsigned int j = 0; j < jobs; ++j)
                threads.emplace_back(run, j);
            for (std::thread &thread : threads)
                thread.join();
        }
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }

    /** One measured quantity: the best time over repetitions. */
    struct Timing
    {
        double best{1e300};
        void add(double seconds) { best = std::min(best, seconds); }
    };

    ob::StateSpacePtr boundedSpace(const WorkspaceBounds &workspace)
    {
        auto space = std::make_shared<PushReedsSheppStateSpace>();
        ob::RealVectorBounds bounds(2);
        bounds.setLow(0, workspace.minX);
        bounds.setHigh(0, workspace.maxX);
        bounds.setLow(1, workspace.minY);
        bounds.setHigh(1, workspace.maxY);
        space->setBounds(bounds);
        return space;
    }

    /** Per backend: the checker and its timings. */
    struct StateBench
    {
        CollisionBackendType type;
        std::shared_ptr<FootprintValidityChecker> checker;
        Timing backend, state, clearance;
        std::size_t hits{0};
    };

    void measureStateChecks(std::size_t obstacleCount, const Options &options, std::vector<double> &ratios)
    {
        const Environment environment = makeEnvironment(obstacleCount, options.seed);
        const std::vector<Pose2> poses = makePoses(options.queries, environment.bounds, options.seed);
        const Footprint footprint = Footprint::mushrCar();
        auto si = std::make_shared<ob::SpaceInformation>(boundedSpace(environment.bounds));
        std::vector<ob::State *> states(poses.size());
        for (std::size_t i = 0; i < poses.size(); ++i)
        {
            states[i] = si->allocState();
            PushReedsSheppStateSpace::setPose(states[i], poses[i]);
        }
        std::vector<StateBench> benches;
        for (CollisionBackendType type : {CollisionBackendType::Sat2D, CollisionBackendType::Fcl})
            benches.push_back(
                {type, std::make_shared<FootprintValidityChecker>(si, environment, footprint, type), {}, {}, {}});

        const std::size_t clearanceQueries = std::min<std::size_t>(poses.size(), 20000);
        std::vector<double> sinks(options.jobs);
        for (unsigned int r = 0; r < options.repetitions; ++r)
        {
            std::fprintf(stderr, "\r%3zu obstacles: repetition %u/%u", obstacleCount, r + 1, options.repetitions);
            for (StateBench &bench : benches)
            {
                const CollisionBackend &backend = *bench.checker->getBackend();
                std::vector<std::size_t> hits(options.jobs);
                bench.backend.add(timed(options.jobs,
                                        [&](unsigned int job)
                                        {
                                            std::size_t count = 0;
                                            for (const Pose2 &pose : poses)
                                                count += backend.collides(footprint, pose);
                                            hits[job] = count;
                                        }));
                bench.hits = hits[0];
                bench.state.add(timed(options.jobs,
                                      [&](unsigned int job)
                                      {
                                          std::size_t count = 0;
                                          for (const ob::State *state : states)
                                              count += !bench.checker->isValid(state);
                                          hits[job] = count;
                                      }));
                if (hits[0] != bench.hits)
                    std::fprintf(stderr, "\nwarning: backend and checker disagree (%zu vs %zu)\n", bench.hits, hits[0]);
                bench.clearance.add(timed(options.jobs,
                                          [&](unsigned int job)
                                          {
                                              double sum = 0.0;
                                              for (std::size_t i = 0; i < clearanceQueries; ++i)
                                                  sum += backend.clearance(footprint, poses[i]);
                                              sinks[job] = sum;
                                          }));
            }
        }
        std::fprintf(stderr, "\n");

        const double checks = static_cast<double>(poses.size()) * options.jobs;
        for (const StateBench &bench : benches)
        {
            const double nsPerCheck = 1e9 * bench.backend.best / checks;
            std::printf("%9zu  %-7s  %7.1f%%  %10.1f  %12.3g  %14.1f  %14.1f\n", obstacleCount,
                        toString(bench.type).c_str(), 100.0 * bench.hits / poses.size(), nsPerCheck, 1e9 / nsPerCheck,
                        1e9 * bench.state.best / checks,
                        1e9 * bench.clearance.best / (static_cast<double>(clearanceQueries) * options.jobs));
        }
        ratios.push_back(benches[1].backend.best / benches[0].backend.best);
        for (ob::State *state : states)
            si->freeState(state);
    }

    /** A motion validator set-up to compare. */
    struct MotionBench
    {
        std::string label;
        ob::SpaceInformationPtr si;
        Timing time;
        double statesPerMotion{0.0};
        std::size_t valid{0};
    };

    MotionBench makeMotionBench(const Environment &environment, CollisionBackendType type, bool stockValidator)
    {
        auto si = std::make_shared<ob::SpaceInformation>(boundedSpace(environment.bounds));
        configureCarSpaceInformation(si, environment, Footprint::mushrCar(), type);
        if (stockValidator)
            si->setMotionValidator(std::make_shared<ob::ReedsSheppMotionValidator>(si));
        si->setup();
        return {toString(type) + (stockValidator ? " + OMPL ReedsSheppMotionValidator" : " + CurveMotionValidator"),
                si,
                {}};
    }

    /** Free-mode Reeds-Shepp motions between valid states up to 1 m apart per axis, as a planner's edges. */
    void measureMotions(const Options &options)
    {
        const Environment environment = makeEnvironment(10, options.seed);
        std::vector<MotionBench> benches;
        benches.push_back(makeMotionBench(environment, CollisionBackendType::Sat2D, false));
        benches.push_back(makeMotionBench(environment, CollisionBackendType::Fcl, false));
        benches.push_back(makeMotionBench(environment, CollisionBackendType::Sat2D, true));
        const ob::SpaceInformationPtr &si = benches.front().si;

        std::mt19937 rng(options.seed + 7u);
        std::uniform_real_distribution<double> x(environment.bounds.minX, environment.bounds.maxX);
        std::uniform_real_distribution<double> y(environment.bounds.minY, environment.bounds.maxY);
        std::uniform_real_distribution<double> offset(-1.0, 1.0);
        std::uniform_real_distribution<double> yaw(-M_PI, M_PI);
        std::vector<std::pair<ob::State *, ob::State *>> motions;
        while (motions.size() < options.motions)
        {
            ob::State *a = si->allocState();
            ob::State *b = si->allocState();
            const Pose2 from{x(rng), y(rng), yaw(rng)};
            PushReedsSheppStateSpace::setPose(a, from);
            PushReedsSheppStateSpace::setPose(b, {from.x + offset(rng), from.y + offset(rng), yaw(rng)});
            if (si->isValid(a) && si->isValid(b))
                motions.emplace_back(a, b);
            else
            {
                si->freeState(a);
                si->freeState(b);
            }
        }

        for (MotionBench &bench : benches)
        {
            double states = 0.0;
            const auto *curve = dynamic_cast<const CurveMotionValidator *>(bench.si->getMotionValidator().get());
            for (const auto &motion : motions)
                states += curve ? curve->checkedStateCount(motion.first, motion.second)
                                : bench.si->getStateSpace()->validSegmentCount(motion.first, motion.second);
            bench.statesPerMotion = states / motions.size();
        }
        const unsigned int repetitions = std::max(1u, options.repetitions / 2);
        for (unsigned int r = 0; r < repetitions; ++r)
        {
            std::fprintf(stderr, "\rmotions: repetition %u/%u", r + 1, repetitions);
            for (MotionBench &bench : benches)
            {
                std::vector<std::size_t> valid(options.jobs);
                bench.time.add(timed(options.jobs,
                                     [&](unsigned int job)
                                     {
                                         std::size_t count = 0;
                                         for (const auto &motion : motions)
                                             count += bench.si->checkMotion(motion.first, motion.second);
                                         valid[job] = count;
                                     }));
                bench.valid = valid[0];
            }
        }
        std::fprintf(stderr, "\n");
        const double n = static_cast<double>(motions.size()) * options.jobs;
        for (const MotionBench &bench : benches)
            std::printf("%-40s  %7.1f%%  %14.1f  %10.2f  %10.3g\n", bench.label.c_str(),
                        100.0 * bench.valid / motions.size(), bench.statesPerMotion, 1e6 * bench.time.best / n,
                        n / bench.time.best);
        for (const auto &motion : motions)
        {
            si->freeState(motion.first);
            si->freeState(motion.second);
        }
    }
}  // namespace

int main(int argc, char **argv)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const Options options = parseOptions(argc, argv);
    std::printf(
        "validity_throughput: MuSHR footprint (0.40 front, 0.10 back, 0.35 wide) in a 4 x 6 m workspace, "
        "FootprintInside policy with 0.5 m margin\nseed %u, %zu poses, best of %u repetitions, %u job(s) (%s)\n\n",
        options.seed, options.queries, options.repetitions, options.jobs,
        options.jobs == 1 ? "thread CPU time" : "wall-clock time, aggregate throughput");

    const std::vector<std::size_t> obstacleCounts{1, 10, 100};
    std::printf("State checks (ns/check: CollisionBackend::collides; ns/ob::State*: FootprintValidityChecker)\n");
    std::printf("%9s  %-7s  %8s  %10s  %12s  %14s  %14s\n", "obstacles", "backend", "hits", "ns/check", "checks/s",
                "ns/ob::State*", "ns/clearance");
    std::vector<double> ratios;
    for (std::size_t count : obstacleCounts)
        measureStateChecks(count, options, ratios);
    std::printf("\nSAT / FCL speed ratio per state check:");
    for (std::size_t i = 0; i < obstacleCounts.size(); ++i)
        std::printf("  %zu obstacles: %.1fx", obstacleCounts[i], ratios[i]);

    std::printf(
        "\n\nReeds-Shepp motions (free mode, 10 obstacles, %zu motions between valid states; "
        "CurveMotionValidator: max gap %.2f m including corner swing)\n",
        options.motions, CurveMotionValidator::kDefaultMaxGap);
    std::printf("%-40s  %8s  %14s  %10s  %10s\n", "checker + motion validator", "valid", "states/motion", "us/motion",
                "motions/s");
    measureMotions(options);
    return 0;
}
