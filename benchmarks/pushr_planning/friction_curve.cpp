/* Success rate against bumper friction: for each friction the scenario is planned for that friction (its
   stable push limit minus the planner's margin), and --trials simulated trials (perturbed starts) run with
   the same friction in the MPC and the simulator — the one physics. Prints a table and writes an SVG plot
   of the curves, one per scenario.

   Usage: pushr_friction_curve [--scenarios ex3,ex9] [--frictions 0.15,0.2,...] [--trials N] [--jobs J]
                               [--seed S] [--svg FILE] */

#include <cstdio>
#include <fstream>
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
    std::vector<std::string> splitList(const std::string &text)
    {
        std::vector<std::string> items;
        std::stringstream in(text);
        for (std::string item; std::getline(in, item, ',');)
            if (!item.empty())
                items.push_back(item);
        return items;
    }

    /** One polyline per scenario over friction in [minimum, maximum] x success in [0, 1]. */
    std::string renderCurves(const std::vector<std::string> &scenarios, const std::vector<double> &frictions,
                             const std::vector<std::vector<double>> &success)
    {
        const double width = 640, height = 400, left = 60, right = 20, top = 20, bottom = 50;
        const double minimum = frictions.front(), maximum = frictions.back();
        auto x = [&](double mu) { return left + (mu - minimum) / (maximum - minimum) * (width - left - right); };
        auto y = [&](double rate) { return top + (1.0 - rate) * (height - top - bottom); };
        const char *colours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e"};
        std::ostringstream svg;
        svg << "<svg xmlns='http://www.w3.org/2000/svg' width='" << width << "' height='" << height
            << "' font-family='sans-serif' font-size='12'>\n<rect width='100%' height='100%' fill='white'/>\n";
        for (double rate = 0.0; rate <= 1.0001; rate += 0.25)
            svg << "<line x1='" << left << "' x2='" << width - right << "' y1='" << y(rate) << "' y2='" << y(rate)
                << "' stroke='#ddd'/><text x='" << left - 8 << "' y='" << y(rate) + 4 << "' text-anchor='end'>" << rate
                << "</text>\n";
        for (double mu : frictions)
            svg << "<text x='" << x(mu) << "' y='" << height - bottom + 18 << "' text-anchor='middle'>" << mu
                << "</text>\n";
        svg << "<text x='" << (left + width - right) / 2 << "' y='" << height - 10
            << "' text-anchor='middle'>bumper friction (planner, MPC and simulator)</text>\n"
            << "<text x='14' y='" << (top + height - bottom) / 2 << "' transform='rotate(-90 14 "
            << (top + height - bottom) / 2 << ")' text-anchor='middle'>success rate</text>\n";
        for (std::size_t s = 0; s < scenarios.size(); ++s)
        {
            svg << "<polyline fill='none' stroke-width='2' stroke='" << colours[s % 5] << "' points='";
            for (std::size_t f = 0; f < frictions.size(); ++f)
                svg << x(frictions[f]) << "," << y(success[s][f]) << " ";
            svg << "'/>\n<text x='" << width - right - 60 << "' y='" << top + 16 * (s + 1) << "' fill='"
                << colours[s % 5] << "'>" << scenarios[s] << "</text>\n";
        }
        svg << "</svg>\n";
        return svg.str();
    }
}  // namespace

int main(int argc, char **argv)
{
    namespace po = boost::program_options;
    std::string scenarioList = "ex3,ex9", frictionList = "0.15,0.2,0.25,0.3,0.35,0.4,0.45,0.5",
                scenarioDir = OMPL_PUSHR_SCENARIO_DIR, svgPath = "friction_curve.svg";
    MonteCarloOptions trials;
    trials.trials = 50;
    po::options_description description(
        "usage: pushr_friction_curve [--scenarios ex3,ex9] [--frictions LIST] [--trials N] [--jobs J] [--seed S] "
        "[--svg FILE]");
    description.add_options()("help,h", "show this help")(
        "scenarios", po::value(&scenarioList)->default_value(scenarioList), "bundled scenario stems")(
        "scenario-dir", po::value(&scenarioDir)->default_value(scenarioDir), "folder of the scenario files")(
        "frictions", po::value(&frictionList)->default_value(frictionList), "bumper frictions, ascending")(
        "trials", po::value(&trials.trials)->default_value(trials.trials), "simulated trials per point")(
        "seed", po::value(&trials.seed)->default_value(trials.seed), "base seed of the perturbations")(
        "jobs", po::value(&trials.jobs)->default_value(trials.jobs), "trials run in parallel")(
        "svg", po::value(&svgPath)->default_value(svgPath), "where to write the plot");
    benchmark::parseCommandLine(argc, argv, description, "pushr_friction_curve");
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);

    const std::vector<std::string> scenarios = splitList(scenarioList);
    std::vector<double> frictions;
    for (const std::string &item : splitList(frictionList))
        frictions.push_back(std::stod(item));
    if (scenarios.empty() || frictions.size() < 2 || trials.trials == 0 || trials.jobs == 0)
    {
        std::fprintf(stderr, "pushr_friction_curve: give scenarios, at least two frictions, trials and jobs >= 1\n");
        return 2;
    }
    std::vector<std::vector<double>> success(scenarios.size(), std::vector<double>(frictions.size(), 0.0));
    std::printf(
        "| scenario | bumper friction | stable push rad | planned push rad | success |\n|---|---|---|---|---|\n");
    for (std::size_t s = 0; s < scenarios.size(); ++s)
        for (std::size_t f = 0; f < frictions.size(); ++f)
        {
            Scenario scenario = loadScenario(scenarioDir + "/" + scenarios[s] + ".yaml");
            scenario.physics.contact.bumperFriction = frictions[f];
            const Plan plan = PushrPlanner().plan(scenario);
            if (plan.solved() && plan.valid)
                success[s][f] = runTrials(plan, scenario, trials).successRate;
            std::printf("| %s | %.3f | %.3f | %s | %.2f%s |\n", scenarios[s].c_str(), frictions[f],
                        scenario.physics.stableSteeringLimit(scenario.blocks.front().size),
                        plan.pushSteering.empty() ? "-" : std::to_string(plan.pushSteering.front()).c_str(),
                        success[s][f], plan.solved() ? "" : (" (not planned: " + plan.message + ")").c_str());
            std::fflush(stdout);
            std::fprintf(stderr, "pushr_friction_curve: %s mu %.3f done\n", scenarios[s].c_str(), frictions[f]);
        }
    std::ofstream(svgPath) << renderCurves(scenarios, frictions, success);
    std::printf("wrote %s\n", svgPath.c_str());
    return 0;
}
