// clcbs_suite: runs `pushr clcbs` over a folder of CL-CBS benchmark instances, one child process per
// instance (so that a blow-up stays contained and wait4's ru_maxrss is that instance's peak memory),
// and prints per map size x agent count x empty/obstacle: validated success rate, median and
// maximum runtime and median makespan and flowtime of the solved instances, and the peak memory over
// all instances. Writes one CSV row per instance. Progress goes to stderr.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <numeric>
#include <regex>
#include <sstream>
#include <thread>

#include <boost/program_options.hpp>

#include "StrictOptions.h"
#include "ompl_pushr/io/ResourceLimits.h"
#include <nlohmann/json.hpp>

#include "ompl_pushr/io/AtomicFileWriter.h"
#include "ompl_pushr/io/CsvField.h"

namespace fs = std::filesystem;
namespace po = boost::program_options;
namespace cli = ompl_pushr::cli;
namespace limits = ompl_pushr::limits;
using ompl_pushr::csvField;

namespace
{
    struct Settings
    {
        std::string folder;
        std::string pushr;
        double timeLimit{60.0};
        unsigned jobs{1};
        std::string planner{"clcbs"};
        unsigned batch{10};
        std::string format{"auto"};
        std::string clock{"wall"};
        std::string priorityAfter;  // empty: pushr's default
        bool shortcut{false};       // pushr clcbs --shortcut
        std::string shortcutCost;   // pushr clcbs --shortcut-cost (empty: pushr's default)
        std::string filter;
        std::string csv;
        double memoryLimitMb{4096.0};
    };

    /** Where an instance belongs: map size, agent count and empty/obstacle, read from the
        benchmark's folder layout (map50by50/agents10/obstacle/...). */
    struct Group
    {
        int width{0};
        int height{0};
        int agents{0};
        std::string kind;  // "empty", "obstacle", or the parent folder for other layouts

        bool operator<(const Group &other) const
        {
            return std::tie(width, height, agents, kind) <
                   std::tie(other.width, other.height, other.agents, other.kind);
        }
        std::string map() const { return std::to_string(width) + "x" + std::to_string(height); }
    };

    struct Outcome
    {
        std::string path;  // relative to the folder
        Group group;
        std::string status{"not run"};  // solved, timeout, infeasible, invalid plan, input error, crashed, killed
        bool validated{false};
        bool validatorFailure{false};  // the planner claimed a solution the validator rejected
        double runtime{0.0};           // s of search: wall clock as the planner reports it, or CPU (--clock cpu)
        double wallRuntime{0.0};       // s of search, wall clock
        double cpuRuntime{0.0};        // s of search, CPU
        double wall{0.0};              // s of the whole child process
        double makespan{0.0};          // the original's units
        double flowtime{0.0};
        double cost{0.0};
        // With --shortcut: the plan's before the pass (the original's units), the pass's seconds and shortcuts.
        double makespanBefore{0.0};
        double flowtimeBefore{0.0};
        double shortcutSeconds{0.0};
        std::size_t shortcuts{0};
        double peakMb{0.0};
        int exitCode{-1};
        std::string message;
    };

    Group groupOf(const std::string &relativePath)
    {
        Group group;
        std::smatch match;
        if (std::regex_search(relativePath, match, std::regex(R"(map_?(\d+)by(\d+))")))
        {
            group.width = std::stoi(match[1]);
            group.height = std::stoi(match[2]);
        }
        if (std::regex_search(relativePath, match, std::regex(R"(agents(\d+))")))
            group.agents = std::stoi(match[1]);
        // The kind is the innermost folder that names neither the map nor the agent count: empty,
        // obstacle, room, ...
        const std::regex counts(R"(map_?\d+by\d+|agents\d+)");
        for (const auto &part : fs::path(relativePath).parent_path())
            if (!std::regex_match(part.string(), counts))
                group.kind = part.string();
        if (group.kind.empty())
            group.kind = "-";
        return group;
    }

    std::string readAll(const fs::path &path)
    {
        std::ifstream in(path);
        std::ostringstream text;
        text << in.rdbuf();
        return text.str();
    }

    std::string lastLine(const std::string &text)
    {
        std::string trimmed = text;
        while (!trimmed.empty() && (trimmed.back() == '\n' || trimmed.back() == '\r'))
            trimmed.pop_back();
        const std::size_t newline = trimmed.rfind('\n');
        return newline == std::string::npos ? trimmed : trimmed.substr(newline + 1);
    }

