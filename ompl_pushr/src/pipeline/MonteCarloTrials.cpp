#include "ompl_pushr/pipeline/MonteCarloTrials.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <tuple>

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

        /** Mean and sample standard deviation (0 for one value, NaN for none). */
        std::pair<double, double> meanAndStd(const std::vector<double> &values)
        {
            if (values.empty())
                return {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
            double sum = 0.0;
            for (double v : values)
                sum += v;
            const double mean = sum / static_cast<double>(values.size());
            if (values.size() == 1)
                return {mean, 0.0};
            double squares = 0.0;
            for (double v : values)
                squares += (v - mean) * (v - mean);
            return {mean, std::sqrt(squares / static_cast<double>(values.size() - 1))};
        }

        /** The environment the MPCs keep to: the scenario's static world with the plan's bounds policy. */
    }  // namespace

    std::uint64_t trialSeed(std::uint64_t seed, std::size_t index)
    {
        return splitMix64(splitMix64(seed) ^ static_cast<std::uint64_t>(index));
    }

    MonteCarloSummary summarizeTrials(std::vector<MonteCarloTrial> results)
    {
        MonteCarloSummary summary;
        summary.trials = results.size();
        std::vector<double> makespans;
        std::vector<double> minDistances;
        for (const MonteCarloTrial &trial : results)
        {
            const TrialMetrics &metrics = trial.metrics;
            summary.collisions += metrics.collision ? 1 : 0;
            summary.timeouts += metrics.timeout ? 1 : 0;
            for (double error : metrics.blockErrors)
                summary.worstBlockError = std::max(summary.worstBlockError, error);
            if (!metrics.success)
                continue;
            ++summary.successes;
            makespans.push_back(metrics.makespan);
            // With one robot the minimum distance is undefined (infinite); it stays out of the mean.
            if (std::isfinite(metrics.minDistance))
                minDistances.push_back(metrics.minDistance);
        }
        summary.successRate =
            summary.trials == 0 ? 0.0 : static_cast<double>(summary.successes) / static_cast<double>(summary.trials);
        std::tie(summary.makespanMean, summary.makespanStd) = meanAndStd(makespans);
        std::tie(summary.minDistanceMean, summary.minDistanceStd) = meanAndStd(minDistances);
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

        std::vector<MonteCarloTrial> results(options.trials);
        std::atomic<std::size_t> next{0};
        std::size_t finished = 0;
        std::mutex progressMutex;
        std::exception_ptr failure;
        auto work = [&]
        {
            for (std::size_t k = next++; k < options.trials; k = next++)
            {
                try
                {
                    MonteCarloTrial &trial = results[k];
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
                    next = options.trials;  // stop the other workers too
                    return;
                }
                std::lock_guard<std::mutex> lock(progressMutex);
                ++finished;
                if (options.progress)
                    options.progress(finished, options.trials);
            }
        };

        unsigned jobs = options.jobs == 0 ? std::max(1u, std::thread::hardware_concurrency()) : options.jobs;
        jobs = static_cast<unsigned>(std::min<std::size_t>(jobs, std::max<std::size_t>(1, options.trials)));
        if (jobs <= 1)
            work();
        else
        {
            std::vector<std::thread> workers;
            for (unsigned j = 0; j < jobs; ++j)
                workers.emplace_back(work);
            for (std::thread &worker : workers)
                worker.join();
        }
        if (failure)
            std::rethrow_exception(failure);

        MonteCarloSummary summary = summarizeTrials(std::move(results));
        summary.runtime = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        return summary;
    }
}  // namespace ompl_pushr
