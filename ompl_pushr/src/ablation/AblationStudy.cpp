#include "ompl_pushr/ablation/AblationStudy.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <mutex>
#include <set>
#include <stdexcept>
#include <system_error>
#include <thread>

#include "ompl_pushr/assignment/AssignmentRanking.h"
#include "ompl_pushr/pipeline/PushrPlanner.h"
#include "ompl_pushr/sim/TrialRunner.h"

namespace ompl_pushr
{
    namespace
    {
        /** FNV-1a of a name, so that seeds follow names rather than positions in a list. */
        std::uint64_t nameHash(const std::string &name)
        {
            std::uint64_t hash = 1469598103934665603ull;
            for (unsigned char c : name)
                hash = (hash ^ c) * 1099511628211ull;
            return hash;
        }

        /** Runs \e work(i) for i in [0, count) on up to \e jobs threads. */
        void parallelFor(std::size_t count, unsigned jobs, const std::function<void(std::size_t)> &work)
        {
            std::atomic<std::size_t> next{0};
            const auto worker = [&]
            {
                for (std::size_t i = next++; i < count; i = next++)
                    work(i);
            };
            std::vector<std::thread> threads;
            const unsigned wanted = static_cast<unsigned>(std::min<std::size_t>(jobs, count));
            for (unsigned t = 1; t < wanted; ++t)
            {
                try
                {
                    threads.emplace_back(worker);
                }
                catch (const std::system_error &)
                {
                    break;  // fewer threads; the calling thread works too
                }
            }
            worker();
            for (std::thread &thread : threads)
                thread.join();
        }

        AblationTrial runOne(const PreparedAlgorithm &prepared, const std::vector<Pose2> &starts,
                             const AblationOptions &options, AblationTrial trial)
        {
            if (!prepared.runner)
            {
                trial.crashed = true;
                trial.message = "not prepared: " + prepared.failure;
                return trial;
            }
            try
            {
                const std::vector<Pose2> perturbed =
                    perturbStarts(starts, options.perturbRadius, 0.0,
                                  ablationPerturbationSeed(options.seed, trial.scenario, trial.trial));
                const TrialMetrics metrics = prepared.runner->run(perturbed, trial.seed);
                // The study's rule: a trial that runs out of its time budget fails, even with every block
                // delivered (a car was still driving its plan when the time was up).
                trial.success = metrics.success && !metrics.timeout;
                trial.collision = metrics.collision;
                trial.timeout = metrics.timeout;
                trial.makespan = metrics.makespan;
                trial.minDistance = metrics.minDistance;
                for (double error : metrics.blockErrors)
                    trial.worstBlockError = std::max(trial.worstBlockError, error);
                if (metrics.failingContact)
                    trial.message = std::string(toString(metrics.failingContact->kind)) + " contact";
                else if (metrics.timeout)
                    trial.message = "time limit";
                else if (!metrics.success)
                    trial.message = "blocks not delivered; the robots came to rest";
            }
            catch (const std::exception &e)
            {
                trial.crashed = true;
                trial.message = std::string("crashed: ") + e.what();
            }
            catch (...)
            {
                trial.crashed = true;
                trial.message = "crashed";
            }
            return trial;
        }
    }  // namespace

    std::uint64_t ablationPerturbationSeed(std::uint64_t seed, const std::string &scenario, std::size_t trial)
    {
        return trialSeed(trialSeed(seed, nameHash(scenario)), trial);
    }

    std::uint64_t ablationTrialSeed(std::uint64_t seed, const std::string &scenario, const std::string &algorithm,
                                    std::size_t trial)
    {
        return trialSeed(ablationPerturbationSeed(seed, scenario, trial), nameHash(algorithm));
    }

