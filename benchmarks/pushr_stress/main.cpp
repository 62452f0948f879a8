/* pushr_stress: PuSHR on many scenarios, the tool to improve the system with (issue 10). Every scenario of
   a set (a folder of scenario files, or generated in-process by ScenarioGenerator) is planned once with
   PushrPlanner and its plan run in --trials simulated trials, each with every robot's start perturbed
   uniformly within --perturb metres (the paper's Sec. V-A, honest physics: as runTrials() / pushr
   simulate). Every trial ends in success or in one failure cause:
     plan-timeout, plan-infeasible, plan-invalid, plan-error   (the scenario's plan; every trial fails)
     collision-<kind>                                          (car-car, car-wall, car-obstacle, block-block)
     block-off-goal                                            (a block ended farther than 0.1 m from its goal)
     sim-timeout                                               (the simulated time ran out first)
     trial-error, load-error                                   (an exception: recorded, never fatal)
   Prints the success rate, the causes with counts and an example each, planning-time percentiles and
   makespans, by setting (robots, blocks, scale, obstacles); writes one CSV row per trial and a summary
   CSV. Progress on stderr. Not a test: it asserts nothing and exits 0 when it ran (1 on a bad input, 2 on
   a bad command line).

   Usage: pushr_stress (--scenarios DIR | --seed S --count N [generator options]) [--trials T] [--jobs J]
                       [--trials-csv FILE] [--summary-csv FILE] ... (--help lists all) */

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>
#include <thread>

#include <ompl/util/Console.h>

#include "GeneratorOptions.h"
#include "StrictOptions.h"
#include "ompl_pushr/io/AtomicFileWriter.h"
#include "ompl_pushr/io/CsvField.h"
#include "ompl_pushr/io/InputError.h"
#include "ompl_pushr/io/OutputTarget.h"
#include "ompl_pushr/io/ResourceLimits.h"
#include "ompl_pushr/io/ScenarioLoader.h"
#include "ompl_pushr/pipeline/MonteCarloTrials.h"
#include "ompl_pushr/pipeline/PushrPlanner.h"
#include "ompl_pushr/plan/TimeLimit.h"
#include "ompl_pushr/scenario/ScenarioGenerator.h"

using namespace ompl_pushr;
namespace fs = std::filesystem;
namespace po = boost::program_options;

namespace
{
    struct Options
    {
        std::optional<std::string> scenarioDir;
        std::uint64_t seed{1};
        std::size_t first{0};
        std::size_t count{0};
        ScenarioGeneratorSettings generator;
        std::string scale{"mixed"};
        std::string format{"mixed"};
        std::size_t trials{10};
        std::uint64_t trialSeed{1};
        double perturbRadius{0.05};
        unsigned jobs{1};
        double planTimeLimit{60.0};
        double simSlack{30.0};
        std::optional<std::string> trialsCsv;
        std::optional<std::string> summaryCsv;
    };

