#include "ompl_pushr/pipeline/MonteCarloTrials.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <system_error>
#include <thread>
#include <tuple>

#include <ompl/util/Console.h>

namespace ompl_pushr
{
    namespace
    {
        std::uint64_t splitMix64(std::uint64_t value)
        {
            value += 0x9E3779B97F4A7C15ull;
            value = (value ^ (value >> 30)) * 0xBF58476D1CE4E5B9ull;
            value = (value ^ (value >> 27)) * 0x94D049BB133111EBull;
            return value ^ (value >> 31);
        }

        /** Trials aggregated per chunk of a study: bounded memory, and the figures folded in trial order. */
        constexpr std::size_t kTrialsPerChunk = 4096;

        /** Mean and sample standard deviation of values added one at a time (Welford): 0 for one value,
            NaN for none. */
        class RunningMoments
        {
        public:
            void add(double value)
            {
                ++count_;
                const double delta = value - mean_;
                mean_ += delta / static_cast<double>(count_);
                squares_ += delta * (value - mean_);
            }

            std::pair<double, double> meanAndStd() const
            {
                if (count_ == 0)
                    return {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
                return {mean_, count_ == 1 ? 0.0 : std::sqrt(squares_ / static_cast<double>(count_ - 1))};
            }

        private:
            std::size_t count_{0};
            double mean_{0.0};
            double squares_{0.0};
        };

        /** The paper's figures of a study, from the trials in index order. */
        class TrialStatistics
        {
        public:
            void add(const TrialMetrics &metrics)
            {
                ++summary_.trials;
                summary_.collisions += metrics.collision ? 1 : 0;
                summary_.timeouts += metrics.timeout ? 1 : 0;
                for (double error : metrics.blockErrors)
                    summary_.worstBlockError = std::max(summary_.worstBlockError, error);
                if (!metrics.success)
                    return;
                ++summary_.successes;
                makespans_.add(metrics.makespan);
                // With one robot the minimum distance is undefined (infinite); it stays out of the mean.
                if (std::isfinite(metrics.minDistance))
                    minDistances_.add(metrics.minDistance);
            }

            MonteCarloSummary summary() const
            {
                MonteCarloSummary summary = summary_;
                summary.successRate =
                    summary.trials == 0 ? 0.0
                                        : static_cast<double>(summary.successes) / static_cast<double>(summary.trials);
                std::tie(summary.makespanMean, summary.makespanStd) = makespans_.meanAndStd();
                std::tie(summary.minDistanceMean, summary.minDistanceStd) = minDistances_.meanAndStd();
                return summary;
            }

        private:
            MonteCarloSummary summary_;
            RunningMoments makespans_;
            RunningMoments minDistances_;
        };

        /** Runs \e work on up to \e jobs threads (the calling thread if none can be started) and waits. */
        void runOnThreads(unsigned jobs, const std::function<void()> &work)
        {
            std::vector<std::thread> workers;
            for (unsigned j = 0; j < jobs && jobs > 1; ++j)
            {
                try
                {
                    workers.emplace_back(work);
                }
                catch (const std::system_error &e)
                {
                    if (workers.empty())
                        OMPL_WARN("runTrials: cannot start worker threads (%s); running the trials in this one",
                                  e.what());
                    else
                        OMPL_WARN("runTrials: started %zu of %u worker threads (%s); going on with those",
                                  workers.size(), jobs, e.what());
                    break;
                }
            }
            if (workers.empty())
                work();
            for (std::thread &worker : workers)
                worker.join();
        }

        /** The environment the MPCs keep to: the scenario's static world with the plan's bounds policy. */
    }  // namespace

    std::uint64_t trialSeed(std::uint64_t seed, std::size_t index)
    {
        return splitMix64(splitMix64(seed) ^ static_cast<std::uint64_t>(index));
    }

    MonteCarloSummary summarizeTrials(std::vector<MonteCarloTrial> results)
    {
        TrialStatistics statistics;
        for (const MonteCarloTrial &trial : results)
            statistics.add(trial.metrics);
        MonteCarloSummary summary = statistics.summary();
        summary.results = std::move(results);
        return summary;
    }

