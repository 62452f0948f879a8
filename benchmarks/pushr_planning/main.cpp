/* Wall-clock time of PuSHR's offline planning (ECBS-TA assignment + CL-CBS approach and push, every
   segment re-validated) on the paper's eight scenarios. The paper reports about 10 s for S4.a (ex3)
   on a laptop i7; the target here is under 1 s.

   Each scenario is planned --repetitions times (the machine is shared, so the best and the median are
   printed); ex3 is planned --ex3-repetitions times. Per scenario: assignment time, planning time, the
   makespan, the number of segments, and how long the slowest segment took.

   Usage: pushr_planning [--scenarios DIR] [--repetitions N] [--ex3-repetitions N] [--verbose] */

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include <ompl/util/Console.h>

#include "PaperBenchmarkSupport.h"
#include "ompl_pushr/io/ScenarioLoader.h"
#include "ompl_pushr/pipeline/PushrPlanner.h"

using namespace ompl_pushr;

namespace
{
    struct Options
    {
        std::string scenarioDir{OMPL_PUSHR_SCENARIO_DIR};
        unsigned repetitions{3};
        unsigned ex3Repetitions{10};
        bool verbose{false};
    };

    Options parse(int argc, char **argv)
    {
        namespace po = boost::program_options;
        Options options;
        po::options_description description(
            "usage: pushr_planning [--scenarios DIR] [--repetitions N] [--ex3-repetitions N] [--verbose]");
        description.add_options()("help,h", "show this help")(
            "scenarios", po::value(&options.scenarioDir)->default_value(options.scenarioDir),
            "folder with the paper's scenario files")(
            "repetitions", cli::number(&options.repetitions, cli::Range<unsigned>::between(1, 1000)),
            "plans per scenario")("ex3-repetitions",
                                  cli::number(&options.ex3Repetitions, cli::Range<unsigned>::between(1, 1000)),
                                  "plans of ex3 (S4.a), the scenario the paper times")(
            "verbose", po::bool_switch(&options.verbose), "log the planners' progress");
        benchmark::parseCommandLine(argc, argv, description, "pushr_planning");
        return options;
    }

    double median(std::vector<double> values)
    {
        std::sort(values.begin(), values.end());
        const std::size_t n = values.size();
        return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
    }
}  // namespace

int main(int argc, char **argv)
{
    const Options options = parse(argc, argv);
    ompl::msg::setLogLevel(options.verbose ? ompl::msg::LOG_INFO : ompl::msg::LOG_WARN);

    std::printf("PuSHR planning time (assignment + CL-CBS + validation), best and median of the repetitions\n\n");
    std::printf(
        "| scenario | file | n | m | rounds | segments | status | valid | assignment [s] | planning best [s] "
        "| planning median [s] | makespan [s] |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    const PushrPlanner planner;
    bool allSolved = true;
    for (const auto &[file, paperName] : benchmark::kPaperScenarios)
    {
        const Scenario scenario = loadScenario(options.scenarioDir + "/" + file + ".yaml");
        const unsigned repetitions = file == "ex3" ? options.ex3Repetitions : options.repetitions;
        std::vector<double> planningTimes;
        std::vector<double> assignmentTimes;
        Plan plan;
        for (unsigned k = 0; k < repetitions; ++k)
        {
            std::fprintf(stderr, "\r%s: %u/%u", file.c_str(), k + 1, repetitions);
            plan = planner.plan(scenario);
            planningTimes.push_back(plan.planningTime);
            assignmentTimes.push_back(plan.assignmentTime);
            if (!plan.solved())
                break;
        }
        std::fprintf(stderr, "\r%*s\r", 40, "");
        allSolved = allSolved && plan.solved() && plan.valid;
        std::printf("| %s | %s | %zu | %zu | %zu | %zu | %s | %s | %.3f | %.3f | %.3f | %.2f |\n", paperName.c_str(),
                    file.c_str(), scenario.robotCount(), scenario.blockCount(), plan.rounds.size(),
                    plan.segments.size(), toString(plan.status), plan.valid ? "yes" : "NO", median(assignmentTimes),
                    *std::min_element(planningTimes.begin(), planningTimes.end()), median(planningTimes),
                    plan.makespan);
        if (!plan.solved())
            std::printf("|   | %s: %s |\n", file.c_str(), plan.message.c_str());
        std::fflush(stdout);
    }
    return allSolved ? 0 : 1;
}