    Options parse(int argc, char **argv)
    {
        Options o;
        po::options_description description(
            "usage: pushr_stress (--scenarios DIR | --seed S --count N [generator options]) [--trials T] [--jobs J]\n"
            "                    [--perturb R] [--plan-time-limit S] [--sim-slack S] [--trials-csv FILE]\n"
            "                    [--summary-csv FILE]\n\n"
            "Plans and simulates every scenario of a set; reports success, failure causes, planning-time\n"
            "percentiles and makespans by setting. Options");
        std::string scenarios;
        std::string trialsCsv;
        std::string summaryCsv;
        description.add_options()("help,h", "show this help")("scenarios", po::value(&scenarios),
                                                              "folder of scenario files (*.yaml, in name order)")(
            "seed", cli::number(&o.seed, cli::Range<std::uint64_t>::atLeast(0)), "generate: seed of the set")(
            "first", cli::number(&o.first, cli::Range<std::size_t>::between(0, 1000000)),
            "generate: index of the first scenario (to run a set in parts)")(
            "count", cli::number(&o.count, cli::Range<std::size_t>::between(0, 100000)),
            "generate: number of scenarios (0 with --scenarios)")(
            "trials", cli::number(&o.trials, cli::Range<std::size_t>::between(1, limits::kMaxTrials)),
            "simulated trials per scenario")("trial-seed",
                                             cli::number(&o.trialSeed, cli::Range<std::uint64_t>::atLeast(0)),
                                             "base seed of the start perturbations")(
            "perturb", cli::number(&o.perturbRadius, cli::Range<double>::between(0.0, 1.0)),
            "start perturbation radius, metres")(
            "jobs", cli::number(&o.jobs, cli::Range<unsigned>::between(1, limits::kMaxJobs)),
            "scenarios planned and simulated in parallel")(
            "plan-time-limit", cli::number(&o.planTimeLimit, cli::Range<double>::seconds(limits::kUnlimitedTime)),
            "wall-clock seconds of planning per scenario")(
            "sim-slack", cli::number(&o.simSlack, cli::Range<double>::between(0.0, 3600.0)),
            "simulated seconds a trial may run beyond the plan's end")("trials-csv", po::value(&trialsCsv),
                                                                       "write one row per trial")(
            "summary-csv", po::value(&summaryCsv), "write one row per setting (robots, blocks, scale, obstacles)");
        po::options_description generator("Generator options (with --seed/--count; see pushr generate --help)");
        cli::addGeneratorOptions(generator.add_options(), o.generator, o.scale, o.format);
        description.add(generator);
        try
        {
            po::variables_map values;
            po::store(po::parse_command_line(argc, argv, description), values);
            if (values.count("help") != 0)
            {
                std::cout << description << "\n" << ScenarioGenerator::rules();
                std::exit(0);
            }
            po::notify(values);
            if (values.count("scenarios") != 0)
                o.scenarioDir = scenarios;
            if (o.scenarioDir.has_value() == (o.count > 0))
                throw po::error("give either --scenarios DIR or --count N (with --seed and generator options)");
            cli::applyGeneratorChoices(o.generator, o.scale, o.format);
            if (const std::string problem = o.generator.problem(); !problem.empty())
                throw po::error(problem);
            std::vector<OutputTarget> outputs;
            if (values.count("trials-csv") != 0)
                outputs.push_back({"--trials-csv", *(o.trialsCsv = trialsCsv), OutputKind::File});
            if (values.count("summary-csv") != 0)
                outputs.push_back({"--summary-csv", *(o.summaryCsv = summaryCsv), OutputKind::File});
            checkOutputTargets(outputs, {});
        }
        catch (const po::error &e)
        {
            std::cerr << "pushr_stress: " << e.what() << "\nsee 'pushr_stress --help'\n";
            std::exit(2);
        }
        catch (const OutputTargetError &e)
        {
            std::cerr << "pushr_stress: " << e.what() << "\n";
            std::exit(2);
        }
        o.jobs = cli::usableJobs(o.jobs, "pushr_stress");
        return o;
    }

    /** One scenario to run: loaded, generated, or the reason it could not be. */
    struct Job
    {
        std::string name;
        std::optional<Scenario> scenario;
        std::string loadError;
    };

    std::vector<Job> collectJobs(const Options &o)
    {
        std::vector<Job> jobs;
        if (o.scenarioDir)
        {
            std::vector<fs::path> files;
            std::error_code error;
            for (const fs::directory_entry &entry : fs::directory_iterator(*o.scenarioDir, error))
                if (entry.path().extension() == ".yaml")
                    files.push_back(entry.path());
            if (error)
            {
                std::cerr << "pushr_stress: --scenarios " << *o.scenarioDir << ": " << error.message() << "\n";
                std::exit(1);
            }
            std::sort(files.begin(), files.end());
            for (const fs::path &file : files)
            {
                Job job{file.stem().string(), std::nullopt, ""};
                try
                {
                    job.scenario = loadScenario(file.string());
                }
                catch (const std::exception &e)
                {
                    job.loadError = e.what();
                }
                jobs.push_back(std::move(job));
            }
            if (jobs.empty())
            {
                std::cerr << "pushr_stress: --scenarios " << *o.scenarioDir << ": no *.yaml files\n";
                std::exit(1);
            }
            return jobs;
        }
        const ScenarioGenerator generator(o.generator);
        for (std::size_t index = o.first; index < o.first + o.count; ++index)
        {
            Job job{ScenarioGenerator::scenarioName(o.seed, index), std::nullopt, ""};
            try
            {
                job.scenario = generator.generate(o.seed, index);
            }
            catch (const std::exception &e)
            {
                job.loadError = e.what();
            }
            jobs.push_back(std::move(job));
        }
        return jobs;
    }