    AblationRun runAblation(const std::vector<Scenario> &scenarios, const std::vector<AblationAlgorithmPtr> &algorithms,
                            const AblationOptions &options)
    {
        const auto started = std::chrono::steady_clock::now();
        if (options.shardCount == 0 || options.shardIndex >= options.shardCount)
            throw std::invalid_argument("runAblation: shard " + std::to_string(options.shardIndex + 1) + "/" +
                                        std::to_string(options.shardCount) + " does not exist");
        std::set<std::string> names;
        for (const Scenario &scenario : scenarios)
            if (!names.insert(scenario.name).second)
                throw std::invalid_argument("runAblation: two scenarios are called '" + scenario.name + "'");
        names.clear();
        for (const AblationAlgorithmPtr &algorithm : algorithms)
            if (!algorithm || !names.insert(algorithm->name()).second)
                throw std::invalid_argument("runAblation: null or duplicate algorithm");
        const unsigned jobs = options.jobs == 0 ? std::max(1u, std::thread::hardware_concurrency()) : options.jobs;
        const std::size_t perScenario = algorithms.size() * options.trials;
        const std::size_t units = scenarios.size() * perScenario;
        std::vector<std::size_t> mine;
        for (std::size_t u = options.shardIndex; u < units; u += options.shardCount)
            mine.push_back(u);

        // Preparations (assignment, planning), one scenario per worker so that plans are shared in it.
        std::vector<std::vector<PreparedAlgorithm>> prepared(scenarios.size(),
                                                             std::vector<PreparedAlgorithm>(algorithms.size()));
        std::vector<std::vector<char>> needed(scenarios.size(), std::vector<char>(algorithms.size(), 0));
        for (std::size_t u : mine)
            needed[u / perScenario][(u % perScenario) / options.trials] = 1;
        std::mutex logMutex;
        const auto log = [&](const std::string &line)
        {
            if (!options.log)
                return;
            std::lock_guard<std::mutex> lock(logMutex);
            options.log(line);
        };
        parallelFor(scenarios.size(), jobs,
                    [&](std::size_t s)
                    {
                        for (std::size_t a = 0; a < algorithms.size(); ++a)
                        {
                            if (!needed[s][a])
                                continue;
                            const auto begin = std::chrono::steady_clock::now();
                            prepared[s][a] = algorithms[a]->prepare(scenarios[s], options.context);
                            const double seconds =
                                std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
                            log("prepared " + algorithms[a]->name() + " on " + scenarios[s].name + " in " +
                                std::to_string(seconds).substr(0, 5) + " s" +
                                (prepared[s][a].runner ? "" : " (failed: " + prepared[s][a].failure + ")"));
                        }
                    });

        std::vector<std::vector<Pose2>> starts(scenarios.size());
        for (std::size_t s = 0; s < scenarios.size(); ++s)
            for (const Robot &robot : scenarios[s].robots)
                starts[s].push_back(robot.start);

        AblationRun run;
        run.trials.resize(mine.size());
        std::atomic<std::size_t> finished{0};
        const std::size_t step = std::max<std::size_t>(1, mine.size() / 20);
        parallelFor(mine.size(), jobs,
                    [&](std::size_t m)
                    {
                        const std::size_t u = mine[m];
                        const std::size_t s = u / perScenario;
                        const std::size_t a = (u % perScenario) / options.trials;
                        AblationTrial trial;
                        trial.scenario = scenarios[s].name;
                        trial.algorithm = algorithms[a]->name();
                        trial.trial = u % options.trials;
                        trial.seed = ablationTrialSeed(options.seed, trial.scenario, trial.algorithm, trial.trial);
                        run.trials[m] = runOne(prepared[s][a], starts[s], options, std::move(trial));
                        const std::size_t done = ++finished;
                        if (done % step == 0 || done == mine.size())
                            log("trial " + std::to_string(done) + "/" + std::to_string(mine.size()));
                    });

        for (std::size_t s = 0; s < scenarios.size(); ++s)
            for (std::size_t a = 0; a < algorithms.size(); ++a)
                if (needed[s][a])
                    run.prepared[{scenarios[s].name, algorithms[a]->name()}] = std::move(prepared[s][a]);
        run.runtime = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        return run;
    }

    std::vector<AblationCell> summarizeAblation(const std::vector<AblationTrial> &trials,
                                                const std::vector<std::string> &scenarios,
                                                const std::vector<std::string> &algorithms)
    {
        std::map<std::pair<std::string, std::string>, std::vector<const AblationTrial *>> byCell;
        for (const AblationTrial &trial : trials)
            byCell[{trial.scenario, trial.algorithm}].push_back(&trial);
        std::vector<AblationCell> cells;
        for (const std::string &scenario : scenarios)
            for (const std::string &algorithm : algorithms)
            {
                AblationCell cell{scenario, algorithm, {}, 0};
                std::vector<const AblationTrial *> &list = byCell[{scenario, algorithm}];
                std::sort(list.begin(), list.end(),
                          [](const AblationTrial *a, const AblationTrial *b) { return a->trial < b->trial; });
                std::vector<MonteCarloTrial> results;
                for (const AblationTrial *trial : list)
                {
                    MonteCarloTrial result;
                    result.index = trial->trial;
                    result.seed = trial->seed;
                    result.metrics.success = trial->success;
                    result.metrics.collision = trial->collision;
                    result.metrics.timeout = trial->timeout;
                    result.metrics.makespan = trial->makespan;
                    result.metrics.minDistance = trial->minDistance;
                    result.metrics.blockErrors = {trial->worstBlockError};
                    cell.crashes += trial->crashed ? 1 : 0;
                    results.push_back(std::move(result));
                }
                cell.summary = summarizeTrials(std::move(results));
                cell.summary.results.clear();
                cells.push_back(std::move(cell));
            }
        return cells;
    }

    std::vector<AssignmentMakespan> assignmentMakespans(const Scenario &scenario, const PushrPlannerParameters &planner,
                                                        unsigned jobs)
    {
        const std::vector<RankedAssignment> ranking = rankAssignments(scenario, planner.assignment);
        std::vector<AssignmentMakespan> points(ranking.size());
        PushrPlannerParameters parameters = planner;
        parameters.useGivenAssignment = true;
        parallelFor(ranking.size(), jobs == 0 ? std::max(1u, std::thread::hardware_concurrency()) : jobs,
                    [&](std::size_t k)
                    {
                        Scenario given = scenario;
                        given.givenAssignment = ranking[k].blocksOfRobot;
                        const Plan plan = PushrPlanner(parameters).plan(given);
                        points[k] = {
                            k, ranking[k].cost,
                            plan.solved() && plan.valid ? plan.makespan : std::numeric_limits<double>::quiet_NaN(),
                            ranking[k].blocksOfRobot};
                    });
        return points;
    }
}  // namespace ompl_pushr