    double median(std::vector<double> values)
    {
        if (values.empty())
            return std::nan("");
        std::sort(values.begin(), values.end());
        const std::size_t middle = values.size() / 2;
        return values.size() % 2 == 1 ? values[middle] : 0.5 * (values[middle - 1] + values[middle]);
    }

    std::string fixed(double value, int digits)
    {
        if (!std::isfinite(value))
            return "-";
        std::ostringstream out;
        out << std::fixed << std::setprecision(digits) << value;
        return out.str();
    }

    class SuiteRunner
    {
    public:
        SuiteRunner(Settings settings, std::vector<Outcome> outcomes)
            : settings_(std::move(settings)), outcomes_(std::move(outcomes))
        {
            scratch_ = fs::temp_directory_path() / ("clcbs_suite_" + std::to_string(::getpid()));
            fs::create_directories(scratch_);
        }
        ~SuiteRunner() { fs::remove_all(scratch_); }

        std::vector<Outcome> run()
        {
            std::size_t next = 0;
            std::size_t finished = 0;
            while (finished < outcomes_.size())
            {
                while (running_.size() < settings_.jobs && next < outcomes_.size())
                    launch(next++);
                int status = 0;
                rusage usage{};
                const pid_t pid = ::wait4(-1, &status, WNOHANG, &usage);
                if (pid > 0)
                {
                    const std::size_t index = collect(pid, status, usage);
                    report(outcomes_[index], ++finished);
                    continue;
                }
                killOverdue();
                std::this_thread::sleep_for(std::chrono::milliseconds(20));
            }
            return outcomes_;
        }

    private:
        struct Child
        {
            std::size_t index;
            std::chrono::steady_clock::time_point started;
            bool killed{false};
        };

        fs::path outputOf(std::size_t index, const char *stream) const
        {
            return scratch_ / (std::to_string(index) + "." + stream);
        }

        void launch(std::size_t index)
        {
            const std::string instance = (fs::path(settings_.folder) / outcomes_[index].path).string();
            std::vector<std::string> arguments = {settings_.pushr, "clcbs",
                                                  instance,        "--json",
                                                  "--time-limit",  std::to_string(settings_.timeLimit),
                                                  "--planner",     settings_.planner,
                                                  "--batch",       std::to_string(settings_.batch),
                                                  "--format",      settings_.format,
                                                  "--clock",       settings_.clock};
            if (!settings_.priorityAfter.empty())
                arguments.insert(arguments.end(), {"--priority-after", settings_.priorityAfter});
            if (settings_.shortcut)
                arguments.push_back("--shortcut");
            if (settings_.shortcut && !settings_.shortcutCost.empty())
                arguments.insert(arguments.end(), {"--shortcut-cost", settings_.shortcutCost});
            const std::string out = outputOf(index, "out").string();
            const std::string err = outputOf(index, "err").string();
            std::cout.flush();
            std::cerr.flush();
            const pid_t pid = ::fork();
            if (pid < 0)
                throw std::runtime_error("fork failed");
            if (pid == 0)
            {
                // Child: only async-signal-safe work from here on.
                if (settings_.memoryLimitMb > 0.0)
                {
                    const auto bytes = static_cast<rlim_t>(settings_.memoryLimitMb * 1024.0 * 1024.0);
                    rlimit limit{bytes, bytes};
                    ::setrlimit(RLIMIT_AS, &limit);
                }
                if (!std::freopen(out.c_str(), "w", stdout) || !std::freopen(err.c_str(), "w", stderr) ||
                    !std::freopen("/dev/null", "r", stdin))
                    ::_exit(127);
                std::vector<char *> argv;
                for (auto &argument : arguments)
                    argv.push_back(argument.data());
                argv.push_back(nullptr);
                ::execv(settings_.pushr.c_str(), argv.data());
                ::_exit(127);
            }
            running_[pid] = {index, std::chrono::steady_clock::now()};
        }

        void killOverdue()
        {
            // The planners honour the time limit themselves; this only guards against a hang (a CPU-time
            // limit may take many times as long on a loaded machine).
            const double grace = (settings_.clock == "cpu" ? 20.0 : 1.5) * settings_.timeLimit + 30.0;
            for (auto &[pid, child] : running_)
            {
                const double elapsed =
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - child.started).count();
                if (!child.killed && elapsed > grace)
                {
                    ::kill(pid, SIGKILL);
                    child.killed = true;
                }
            }
        }