    /** One trial's outcome, a CSV row. */
    struct TrialRow
    {
        std::size_t trial{0};
        std::uint64_t seed{0};
        bool success{false};
        std::string cause;   ///< "success" or a failure cause
        std::string detail;  ///< who and where, one phrase
        double worstBlockError{std::numeric_limits<double>::quiet_NaN()};
        std::size_t blocksOffGoal{0};
        double makespan{std::numeric_limits<double>::quiet_NaN()};
        double minDistance{std::numeric_limits<double>::quiet_NaN()};
        double duration{std::numeric_limits<double>::quiet_NaN()};
        double wallSeconds{0.0};
    };

    /** One scenario's plan and trials. */
    struct ScenarioResult
    {
        std::string name;
        std::size_t robots{0}, blocks{0}, obstacles{0};
        double width{0.0}, height{0.0}, scale{0.0};
        std::string format{"?"};
        std::string planStatus{"not-planned"};
        std::string planMessage;
        double planningTime{std::numeric_limits<double>::quiet_NaN()};
        double planMakespan{std::numeric_limits<double>::quiet_NaN()};
        std::vector<TrialRow> trials;

        std::size_t successes() const
        {
            return static_cast<std::size_t>(
                std::count_if(trials.begin(), trials.end(), [](const TrialRow &t) { return t.success; }));
        }
    };

    double secondsSince(std::chrono::steady_clock::time_point start)
    {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }

    std::string oneLine(std::string text)
    {
        std::replace(text.begin(), text.end(), '\n', ' ');
        return text.size() > 300 ? text.substr(0, 300) + "..." : text;
    }

    /** Every trial failed for the same reason (the plan, or the scenario itself). */
    void failAllTrials(ScenarioResult &result, const Options &o, const std::string &cause, const std::string &detail)
    {
        for (std::size_t k = 0; k < o.trials; ++k)
        {
            TrialRow row;
            row.trial = k;
            row.seed = trialSeed(o.trialSeed, k);
            row.cause = cause;
            row.detail = oneLine(detail);
            result.trials.push_back(row);
        }
    }

    /** A finished trial's cause: a failing contact first (it ended the trial), then lost blocks. */
    void classify(TrialRow &row, const TrialMetrics &metrics, const Scenario &scenario)
    {
        row.success = metrics.success;
        row.makespan = metrics.makespan;
        row.minDistance = metrics.minDistance;
        row.duration = metrics.duration;
        row.worstBlockError = 0.0;
        std::size_t worst = 0;
        for (std::size_t j = 0; j < metrics.blockErrors.size(); ++j)
        {
            if (metrics.blockErrors[j] > kBlockGoalTolerance)
                ++row.blocksOffGoal;
            if (metrics.blockErrors[j] > row.worstBlockError)
            {
                row.worstBlockError = metrics.blockErrors[j];
                worst = j;
            }
        }
        std::ostringstream detail;
        detail.precision(3);
        if (metrics.success)
            row.cause = "success";
        else if (metrics.collision && metrics.failingContact)
        {
            const ContactEvent &contact = *metrics.failingContact;
            row.cause = std::string("collision-") + toString(contact.kind);
            const bool blocks = contact.kind == ContactKind::BlockBlock;
            detail << (blocks ? "block " : "car ") << contact.first + 1;
            if (contact.second >= 0)
                detail << (contact.kind == ContactKind::CarObstacle ? " with obstacle " : " with ")
                       << (contact.kind == ContactKind::CarObstacle ? "" : (blocks ? "block " : "car "))
                       << contact.second + 1;
            detail << " at t = " << contact.time << " s";
        }
        else if (metrics.collision)
        {
            row.cause = "collision-car-car";
            detail << "car " << metrics.firstCollision.carA + 1 << " at t = " << metrics.firstCollision.time << " s";
        }
        else if (metrics.timeout)
            row.cause = "sim-timeout";
        else
            row.cause = "block-off-goal";
        if (!metrics.success && !metrics.collision && !scenario.blocks.empty())
            detail << scenario.blocks[worst].name << " " << row.worstBlockError << " m from its goal ("
                   << row.blocksOffGoal << " of " << scenario.blockCount() << " blocks off)";
        row.detail = detail.str();
    }

