// ecbs_ta_suite: ECBS-TA over a folder of libMultiRobotPlanning-style instances, with the figures the
// original library is compared by: success, runtime, cost and cost / lower bound (<= w by design).
//
//   ecbs_ta_suite [FOLDER] [--w 1.3] [--time-limit 30] [--jobs 1] [--filter TEXT] [--csv FILE]
//
// Progress goes to stderr, one line per instance; a per-group summary table to stdout.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <mutex>
#include <numeric>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <boost/program_options.hpp>

#include "StrictOptions.h"
#include "ompl_pushr/io/ResourceLimits.h"
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/util/Console.h>

#include "ompl_pushr/assignment/ECBSTA.h"
#include "ompl_pushr/io/AtomicFileWriter.h"
#include "ompl_pushr/io/EcbsTaFormat.h"
#include "ompl_pushr/io/InputError.h"

namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace
{
    struct Run
    {
        std::string instance;
        std::string group;
        std::size_t agents{0};
        std::size_t goals{0};
        std::string status{"error"};
        std::string message;
        double runtime{0.0};
        long cost{0};
        long lowerBound{0};
        long assignmentCost{0};
        std::size_t highLevelExpansions{0};
        std::size_t lowLevelExpansions{0};
        std::size_t assignmentsOpened{0};

        bool solved() const { return status == "solved"; }
        double ratio() const { return lowerBound > 0 ? static_cast<double>(cost) / lowerBound : 1.0; }
    };

    /** "u_map_8by8_obst12_agents5_ex3" -> "u_map_8by8_obst12_agents5". */
    std::string groupOf(const std::string &stem)
    {
        static const std::regex trailingExample("_ex[0-9]+$");
        return std::regex_replace(stem, trailingExample, "");
    }

    /** ECBS-TA parameters given as NAME=VALUE (`--param`), applied to every solver. */
    using ParamSettings = std::vector<std::pair<std::string, std::string>>;

    /** The same number, or the same text: how a parameter's value reads back after setting it. */
    bool sameValue(const std::string &given, const std::string &readBack)
    {
        if (given == readBack)
            return true;
        try
        {
            std::size_t used = 0;
            const double value = std::stod(given, &used);
            return used == given.size() && std::isfinite(value) && value == std::stod(readBack);
        }
        catch (const std::exception &)
        {
            return false;
        }
    }

    /** Splits and checks `--param` values against a solver's parameter set; throws po::error. A value
        counts only if it reads back as given: OMPL's parsing keeps the old value on "abc" and wraps "-1"
        round for unsigned parameters. */
    ParamSettings parseParams(const std::vector<std::string> &texts)
    {
        ParamSettings settings;
        ompl_pushr::ECBSTA probe(
            ompl_pushr::TaskAssignmentProblem{std::make_shared<ompl_pushr::GridMap>(1, 1), {}, {}});
        std::vector<std::string> names;
        probe.params().getParamNames(names);
        std::string known;
        for (const auto &name : names)
            known += (known.empty() ? "" : ", ") + name;
        const ompl::msg::LogLevel level = ompl::msg::getLogLevel();
        ompl::msg::setLogLevel(ompl::msg::LOG_NONE);  // our message says it all
        for (const std::string &text : texts)
        {
            const auto equals = text.find('=');
            if (equals == std::string::npos || equals == 0)
                throw po::error("--param " + text + ": needs NAME=VALUE");
            const std::string name = text.substr(0, equals), value = text.substr(equals + 1);
            if (name == "suboptimality")
                throw po::error("--param " + text + ": give the bound with --w");
            if (!probe.params().hasParam(name))
                throw po::error("--param " + text + ": no parameter '" + name + "' (parameters: " + known + ")");
            std::string readBack;
            bool accepted = false;
            try
            {
                accepted = probe.params().setParam(name, value) && probe.params().getParam(name, readBack) &&
                           sameValue(value, readBack);
            }
            catch (const std::exception &)  // a setter refusing the value (e.g. suboptimality < 1)
            {
            }
            if (!accepted)
                throw po::error("--param " + text + ": bad value '" + value + "' for '" + name +
                                "' (numbers in range; 0 or 1 for switches)");
            settings.emplace_back(name, value);
        }
        ompl::msg::setLogLevel(level);
        return settings;
    }

    Run runInstance(const fs::path &file, double w, double timeLimit, bool goalWaitsFree, bool targetReasoning,
                    const ParamSettings &params)
    {
        Run run;
        run.instance = file.stem().string();
        run.group = groupOf(run.instance);
        try
        {
            const ompl_pushr::EcbsTaInstance instance = ompl_pushr::loadEcbsTaInstance(file.string());
            run.agents = instance.agents.size();
            run.goals = instance.goals().size();
            ompl_pushr::ECBSTA solver(instance.toProblem(goalWaitsFree));
            solver.setSuboptimality(w);
            solver.setTargetReasoning(targetReasoning);
            for (const auto &[name, value] : params)
                solver.params().setParam(name, value);
            const auto solution = solver.solve(ompl_pushr::timeLimitCondition(timeLimit));
            run.status = ompl_pushr::toString(solution.status);
            run.message = solution.message;
            run.runtime = solution.runtime;
            run.cost = solution.cost;
            run.lowerBound = solution.lowerBound;
            run.assignmentCost = solution.assignmentCost;
            run.highLevelExpansions = solution.highLevelExpansions;
            run.lowLevelExpansions = solution.lowLevelExpansions;
            run.assignmentsOpened = solution.assignmentsOpened;
        }
        catch (const std::exception &e)
        {
            run.message = e.what();
        }
        return run;
    }

    double median(std::vector<double> values)
    {
        if (values.empty())
            return std::nan("");
        std::sort(values.begin(), values.end());
        const std::size_t middle = values.size() / 2;
        return values.size() % 2 ? values[middle] : 0.5 * (values[middle - 1] + values[middle]);
    }

    std::string csvOf(const std::vector<Run> &runs, double w)
    {
        std::ostringstream out;
        out << "instance,group,agents,goals,w,status,runtime_s,cost,lower_bound,cost_over_lower_bound,"
               "assignment_cost,high_level_expansions,low_level_expansions,assignments_opened\n";
        for (const Run &run : runs)
        {
            out << run.instance << "," << run.group << "," << run.agents << "," << run.goals << "," << w << ","
                << run.status << "," << std::setprecision(6) << run.runtime << ",";
            if (run.solved())
                out << run.cost << "," << run.lowerBound << "," << std::setprecision(4) << run.ratio() << ","
                    << run.assignmentCost;
            else
                out << ",,,";
            out << "," << run.highLevelExpansions << "," << run.lowLevelExpansions << "," << run.assignmentsOpened
                << "\n";
        }
        return out.str();
    }

    void printSummary(const std::vector<Run> &runs, double w, double timeLimit)
    {
        std::map<std::string, std::vector<const Run *>> groups;
        for (const Run &run : runs)
            groups[run.group].push_back(&run);
        std::cout << "ECBS-TA, w = " << w << ", time limit " << timeLimit << " s\n"
                  << std::left << std::setw(36) << "group" << std::right << std::setw(8) << "solved" << std::setw(12)
                  << "median s" << std::setw(12) << "max s" << std::setw(11) << "mean cost" << std::setw(13)
                  << "max cost/LB"
                  << "\n";
        std::size_t solvedTotal = 0;
        for (const auto &[name, members] : groups)
        {
            std::vector<double> runtimes;
            double costSum = 0.0;
            double worstRatio = 0.0;
            std::size_t solved = 0;
            for (const Run *run : members)
            {
                if (!run->solved())
                    continue;
                ++solved;
                runtimes.push_back(run->runtime);
                costSum += static_cast<double>(run->cost);
                worstRatio = std::max(worstRatio, run->ratio());
            }
            solvedTotal += solved;
            std::ostringstream solvedText;
            solvedText << solved << "/" << members.size();
            std::cout << std::left << std::setw(36) << name << std::right << std::setw(8) << solvedText.str()
                      << std::fixed << std::setprecision(4) << std::setw(12) << median(runtimes) << std::setw(12)
                      << (runtimes.empty() ? std::nan("") : *std::max_element(runtimes.begin(), runtimes.end()))
                      << std::setprecision(1) << std::setw(11) << (solved ? costSum / solved : std::nan(""))
                      << std::setprecision(3) << std::setw(13) << worstRatio << "\n"
                      << std::defaultfloat;
        }
        std::cout << "solved " << solvedTotal << "/" << runs.size() << "\n";
    }
}  // namespace