        /** Records a finished child's outcome; returns its instance index. */
        std::size_t collect(pid_t pid, int status, const rusage &usage)
        {
            const Child child = running_.at(pid);
            running_.erase(pid);
            parse(outcomes_[child.index], child, status, usage);
            return child.index;
        }

        void parse(Outcome &outcome, const Child &child, int status, const rusage &usage)
        {
            outcome.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - child.started).count();
            outcome.peakMb = static_cast<double>(usage.ru_maxrss) / 1024.0;  // Linux reports KiB
            const std::string out = readAll(outputOf(child.index, "out"));
            const std::string err = readAll(outputOf(child.index, "err"));
            fs::remove(outputOf(child.index, "out"));
            fs::remove(outputOf(child.index, "err"));
            if (!WIFEXITED(status))
            {
                outcome.status = child.killed ? "killed" : "crashed";
                outcome.message = "signal " + std::to_string(WIFSIGNALED(status) ? WTERMSIG(status) : 0);
                return;
            }
            outcome.exitCode = WEXITSTATUS(status);
            nlohmann::json result;
            try
            {
                result = nlohmann::json::parse(lastLine(out));
            }
            catch (const nlohmann::json::exception &)
            {
                outcome.status = "crashed";
                outcome.message = lastLine(err);
                return;
            }
            const std::string planned = result.value("status", std::string("unknown"));
            outcome.message = result.value("message", lastLine(err));
            outcome.wallRuntime = result.value("runtime_s", 0.0);
            outcome.cpuRuntime = result.value("search_cpu_s", 0.0);
            outcome.runtime = settings_.clock == "cpu" ? outcome.cpuRuntime : outcome.wallRuntime;
            outcome.validated = result.value("validated", false);
            if (planned == "input_error")
            {
                outcome.status = "input error";
                outcome.message = result["error"].value("message", lastLine(err));
                return;
            }
            if (planned == "solved" && !outcome.validated)
            {
                outcome.status = "invalid plan";
                outcome.validatorFailure = true;
                if (result.contains("violations") && !result["violations"].empty())
                    outcome.message = result["violations"].front().get<std::string>();
                return;
            }
            if (planned == "solved" && outcome.exitCode != 0)
            {
                outcome.status = "crashed";  // solved and validated but the file could not be written, say
                outcome.message = lastLine(err);
                return;
            }
            outcome.status = planned;
            if (outcome.validated)
            {
                outcome.makespan = result.value("makespan", 0.0);
                outcome.flowtime = result.value("flowtime", 0.0);
                outcome.cost = result.value("cost", 0.0);
                outcome.makespanBefore = outcome.makespan;
                outcome.flowtimeBefore = outcome.flowtime;
                if (result.contains("shortcut"))
                {
                    const nlohmann::json &pass = result["shortcut"];
                    outcome.makespanBefore = pass.value("makespan_before", outcome.makespan);
                    outcome.flowtimeBefore = pass.value("flowtime_before", outcome.flowtime);
                    outcome.shortcutSeconds = pass.value("seconds", 0.0);
                    outcome.shortcuts = pass.value("accepted", std::size_t{0});
                }
            }
            if (outcome.exitCode == 4 || outcome.exitCode == 1)
                outcome.message = lastLine(err);
        }

        void report(const Outcome &outcome, std::size_t finished) const
        {
            std::cerr << "[" << finished << "/" << outcomes_.size() << "] " << outcome.path << ": " << outcome.status;
            if (outcome.validated)
                std::cerr << " in " << fixed(outcome.runtime, 2) << " s, makespan " << fixed(outcome.makespan, 1);
            else if (outcome.status == "timeout" || outcome.status == "infeasible")
                std::cerr << " after " << fixed(outcome.runtime, 1) << " s";
            std::cerr << ", " << fixed(outcome.peakMb, 0) << " MB";
            if (outcome.validatorFailure)
                std::cerr << "  <<< VALIDATOR FAILURE: " << outcome.message;
            else if (!outcome.validated && !outcome.message.empty())
                std::cerr << " (" << outcome.message << ")";
            std::cerr << std::endl;
        }

        Settings settings_;
        std::vector<Outcome> outcomes_;
        fs::path scratch_;
        std::map<pid_t, Child> running_;
    };
}  // namespace