    void runTrialsOf(ScenarioResult &result, const Plan &plan, const Scenario &scenario, const Options &o)
    {
        // The runner as runTrials() builds it (the scenario's world and physics), one trial at a time so that
        // an exception fails that trial only.
        TrialOptions options;
        options.physics = scenario.physics;
        options.timeSlack = o.simSlack;
        const TrialRunner runner(plan.trajectories, scenario.blocks, scenario.staticEnvironment(), options);
        const std::vector<Pose2> planStarts = runner.planStarts();
        for (std::size_t k = 0; k < o.trials; ++k)
        {
            TrialRow row;
            row.trial = k;
            row.seed = trialSeed(o.trialSeed, k);
            const auto started = std::chrono::steady_clock::now();
            try
            {
                const std::vector<Pose2> starts = perturbStarts(planStarts, o.perturbRadius, 0.0, row.seed);
                classify(row, runner.run(starts, row.seed), scenario);
            }
            catch (const std::exception &e)
            {
                row.cause = "trial-error";
                row.detail = oneLine(e.what());
            }
            row.wallSeconds = secondsSince(started);
            result.trials.push_back(row);
        }
    }

    ScenarioResult runScenario(const Job &job, const Options &o)
    {
        ScenarioResult result;
        result.name = job.name;
        if (!job.scenario)
        {
            failAllTrials(result, o, "load-error", job.loadError);
            return result;
        }
        const Scenario &scenario = *job.scenario;
        result.robots = scenario.robotCount();
        result.blocks = scenario.blockCount();
        result.obstacles = scenario.boxObstacles.size() + scenario.circleObstacles.size();
        result.width = scenario.bounds.width();
        result.height = scenario.bounds.height();
        result.scale = scenario.scale;
        result.format = scenario.format == ScenarioFormat::PerCarWaypoints ? "A"
                        : scenario.format == ScenarioFormat::CarsAndTasks  ? "B"
                                                                           : "-";
        PushrPlannerParameters parameters;
        parameters.totalTimeLimit = o.planTimeLimit;
        parameters.segmentTimeLimit = std::min(parameters.segmentTimeLimit, o.planTimeLimit);
        const auto started = std::chrono::steady_clock::now();
        std::optional<Plan> plan;
        try
        {
            plan = PushrPlanner(parameters).plan(scenario, timeLimitCondition(o.planTimeLimit));
            result.planningTime = plan->planningTime;
            result.planStatus = plan->solved() && !plan->valid ? "invalid" : toString(plan->status);
            result.planMessage = oneLine(plan->message);
            result.planMakespan = plan->solved() ? plan->makespan : result.planMakespan;
        }
        catch (const std::exception &e)
        {
            result.planningTime = secondsSince(started);
            result.planStatus = "error";
            result.planMessage = oneLine(e.what());
        }
        if (!plan || !plan->solved() || !plan->valid)
        {
            const std::string cause = !plan                                        ? "plan-error"
                                      : plan->solved()                             ? "plan-invalid"
                                      : plan->status == PlanningStatus::Infeasible ? "plan-infeasible"
                                      : plan->status == PlanningStatus::Timeout    ? "plan-timeout"
                                                                                   : "plan-approximate";
            std::string detail = result.planMessage;
            if (plan && plan->solved() && !plan->violations.empty())
                detail = plan->violations.front();
            failAllTrials(result, o, cause, detail);
            return result;
        }
        try
        {
            runTrialsOf(result, *plan, scenario, o);
        }
        catch (const std::exception &e)  // the runner refused the plan
        {
            result.trials.clear();
            failAllTrials(result, o, "trial-error", e.what());
        }
        return result;
    }