    MonteCarloSummary runTrials(const Plan &plan, const Scenario &scenario, const MonteCarloOptions &options)
    {
        const auto started = std::chrono::steady_clock::now();
        if (!plan.solved())
            throw std::invalid_argument("runTrials: the plan is not solved (" + plan.message + ")");
        if (plan.trajectories.size() != scenario.robotCount())
            throw std::invalid_argument("runTrials: the plan has " + std::to_string(plan.trajectories.size()) +
                                        " robots, the scenario " + std::to_string(scenario.robotCount()));

        // The world is the scenario's: its arena, its obstacles and its physics (the plan was made for the
        // same scenario, so for the same physics).
        const Environment environment = scenario.staticEnvironment();
        TrialOptions trialOptions = options.trial;
        trialOptions.physics = scenario.physics;
        const TrialRunner runner(plan.trajectories, scenario.blocks, environment, trialOptions);
        // The traced trial gets its own runner so that the others do not pay for recording.
        std::unique_ptr<TrialRunner> tracingRunner;
        if (options.traceTrial >= 0 && static_cast<std::size_t>(options.traceTrial) < options.trials)
        {
            TrialOptions tracing = trialOptions;
            tracing.recordTrace = true;
            tracingRunner = std::make_unique<TrialRunner>(plan.trajectories, scenario.blocks, environment, tracing);
        }
        const std::vector<Pose2> planStarts = runner.planStarts();

        unsigned jobs = options.jobs == 0 ? std::max(1u, std::thread::hardware_concurrency()) : options.jobs;
        jobs = static_cast<unsigned>(std::min<std::size_t>(jobs, std::max<std::size_t>(1, options.trials)));
        TrialStatistics statistics;
        std::vector<MonteCarloTrial> kept;
        std::optional<MonteCarloTrial> traced;
        std::size_t finished = 0;
        std::mutex progressMutex;
        std::exception_ptr failure;
        for (std::size_t first = 0; first < options.trials && !failure; first += kTrialsPerChunk)
        {
            const std::size_t count = std::min(kTrialsPerChunk, options.trials - first);
            std::vector<MonteCarloTrial> chunk(count);
            std::atomic<std::size_t> next{0};
            auto work = [&]
            {
                for (std::size_t c = next++; c < count; c = next++)
                {
                    const std::size_t k = first + c;
                    try
                    {
                        MonteCarloTrial &trial = chunk[c];
                        trial.index = k;
                        trial.seed = trialSeed(options.seed, k);
                        trial.starts = perturbStarts(planStarts, options.perturbRadius, options.perturbYaw, trial.seed);
                        const TrialRunner &use =
                            tracingRunner && static_cast<long>(k) == options.traceTrial ? *tracingRunner : runner;
                        trial.metrics = use.run(trial.starts, trial.seed);
                    }
                    catch (...)
                    {
                        std::lock_guard<std::mutex> lock(progressMutex);
                        if (!failure)
                            failure = std::current_exception();
                        next = count;  // stop the other workers too
                        return;
                    }
                    std::lock_guard<std::mutex> lock(progressMutex);
                    ++finished;
                    if (options.progress)
                        options.progress(finished, options.trials);
                }
            };
            runOnThreads(std::min<unsigned>(jobs, static_cast<unsigned>(count)), work);
            if (failure)
                break;
            for (MonteCarloTrial &trial : chunk)
            {
                statistics.add(trial.metrics);
                if (static_cast<long>(trial.index) == options.traceTrial)
                    traced = trial;
                if (options.keepResults)
                    kept.push_back(std::move(trial));
            }
        }
        if (failure)
            std::rethrow_exception(failure);

        MonteCarloSummary summary = statistics.summary();
        summary.results = std::move(kept);
        summary.traced = std::move(traced);
        summary.runtime = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        return summary;
    }
}  // namespace ompl_pushr