namespace
{
    std::vector<Outcome> findInstances(const Settings &settings)
    {
        if (!fs::is_directory(settings.folder))
            throw std::runtime_error(settings.folder + ": not a folder");
        const std::regex filter(settings.filter.empty() ? std::string(".") : settings.filter);
        std::vector<Outcome> outcomes;
        for (const auto &entry : fs::recursive_directory_iterator(settings.folder))
        {
            if (!entry.is_regular_file() || entry.path().extension() != ".yaml")
                continue;
            const std::string relative = fs::relative(entry.path(), settings.folder).string();
            if (!std::regex_search(relative, filter))
                continue;
            Outcome outcome;
            outcome.path = relative;
            outcome.group = groupOf(relative);
            outcomes.push_back(outcome);
        }
        // Natural order within a group: ex2 before ex10.
        auto exampleNumber = [](const std::string &path)
        {
            std::smatch match;
            return std::regex_search(path, match, std::regex(R"(_ex(\d+)\.yaml$)")) ? std::stoi(match[1]) : -1;
        };
        std::sort(outcomes.begin(), outcomes.end(),
                  [&](const Outcome &a, const Outcome &b)
                  {
                      if (a.group < b.group || b.group < a.group)
                          return a.group < b.group;
                      return std::make_pair(exampleNumber(a.path), a.path) <
                             std::make_pair(exampleNumber(b.path), b.path);
                  });
        return outcomes;
    }

    void printSummary(const Settings &settings, const std::vector<Outcome> &outcomes)
    {
        std::map<Group, std::vector<const Outcome *>> groups;
        for (const Outcome &outcome : outcomes)
            groups[outcome.group].push_back(&outcome);

        std::cout << "\nCL-CBS suite: planner " << settings.planner
                  << (settings.shortcut
                          ? " + shortcut" + (settings.shortcutCost.empty() ? std::string()
                                                                           : " (cost " + settings.shortcutCost + ")")
                          : std::string())
                  << ", batch "
                  << (settings.batch == 0 ? std::string("off (all agents jointly)") : std::to_string(settings.batch))
                  << ", time limit " << settings.timeLimit << " s (" << settings.clock << " clock), " << outcomes.size()
                  << " instances\n"
                  << "success = validated plans only; runtimes, makespan and flowtime over the solved instances "
                     "(makespan and flowtime in the original's units, steps * 2.118); peak memory over all\n\n";
        std::cout << "| map | agents | kind | n | success | median s | max s | median makespan | median flowtime | "
                     "peak MB | validator failures |\n"
                  << "|---|---|---|---|---|---|---|---|---|---|---|\n";
        std::size_t solved = 0;
        std::size_t failures = 0;
        double peak = 0.0;
        for (const auto &[group, members] : groups)
        {
            std::vector<double> runtimes, makespans, flowtimes;
            double groupPeak = 0.0;
            std::size_t groupFailures = 0;
            for (const Outcome *outcome : members)
            {
                groupPeak = std::max(groupPeak, outcome->peakMb);
                groupFailures += outcome->validatorFailure ? 1 : 0;
                if (!outcome->validated)
                    continue;
                runtimes.push_back(outcome->runtime);
                makespans.push_back(outcome->makespan);
                flowtimes.push_back(outcome->flowtime);
            }
            solved += runtimes.size();
            failures += groupFailures;
            peak = std::max(peak, groupPeak);
            const double maxRuntime =
                runtimes.empty() ? std::nan("") : *std::max_element(runtimes.begin(), runtimes.end());
            std::cout << "| " << group.map() << " | " << group.agents << " | " << group.kind << " | " << members.size()
                      << " | " << fixed(static_cast<double>(runtimes.size()) / static_cast<double>(members.size()), 2)
                      << " | " << fixed(median(runtimes), 2) << " | " << fixed(maxRuntime, 2) << " | "
                      << fixed(median(makespans), 1) << " | " << fixed(median(flowtimes), 1) << " | "
                      << fixed(groupPeak, 0) << " | "
                      << (groupFailures == 0 ? std::string("0") : "**" + std::to_string(groupFailures) + "**")
                      << " |\n";
        }
        std::cout << "\ntotal: " << solved << "/" << outcomes.size() << " solved and validated ("
                  << fixed(static_cast<double>(solved) / static_cast<double>(outcomes.size()), 3) << "), peak memory "
                  << fixed(peak, 0) << " MB, " << failures << " validator failures\n";
        std::map<std::string, std::pair<std::size_t, std::size_t>> byKind;  // kind -> (validated, all)
        for (const Outcome &outcome : outcomes)
        {
            auto &[validated, all] = byKind[outcome.group.kind];
            validated += outcome.validated ? 1 : 0;
            ++all;
        }
        if (settings.shortcut)
        {
            // Over the validated plans: the search's plan against the shortened one.
            std::vector<double> makespanBefore, makespanAfter, flowtimeBefore, flowtimeAfter, seconds;
            std::size_t shortcuts = 0;
            for (const Outcome &outcome : outcomes)
                if (outcome.validated)
                {
                    makespanBefore.push_back(outcome.makespanBefore);
                    makespanAfter.push_back(outcome.makespan);
                    flowtimeBefore.push_back(outcome.flowtimeBefore);
                    flowtimeAfter.push_back(outcome.flowtime);
                    seconds.push_back(outcome.shortcutSeconds);
                    shortcuts += outcome.shortcuts;
                }
            auto mean = [](const std::vector<double> &values)
            {
                return values.empty()
                           ? std::nan("")
                           : std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
            };
            const double maxSeconds =
                seconds.empty() ? std::nan("") : *std::max_element(seconds.begin(), seconds.end());
            std::cout << "shortcut over " << makespanAfter.size() << " validated plans (" << shortcuts
                      << " shortcuts): makespan mean " << fixed(mean(makespanBefore), 2) << " -> "
                      << fixed(mean(makespanAfter), 2) << ", median " << fixed(median(makespanBefore), 2) << " -> "
                      << fixed(median(makespanAfter), 2) << "; flowtime mean " << fixed(mean(flowtimeBefore), 2)
                      << " -> " << fixed(mean(flowtimeAfter), 2) << ", median " << fixed(median(flowtimeBefore), 2)
                      << " -> " << fixed(median(flowtimeAfter), 2) << "; pass seconds median "
                      << fixed(median(seconds), 3) << ", max " << fixed(maxSeconds, 3) << "\n";
        }
        std::cout << "by kind:";
        for (const auto &[kind, counts] : byKind)
            std::cout << " " << kind << " " << counts.first << "/" << counts.second << " ("
                      << fixed(static_cast<double>(counts.first) / static_cast<double>(counts.second), 3) << ");";
        std::cout << "\n";
        std::map<std::string, std::size_t> byStatus;
        for (const Outcome &outcome : outcomes)
            ++byStatus[outcome.status];
        std::cout << "outcomes:";
        for (const auto &[status, count] : byStatus)
            std::cout << " " << status << " " << count << ";";
        std::cout << "\n";
        if (failures > 0)
        {
            std::cout << "\n!!! " << failures << " PLANS FAILED VALIDATION (the planner returned an invalid plan):\n";
            for (const Outcome &outcome : outcomes)
                if (outcome.validatorFailure)
                    std::cout << "!!!   " << outcome.path << ": " << outcome.message << "\n";
            std::cerr << "clcbs_suite: " << failures << " VALIDATOR FAILURES, see the summary\n";
        }
    }