    // ---- reporting ----------------------------------------------------------------------------------

    /** Nearest-rank percentile of sorted values (NaN for none). */
    double percentile(const std::vector<double> &sorted, double fraction)
    {
        if (sorted.empty())
            return std::numeric_limits<double>::quiet_NaN();
        const auto rank = static_cast<std::size_t>(std::ceil(fraction * static_cast<double>(sorted.size())));
        return sorted[std::min(sorted.size() - 1, rank == 0 ? 0 : rank - 1)];
    }

    /** The figures of a group of scenarios. */
    struct GroupFigures
    {
        std::size_t scenarios{0}, trials{0}, successes{0}, planFailures{0};
        std::vector<double> planningTimes;
        double makespanSum{0.0};
        std::size_t makespanCount{0};
        double planMakespanSum{0.0};
        std::size_t planMakespanCount{0};
        std::map<std::string, std::size_t> causes;

        void add(const ScenarioResult &result)
        {
            ++scenarios;
            if (std::isfinite(result.planningTime))
                planningTimes.push_back(result.planningTime);
            if (std::isfinite(result.planMakespan))
            {
                planMakespanSum += result.planMakespan;
                ++planMakespanCount;
            }
            else
                ++planFailures;
            for (const TrialRow &trial : result.trials)
            {
                ++trials;
                successes += trial.success ? 1 : 0;
                if (trial.success && std::isfinite(trial.makespan))
                {
                    makespanSum += trial.makespan;
                    ++makespanCount;
                }
                if (!trial.success)
                    ++causes[trial.cause];
            }
        }

        double rate() const { return trials == 0 ? 0.0 : static_cast<double>(successes) / static_cast<double>(trials); }
        std::vector<double> sortedTimes() const
        {
            std::vector<double> sorted = planningTimes;
            std::sort(sorted.begin(), sorted.end());
            return sorted;
        }
        double makespanMean() const
        {
            return makespanCount == 0 ? std::numeric_limits<double>::quiet_NaN()
                                      : makespanSum / static_cast<double>(makespanCount);
        }
        double planMakespanMean() const
        {
            return planMakespanCount == 0 ? std::numeric_limits<double>::quiet_NaN()
                                          : planMakespanSum / static_cast<double>(planMakespanCount);
        }
    };

    const char *kFixedCauses[] = {"plan-timeout",   "plan-infeasible", "plan-invalid", "collision",
                                  "block-off-goal", "sim-timeout",     "error"};

    std::size_t causeCount(const GroupFigures &figures, const std::string &kind)
    {
        std::size_t total = 0;
        for (const auto &[cause, count] : figures.causes)
            if (cause == kind || (kind == "collision" && cause.rfind("collision-", 0) == 0) ||
                (kind == "error" && cause.size() > 6 && cause.compare(cause.size() - 6, 6, "-error") == 0) ||
                (kind == "plan-invalid" && cause == "plan-approximate"))
                total += count;
        return total;
    }

    void printTableRow(const std::string &label, const GroupFigures &g)
    {
        const std::vector<double> times = g.sortedTimes();
        std::printf("| %s | %zu | %zu | %.3f | %zu | %.2f | %.2f | %.2f | %.2f | %.1f | %.1f |\n", label.c_str(),
                    g.scenarios, g.trials, g.rate(), g.planFailures, percentile(times, 0.5), percentile(times, 0.9),
                    percentile(times, 0.99), times.empty() ? NAN : times.back(), g.planMakespanMean(),
                    g.makespanMean());
    }