int main(int argc, char **argv)
{
    std::string folder;
    double w = 1.3;
    double timeLimit = 30.0;
    unsigned int jobs = 1;
    std::string filter;
    std::string csvPath;
    bool goalWaitsFree = false;
    bool targetReasoning = false;
    bool verbose = false;
    std::vector<std::string> paramTexts;
    ParamSettings params;
    po::options_description options("ecbs_ta_suite [FOLDER] [options]");
    options.add_options()("help,h", "this help")(
        "folder", po::value(&folder)->default_value(OMPL_PUSHR_SOURCE_DIR "/benchmarks/data/ecbs_ta"),
        "folder of ECBS-TA instances (*.yaml)")(
        "w", ompl_pushr::cli::number(&w, ompl_pushr::cli::Range<double>::atLeast(1.0)), "suboptimality bound")(
        "time-limit",
        ompl_pushr::cli::number(&timeLimit,
                                ompl_pushr::cli::Range<double>::seconds(ompl_pushr::limits::kUnlimitedTime)),
        "seconds per instance")(
        "jobs,j",
        ompl_pushr::cli::number(&jobs, ompl_pushr::cli::Range<unsigned>::between(1, ompl_pushr::limits::kMaxJobs)),
        "instances solved in parallel")("filter", po::value(&filter), "only instances whose name contains this text")(
        "csv", po::value(&csvPath), "write one row per instance to this CSV file")(
        "goal-waits-free", po::bool_switch(&goalWaitsFree),
        "the original library's objective: waiting at the goal costs nothing")(
        "target-reasoning", po::bool_switch(&targetReasoning), "ECBS-TA's target reasoning (off by default)")(
        "param", po::value(&paramTexts)->composing(),
        "NAME=VALUE: set an ECBS-TA parameter (repeatable; e.g. repair_after=0, improvement_sweeps=0)")(
        "verbose", po::bool_switch(&verbose), "the solver's log (OMPL_INFORM) on stderr");
    po::positional_options_description positional;
    positional.add("folder", 1);
    po::variables_map values;
    try
    {
        po::store(po::command_line_parser(argc, argv).options(options).positional(positional).run(), values);
        if (values.count("help"))
        {
            std::cout << options << "\n";
            return 0;
        }
        po::notify(values);
        jobs = ompl_pushr::cli::usableJobs(jobs, "ecbs_ta_suite");
        params = parseParams(paramTexts);
    }
    catch (const po::error &e)
    {
        std::cerr << "ecbs_ta_suite: " << e.what() << "\n" << options << "\n";
        return 2;
    }
    ompl::msg::setLogLevel(verbose ? ompl::msg::LOG_DEBUG : ompl::msg::LOG_WARN);

    std::vector<fs::path> files;
    std::error_code error;
    for (const auto &entry : fs::directory_iterator(folder, error))
        if (entry.path().extension() == ".yaml" && entry.path().stem().string().find(filter) != std::string::npos)
            files.push_back(entry.path());
    if (error || files.empty())
    {
        std::cerr << "ecbs_ta_suite: no instances in " << folder << (error ? ": " + error.message() : "") << "\n";
        return 1;
    }
    std::sort(files.begin(), files.end());

    std::vector<Run> runs(files.size());
    std::atomic<std::size_t> nextFile{0};
    std::size_t finished = 0;
    std::mutex progress;
    const auto worker = [&]
    {
        for (std::size_t k = nextFile++; k < files.size(); k = nextFile++)
        {
            runs[k] = runInstance(files[k], w, timeLimit, goalWaitsFree, targetReasoning, params);
            const std::lock_guard<std::mutex> lock(progress);
            const Run &run = runs[k];
            std::cerr << "[" << std::setw(3) << ++finished << "/" << files.size() << "] " << run.instance << ": "
                      << run.status << " in " << std::fixed << std::setprecision(3) << run.runtime << " s"
                      << std::defaultfloat;
            if (run.solved())
                std::cerr << ", cost " << run.cost << " (lower bound " << run.lowerBound << ")";
            else
                std::cerr << " (" << run.message << ")";
            std::cerr << "\n";
        }
    };
    std::vector<std::thread> pool;
    for (unsigned int j = 0; j < std::min<std::size_t>(jobs, files.size()); ++j)
        pool.emplace_back(worker);
    for (auto &thread : pool)
        thread.join();

    printSummary(runs, w, timeLimit);
    if (!csvPath.empty())
    {
        ompl_pushr::writeFileAtomically(csvPath, csvOf(runs, w));
        std::cout << "wrote " << csvPath << "\n";
    }
    return 0;
}