    void writeCsv(const Settings &settings, const std::vector<Outcome> &outcomes)
    {
        ompl_pushr::AtomicFileWriter writer(settings.csv);
        std::ostream &out = writer.stream();
        out << "instance,map,agents,kind,planner,batch,time_limit_s,status,validated,validator_failure,runtime_s,"
               "search_wall_s,search_cpu_s,wall_s,makespan,flowtime,cost,peak_mb,exit_code,shortcut,makespan_before_"
               "shortcut,"
               "flowtime_before_shortcut,shortcut_s,shortcuts,message\n";
        out << std::setprecision(10);
        for (const Outcome &outcome : outcomes)
            out << csvField(outcome.path) << "," << outcome.group.map() << "," << outcome.group.agents << ","
                << csvField(outcome.group.kind) << "," << settings.planner << "," << settings.batch << ","
                << settings.timeLimit << "," << outcome.status << "," << (outcome.validated ? 1 : 0) << ","
                << (outcome.validatorFailure ? 1 : 0) << "," << outcome.runtime << "," << outcome.wallRuntime << ","
                << outcome.cpuRuntime << "," << outcome.wall << "," << outcome.makespan << "," << outcome.flowtime
                << "," << outcome.cost << "," << outcome.peakMb << "," << outcome.exitCode << ","
                << (settings.shortcut ? 1 : 0) << "," << outcome.makespanBefore << "," << outcome.flowtimeBefore << ","
                << outcome.shortcutSeconds << "," << outcome.shortcuts << "," << csvField(outcome.message) << "\n";
        writer.commit();
    }
}  // namespace