    void printTableHeader(const char *first)
    {
        std::printf(
            "| %s | scenarios | trials | success | plan failures | plan p50 s | p90 s | p99 s | max s | "
            "plan makespan s | makespan s |\n|---|---|---|---|---|---|---|---|---|---|---|\n",
            first);
    }

    std::string settingKey(const ScenarioResult &r)
    {
        char key[96];
        std::snprintf(key, sizeof key, "%zu robots, %zu blocks, scale %g, %zu obstacles", r.robots, r.blocks, r.scale,
                      r.obstacles);
        return key;
    }

    /** A failure's kind, to count what to fix: the cause, with the planner's message (numbers and names
        made generic: "robots N and N: goals overlap") or, for a lost block, how far off it ended. */
    std::string failureKind(const TrialRow &trial)
    {
        if (trial.cause == "block-off-goal" || trial.cause == "sim-timeout")
            return trial.cause + (trial.worstBlockError <= 0.2   ? " (worst block <= 0.2 m off)"
                                  : trial.worstBlockError <= 0.5 ? " (worst block 0.2-0.5 m off)"
                                                                 : " (worst block > 0.5 m off)");
        if (trial.cause.rfind("plan-", 0) != 0 && trial.cause != "trial-error")
            return trial.cause;
        std::string generic;
        for (std::size_t i = 0; i < trial.detail.size(); ++i)
        {
            const bool digit = std::isdigit(static_cast<unsigned char>(trial.detail[i])) != 0;
            if (digit ||
                (trial.detail[i] == '.' && !generic.empty() && generic.back() == 'N' && i + 1 < trial.detail.size() &&
                 std::isdigit(static_cast<unsigned char>(trial.detail[i + 1])) != 0))
            {
                if (generic.empty() || generic.back() != 'N')
                    generic += 'N';
            }
            else
                generic += trial.detail[i];
        }
        return trial.cause + ": " + generic;
    }

    /** The failure kinds with their trial and scenario counts and one example scenario each, most common first. */
    void printFailureKinds(const std::vector<ScenarioResult> &results)
    {
        struct Kind
        {
            std::size_t trials{0};
            std::set<std::string> scenarios;
            std::string example;
        };
        std::map<std::string, Kind> kinds;
        for (const ScenarioResult &r : results)
            for (const TrialRow &t : r.trials)
                if (!t.success)
                {
                    Kind &kind = kinds[failureKind(t)];
                    ++kind.trials;
                    if (kind.scenarios.insert(r.name).second && kind.example.empty())
                        kind.example = r.name + " trial " + std::to_string(t.trial) + ": " + t.detail;
                }
        std::vector<std::pair<std::size_t, std::string>> order;
        for (const auto &[name, kind] : kinds)
            order.emplace_back(kind.trials, name);
        std::sort(order.begin(), order.end(),
                  [](const auto &a, const auto &b)
                  { return a.first != b.first ? a.first > b.first : a.second < b.second; });
        std::printf("\nfailure kinds:\n\n| kind | trials | scenarios | example |\n|---|---|---|---|\n");
        for (const auto &[trials, name] : order)
            std::printf("| %s | %zu | %zu | %s |\n", name.c_str(), trials, kinds[name].scenarios.size(),
                        kinds[name].example.c_str());
    }

