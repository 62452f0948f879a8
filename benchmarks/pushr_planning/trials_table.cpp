/* The paper's simulated evaluation (Tables I-III) for PuSHR, reproduced: each of the eight scenarios is
   planned once and its plan run in --trials simulated trials with every robot's start perturbed
   uniformly within --perturb metres. Prints success rate, makespan and minimum distance (mean ± std
   over the successful trials) beside the paper's PuSHR row (data/paper/paper-tables.csv).
   Same as `pushr simulate SCENARIO --trials N` per scenario. Progress on stderr.

   Usage: pushr_trials_table [--scenarios DIR] [--paper CSV] [--trials N] [--seed S] [--jobs J] [--perturb R] */

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <ompl/util/Console.h>

#include "PaperBenchmarkSupport.h"
#include "ompl_pushr/io/ScenarioLoader.h"
#include "ompl_pushr/pipeline/MonteCarloTrials.h"
#include "ompl_pushr/pipeline/PushrPlanner.h"

using namespace ompl_pushr;

namespace
{
    struct Options
    {
        std::string scenarioDir{OMPL_PUSHR_SCENARIO_DIR};
        std::string paperTables{OMPL_PUSHR_PAPER_TABLES};
        MonteCarloOptions trials;
    };

    Options parse(int argc, char **argv)
    {
        namespace po = boost::program_options;
        Options options;
        po::options_description description(
            "usage: pushr_trials_table [--scenarios DIR] [--paper CSV] [--trials N] [--seed S] [--jobs J] "
            "[--perturb R]");
        MonteCarloOptions &trials = options.trials;
        description.add_options()("help,h", "show this help")(
            "scenarios", po::value(&options.scenarioDir)->default_value(options.scenarioDir),
            "folder with the paper's scenario files")(
            "paper", po::value(&options.paperTables)->default_value(options.paperTables), "the paper's tables as CSV")(
            "trials", cli::number(&trials.trials, cli::Range<std::size_t>::between(1, limits::kMaxTrials)),
            "simulated trials per scenario")("seed", cli::number(&trials.seed, cli::Range<std::uint64_t>::atLeast(0)),
                                             "base seed of the perturbations")(
            "jobs", cli::number(&trials.jobs, cli::Range<unsigned>::between(1, limits::kMaxJobs)),
            "trials run in parallel")("perturb",
                                      cli::number(&trials.perturbRadius, cli::Range<double>::between(0.0, 1.0)),
                                      "start perturbation radius, metres");
        benchmark::parseCommandLine(argc, argv, description, "pushr_trials_table");
        trials.jobs = cli::usableJobs(trials.jobs, "pushr_trials_table");
        return options;
    }

    /** metric -> scenario -> value of the PuSHR row. */
    std::map<std::string, std::map<std::string, std::string>> readPaperRow(const std::string &path)
    {
        std::map<std::string, std::map<std::string, std::string>> row;
        std::ifstream in(path);
        std::string line;
        std::vector<std::string> header;
        while (std::getline(in, line))
        {
            std::vector<std::string> cells;
            std::stringstream fields(line);
            for (std::string cell; std::getline(fields, cell, ',');)
                cells.push_back(cell);
            if (header.empty())
            {
                header = cells;
                continue;
            }
            if (cells.size() < 2 || cells[1] != "PuSHR")
                continue;
            for (std::size_t c = 2; c < cells.size() && c < header.size(); ++c)
                row[cells[0]][header[c]] = cells[c];
        }
        return row;
    }

    std::string paper(const std::map<std::string, std::map<std::string, std::string>> &row, const std::string &metric,
                      const std::string &scenario)
    {
        const auto m = row.find(metric);
        if (m == row.end())
            return "?";
        const auto s = m->second.find(scenario);
        return s == m->second.end() || s->second.empty() ? "n/a" : s->second;
    }
}  // namespace

int main(int argc, char **argv)
{
    Options options = parse(argc, argv);
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const auto paperRow = readPaperRow(options.paperTables);

    std::printf(
        "PuSHR, %zu simulated trials per scenario, starts perturbed within %.2f m (seed %llu); "
        "ours vs the paper's PuSHR row\n\n",
        options.trials.trials, options.trials.perturbRadius, static_cast<unsigned long long>(options.trials.seed));
    std::printf(
        "| scenario | file | success (ours) | success (paper) | makespan s (ours) | makespan s (paper) | "
        "min distance m (ours) | min distance m (paper) | plan makespan s | planning s |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
    bool allMet = true;
    const PushrPlanner planner;
    for (const auto &[file, name] : benchmark::kPaperScenarios)
    {
        const Scenario scenario = loadScenario(options.scenarioDir + "/" + file + ".yaml");
        const Plan plan = planner.plan(scenario);
        if (!plan.solved() || !plan.valid)
        {
            std::printf("| %s | %s | planning %s: %s |\n", name.c_str(), file.c_str(), toString(plan.status),
                        plan.message.c_str());
            allMet = false;
            continue;
        }
        options.trials.progress = [&, file = file](std::size_t finished, std::size_t total)
        { std::fprintf(stderr, "\r%s: trial %zu/%zu   ", file.c_str(), finished, total); };
        const MonteCarloSummary summary = runTrials(plan, scenario, options.trials);
        std::fprintf(stderr, "\r%*s\r", 40, "");
        allMet = allMet && summary.successRate >= 0.95;
        std::printf("| %s | %s | %.2f | %s | %.2f ± %.2f | %s ± %s | %.2f ± %.2f | %s ± %s | %.2f | %.3f |\n",
                    name.c_str(), file.c_str(), summary.successRate, paper(paperRow, "success_rate", name).c_str(),
                    summary.makespanMean, summary.makespanStd, paper(paperRow, "makespan_mean_s", name).c_str(),
                    paper(paperRow, "makespan_std_s", name).c_str(), summary.minDistanceMean, summary.minDistanceStd,
                    paper(paperRow, "min_distance_mean_m", name).c_str(),
                    paper(paperRow, "min_distance_std_m", name).c_str(), plan.makespan, plan.planningTime);
        std::fflush(stdout);
    }
    return allMet ? 0 : 1;
}