int main(int argc, char **argv)
{
    Settings settings;
    po::options_description options(
        "usage: clcbs_suite [FOLDER] [options]\n\n"
        "Runs `pushr clcbs --json` on every *.yaml below FOLDER (default: the bundled CL-CBS benchmark, "
        "benchmarks/data/clcbs; or a CSDO checkout's benchmark/ folder), one process per instance, and summarises "
        "per map size x agent count x kind (empty, obstacle, room: the innermost other folder)");
    options.add_options()("help,h", "show this help")(
        "folder",
        po::value<std::string>(&settings.folder)->default_value(OMPL_PUSHR_SOURCE_DIR "/benchmarks/data/clcbs"),
        "instance folder, searched recursively")(
        "time-limit", cli::number(&settings.timeLimit, cli::Range<double>::seconds(limits::kUnlimitedTime)),
        "seconds per instance")(
        "jobs,j", cli::number(&settings.jobs, cli::Range<unsigned>::between(1, limits::kMaxJobs)),
        "instances run in parallel")("planner", cli::choice(&settings.planner, {"clcbs", "pp"}), "clcbs or pp")(
        "batch", cli::number(&settings.batch, cli::Range<unsigned>::between(0, limits::kMaxRobots)),
        "CL-CBS batch size (0 = all agents jointly)")("format",
                                                      cli::choice(&settings.format, {"auto", "clcbs", "csdo"}),
                                                      "instance convention passed to pushr clcbs: auto, clcbs or csdo")(
        "priority-after", po::value<std::string>(&settings.priorityAfter),
        "passed to pushr clcbs: constraint-tree expansions of a batch before a priority-based search takes over "
        "(0 = never; default: pushr's)")(
        "shortcut", po::bool_switch(&settings.shortcut),
        "passed to pushr clcbs: shorten every plan after the search (MultiRobotShortcutter); the summary then "
        "compares makespan and flowtime before and after")(
        "shortcut-cost", cli::choice(&settings.shortcutCost, {"keep", "any"}),
        "passed to pushr clcbs with --shortcut: keep every car's search cost from rising (keep, pushr's default) or "
        "not (any)")("clock", cli::choice(&settings.clock, {"wall", "cpu"}),
                     "what the time limit and the runtimes count: wall-clock seconds, or each instance's CPU seconds "
                     "(fair comparisons on a machine shared with other work)")(
        "filter", po::value<std::string>(&settings.filter),
        "regular expression searched in the path relative to FOLDER, e.g. '_ex[0-2]\\.yaml$'")(
        "csv", po::value<std::string>(&settings.csv), "write one row per instance to this CSV file")(
        "memory-limit", cli::number(&settings.memoryLimitMb, cli::Range<double>::atLeast(0.0)),
        "address-space limit per instance in MB (0 = none); protects the machine from a runaway search")(
        "pushr", po::value<std::string>(&settings.pushr)->default_value(OMPL_PUSHR_PUSHR_EXECUTABLE),
        "the pushr executable");
    po::positional_options_description positional;
    positional.add("folder", 1);
    try
    {
        po::variables_map values;
        po::store(po::command_line_parser(argc, argv).options(options).positional(positional).run(), values);
        if (values.count("help") != 0)
        {
            std::cout << options << "\n";
            return 0;
        }
        po::notify(values);
        settings.jobs = cli::usableJobs(settings.jobs, "clcbs_suite");
    }
    catch (const po::error &e)
    {
        std::cerr << "clcbs_suite: " << e.what() << "\n";
        return 2;
    }

    try
    {
        std::vector<Outcome> outcomes = findInstances(settings);
        if (outcomes.empty())
        {
            std::cerr << "clcbs_suite: no instances match\n";
            return 1;
        }
        std::cerr << "clcbs_suite: " << outcomes.size() << " instances, " << settings.jobs << " at a time\n";
        outcomes = SuiteRunner(settings, std::move(outcomes)).run();
        printSummary(settings, outcomes);
        if (!settings.csv.empty())
            writeCsv(settings, outcomes);
        const bool anyFailure = std::any_of(outcomes.begin(), outcomes.end(),
                                            [](const Outcome &outcome) { return outcome.validatorFailure; });
        return anyFailure ? 4 : 0;
    }
    catch (const std::exception &e)
    {
        std::cerr << "clcbs_suite: error: " << e.what() << "\n";
        return 1;
    }
}