    void printReport(const std::vector<ScenarioResult> &results, const Options &o, double wallSeconds)
    {
        GroupFigures all;
        std::map<std::string, GroupFigures> byRobots, byBlocks, byScale, byObstacles, bySetting;
        std::map<std::string, std::vector<std::string>> examples;
        for (const ScenarioResult &r : results)
        {
            all.add(r);
            byRobots[std::to_string(r.robots)].add(r);
            byBlocks[std::to_string(r.blocks)].add(r);
            byScale[std::to_string(static_cast<int>(r.scale))].add(r);
            byObstacles[std::to_string(r.obstacles)].add(r);
            bySetting[settingKey(r)].add(r);
            for (const TrialRow &t : r.trials)
                if (!t.success && examples[t.cause].size() < 3 &&
                    std::find_if(examples[t.cause].begin(), examples[t.cause].end(),
                                 [&](const std::string &e)
                                 { return e.rfind(r.name + " ", 0) == 0; }) == examples[t.cause].end())
                    examples[t.cause].push_back(r.name + " trial " + std::to_string(t.trial) + ": " + t.detail);
        }
        std::printf(
            "PuSHR stress: %zu scenarios x %zu trials (starts perturbed within %.2f m, trial seed %llu), "
            "plan limit %.0f s, %u jobs, %.0f s wall\n\n",
            results.size(), o.trials, o.perturbRadius, static_cast<unsigned long long>(o.trialSeed), o.planTimeLimit,
            o.jobs, wallSeconds);
        printTableHeader("set");
        printTableRow("all", all);
        for (const auto &[title, groups] :
             std::vector<std::pair<const char *, const std::map<std::string, GroupFigures> *>>{
                 {"robots", &byRobots}, {"blocks", &byBlocks}, {"scale", &byScale}, {"obstacles", &byObstacles}})
        {
            std::printf("\n");
            printTableHeader(title);
            for (const auto &[label, figures] : *groups)
                printTableRow(label, figures);
        }
        std::printf("\n");
        printTableHeader("setting");
        for (const auto &[label, figures] : bySetting)
            printTableRow(label, figures);

        std::vector<std::pair<std::size_t, std::string>> causes;
        for (const auto &[cause, count] : all.causes)
            causes.emplace_back(count, cause);
        std::sort(causes.rbegin(), causes.rend());
        std::printf("\nfailure causes (%zu of %zu trials failed):\n\n| cause | trials | examples |\n|---|---|---|\n",
                    all.trials - all.successes, all.trials);
        for (const auto &[count, cause] : causes)
        {
            std::string list;
            for (const std::string &example : examples[cause])
                list += (list.empty() ? "" : "<br>") + example;
            std::printf("| %s | %zu | %s |\n", cause.c_str(), count, list.c_str());
        }
        printFailureKinds(results);
    }

    std::string csvNumber(double value)
    {
        if (!std::isfinite(value))
            return std::isinf(value) ? "inf" : "";
        char text[32];
        std::snprintf(text, sizeof text, "%.4f", value);
        return text;
    }

    void writeTrialsCsv(const std::string &path, const std::vector<ScenarioResult> &results)
    {
        AtomicFileWriter writer(path);
        std::ostream &out = writer.stream();
        out << "scenario,robots,blocks,width_m,height_m,scale,obstacles,format,plan_status,planning_time_s,"
               "plan_makespan_s,trial,trial_seed,success,cause,detail,worst_block_error_m,blocks_off_goal,"
               "makespan_s,min_distance_m,sim_duration_s,trial_wall_s\n";
        for (const ScenarioResult &r : results)
            for (const TrialRow &t : r.trials)
                out << csvField(r.name) << "," << r.robots << "," << r.blocks << "," << csvNumber(r.width) << ","
                    << csvNumber(r.height) << "," << csvNumber(r.scale) << "," << r.obstacles << "," << r.format << ","
                    << r.planStatus << "," << csvNumber(r.planningTime) << "," << csvNumber(r.planMakespan) << ","
                    << t.trial << "," << t.seed << "," << (t.success ? 1 : 0) << "," << t.cause << ","
                    << csvField(t.detail) << "," << csvNumber(t.worstBlockError) << "," << t.blocksOffGoal << ","
                    << csvNumber(t.makespan) << "," << csvNumber(t.minDistance) << "," << csvNumber(t.duration) << ","
                    << csvNumber(t.wallSeconds) << "\n";
        writer.commit();
    }

    void writeSummaryCsv(const std::string &path, const std::vector<ScenarioResult> &results)
    {
        std::map<std::tuple<std::size_t, std::size_t, double, std::size_t>, GroupFigures> groups;
        GroupFigures all;
        for (const ScenarioResult &r : results)
        {
            groups[{r.robots, r.blocks, r.scale, r.obstacles}].add(r);
            all.add(r);
        }
        AtomicFileWriter writer(path);
        std::ostream &out = writer.stream();
        out << "robots,blocks,scale,obstacles,scenarios,trials,successes,success_rate,plan_failures,planning_p50_s,"
               "planning_p90_s,planning_p99_s,planning_max_s,plan_makespan_mean_s,makespan_mean_s";
        for (const char *cause : kFixedCauses)
            out << ",fail_" << cause;
        out << "\n";
        const auto row = [&](const std::string &settings, const GroupFigures &g)
        {
            const std::vector<double> times = g.sortedTimes();
            out << settings << "," << g.scenarios << "," << g.trials << "," << g.successes << "," << csvNumber(g.rate())
                << "," << g.planFailures << "," << csvNumber(percentile(times, 0.5)) << ","
                << csvNumber(percentile(times, 0.9)) << "," << csvNumber(percentile(times, 0.99)) << ","
                << csvNumber(times.empty() ? NAN : times.back()) << "," << csvNumber(g.planMakespanMean()) << ","
                << csvNumber(g.makespanMean());
            for (const char *cause : kFixedCauses)
                out << "," << causeCount(g, cause);
            out << "\n";
        };
        for (const auto &[key, figures] : groups)
            row(std::to_string(std::get<0>(key)) + "," + std::to_string(std::get<1>(key)) + "," +
                    csvNumber(std::get<2>(key)) + "," + std::to_string(std::get<3>(key)),
                figures);
        row("all,all,all,all", all);
        writer.commit();
    }

    std::string progressLine(const ScenarioResult &r)
    {
        std::ostringstream line;
        line.precision(3);
        line << r.name << ": plan " << r.planStatus << " in " << r.planningTime << " s, " << r.successes() << "/"
             << r.trials.size() << " trials succeeded";
        if (r.successes() < r.trials.size())
            for (const TrialRow &t : r.trials)
                if (!t.success)
                {
                    line << " (first failure: " << t.cause << ")";
                    break;
                }
        return line.str();
    }
}  // namespace

int main(int argc, char **argv)
{
    const Options options = parse(argc, argv);
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    removeTemporariesOnSignals();
    const auto started = std::chrono::steady_clock::now();
    const std::vector<Job> jobs = collectJobs(options);
    std::vector<ScenarioResult> results(jobs.size());

    std::atomic<std::size_t> next{0};
    std::size_t finished = 0;
    std::mutex progress;
    const auto work = [&]
    {
        for (std::size_t i = next++; i < jobs.size(); i = next++)
        {
            ScenarioResult result;
            try
            {
                result = runScenario(jobs[i], options);
            }
            catch (const std::exception &e)  // never fatal: the scenario's trials fail with the reason
            {
                result = ScenarioResult{};
                result.name = jobs[i].name;
                failAllTrials(result, options, "trial-error", e.what());
            }
            std::lock_guard<std::mutex> lock(progress);
            std::fprintf(stderr, "[%zu/%zu %.0f s] %s\n", ++finished, jobs.size(), secondsSince(started),
                         progressLine(result).c_str());
            results[i] = std::move(result);
        }
    };
    std::vector<std::thread> workers;
    for (unsigned j = 1; j < std::min<std::size_t>(options.jobs, jobs.size()); ++j)
        workers.emplace_back(work);
    work();
    for (std::thread &worker : workers)
        worker.join();

    printReport(results, options, secondsSince(started));
    try
    {
        if (options.trialsCsv)
            writeTrialsCsv(*options.trialsCsv, results);
        if (options.summaryCsv)
            writeSummaryCsv(*options.summaryCsv, results);
    }
    catch (const std::exception &e)
    {
        std::cerr << "pushr_stress: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
