// pushr ablation: the paper's ablation study (Sec. V-A, Tables I-III, Figs. 5-7): every registered
// algorithm on every scenario of a folder, N trials each with perturbed starts; or the merge of shards.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <set>
#include <sstream>

#include <boost/program_options.hpp>

#include "AblationReport.h"
#include "CliSupport.h"
#include "Commands.h"
#include "PipelineSupport.h"
#include "ompl_pushr/ablation/AlgorithmRegistry.h"
#include "ompl_pushr/io/InputError.h"
#include "ompl_pushr/io/InputFile.h"
#include "ompl_pushr/io/PlanSvg.h"
#include "ompl_pushr/io/ScenarioLoader.h"

namespace fs = std::filesystem;
namespace po = boost::program_options;

namespace ompl_pushr::cli
{
    namespace
    {
        /** The scenario files of a folder, in the paper's table order where the names are known. */
        std::vector<Scenario> loadScenarioFolder(const std::string &folder)
        {
            if (!fs::is_directory(folder))
                throw InputError(folder, "SCENARIO_DIR", "is not a folder");
            std::vector<std::string> files;
            for (const fs::directory_entry &entry : fs::directory_iterator(folder))
            {
                const std::string extension = entry.path().extension().string();
                if (entry.is_regular_file() && (extension == ".yaml" || extension == ".yml"))
                    files.push_back(entry.path().string());
            }
            if (files.empty())
                throw InputError(folder, "SCENARIO_DIR", "holds no scenario files (*.yaml, *.yml)");
            std::vector<Scenario> scenarios;
            for (const std::string &file : files)
                scenarios.push_back(loadScenario(file));
            std::sort(scenarios.begin(), scenarios.end(),
                      [](const Scenario &a, const Scenario &b)
                      {
                          const std::string pa = paperScenarioName(a.name), pb = paperScenarioName(b.name);
                          return std::make_tuple(pa.empty(), pa, a.name) < std::make_tuple(pb.empty(), pb, b.name);
                      });
            for (std::size_t s = 1; s < scenarios.size(); ++s)
                if (scenarios[s].name == scenarios[s - 1].name)
                    throw InputError(scenarios[s].sourcePath, "name", "is the name of another scenario of the folder",
                                     scenarios[s].name);
            return scenarios;
        }

        /** "K/N" -> (K - 1, N); a usage error otherwise. */
        std::pair<std::size_t, std::size_t> parseShard(const std::string &text)
        {
            const std::size_t slash = text.find('/');
            const auto number = [&](const std::string &part)
            {
                if (part.empty() || part.size() > 6 || part.find_first_not_of("0123456789") != std::string::npos)
                    throw po::invalid_option_value("--shard " + text + " (expected K/N, 1 <= K <= N)");
                return static_cast<std::size_t>(std::stoul(part));
            };
            if (slash == std::string::npos)
                throw po::invalid_option_value("--shard " + text + " (expected K/N, 1 <= K <= N)");
            const std::size_t k = number(text.substr(0, slash)), n = number(text.substr(slash + 1));
            if (k < 1 || k > n)
                throw po::invalid_option_value("--shard " + text + " (expected K/N, 1 <= K <= N)");
            return {k - 1, n};
        }

        std::vector<AblationAlgorithmPtr> selectAlgorithms(const AlgorithmRegistry &registry, const std::string &list)
        {
            if (list == "all")
                return registry.algorithms();
            std::vector<AblationAlgorithmPtr> chosen;
            std::stringstream in(list);
            std::string name;
            while (std::getline(in, name, ','))
            {
                const AblationAlgorithmPtr algorithm = registry.find(name);
                if (!algorithm)
                {
                    std::string known;
                    for (const std::string &n : registry.names())
                        known += (known.empty() ? "" : ", ") + n;
                    throw po::invalid_option_value("--algorithms " + name + " (known: " + known + ", or all)");
                }
                if (std::find(chosen.begin(), chosen.end(), algorithm) == chosen.end())
                    chosen.push_back(algorithm);
            }
            if (chosen.empty())
                throw po::invalid_option_value("--algorithms " + list);
            return chosen;
        }

        std::string paperTablesPath()
        {
            return (fs::path(bundledScenarioDir()).parent_path() / "paper" / "paper-tables.csv").string();
        }

        /** The paper's Fig. 7: TA cost against CL-CBS makespan, one dot per assignment. */
        std::string assignmentScatterSvg(const std::vector<AssignmentMakespan> &points, const std::string &title)
        {
            double minX = INFINITY, maxX = -INFINITY, minY = INFINITY, maxY = -INFINITY;
            for (const AssignmentMakespan &p : points)
            {
                minX = std::min(minX, p.cost);
                maxX = std::max(maxX, p.cost);
                if (std::isfinite(p.makespan))
                {
                    minY = std::min(minY, p.makespan);
                    maxY = std::max(maxY, p.makespan);
                }
            }
            if (!std::isfinite(minY))
                minY = 0.0, maxY = 1.0;
            const double width = 640, height = 420, left = 70, right = 20, top = 40, bottom = 60;
            const double spanX = std::max(1e-9, maxX - minX), spanY = std::max(1e-9, maxY - minY);
            const auto px = [&](double x) { return left + (x - minX) / spanX * (width - left - right); };
            const auto py = [&](double y) { return height - bottom - (y - minY) / spanY * (height - top - bottom); };
            std::ostringstream svg;
            svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
                << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
                << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
                << "<text x=\"" << width / 2 << "\" y=\"22\" text-anchor=\"middle\" font-size=\"14\">" << title
                << "</text>\n"
                << "<line x1=\"" << left << "\" y1=\"" << height - bottom << "\" x2=\"" << width - right << "\" y2=\""
                << height - bottom << "\" stroke=\"black\"/>\n"
                << "<line x1=\"" << left << "\" y1=\"" << top << "\" x2=\"" << left << "\" y2=\"" << height - bottom
                << "\" stroke=\"black\"/>\n"
                << "<text x=\"" << width / 2 << "\" y=\"" << height - 20
                << "\" text-anchor=\"middle\">TA cost (grid steps)</text>\n"
                << "<text x=\"18\" y=\"" << height / 2 << "\" text-anchor=\"middle\" transform=\"rotate(-90 18 "
                << height / 2 << ")\">CL-CBS makespan (s)</text>\n";
            for (int tick = 0; tick <= 4; ++tick)
            {
                const double x = minX + spanX * tick / 4.0, y = minY + spanY * tick / 4.0;
                svg << "<text x=\"" << px(x) << "\" y=\"" << height - bottom + 16 << "\" text-anchor=\"middle\">"
                    << figureText(x) << "</text>\n"
                    << "<text x=\"" << left - 6 << "\" y=\"" << py(y) + 4 << "\" text-anchor=\"end\">" << figureText(y)
                    << "</text>\n";
            }
            const std::size_t median = points.size() / 2;
            for (const AssignmentMakespan &p : points)
            {
                const bool failed = !std::isfinite(p.makespan);
                const char *colour = p.rank == 0 ? "#d62728" : p.rank == median ? "#1f77b4" : "#555555";
                svg << "<circle cx=\"" << px(p.cost) << "\" cy=\"" << (failed ? top : py(p.makespan)) << "\" r=\""
                    << (p.rank == 0 || p.rank == median ? 6 : 4) << "\" fill=\"" << (failed ? "none" : colour)
                    << "\" stroke=\"" << colour << "\"><title>rank " << p.rank + 1 << ": cost " << p.cost
                    << ", makespan " << (failed ? std::string("failed") : figureText(p.makespan))
                    << "</title></circle>\n";
            }
            svg << "<text x=\"" << width - right << "\" y=\"" << top << "\" text-anchor=\"end\" fill=\"#d62728\">"
                << "cheapest (optimal TA)</text>\n<text x=\"" << width - right << "\" y=\"" << top + 16
                << "\" text-anchor=\"end\" fill=\"#1f77b4\">median (manual TA)</text>\n</svg>\n";
            return svg.str();
        }

        /** Writes the study's files into \e out: trials.csv, results.csv, Tables I-III, study.json. */
        void writeStudy(const std::string &out, const AblationStudyInfo &info, const std::vector<AblationTrial> &trials)
        {
            fs::create_directories(out);
            const std::vector<AblationCell> cells = summarizeAblation(trials, info.scenarios, info.algorithms);
            const PaperTables paper = readPaperTables(paperTablesPath());
            writeOutput(out + "/trials.csv", "--out", trialsCsv(trials));
            writeOutput(out + "/results.csv", "--out", resultsCsv(cells));
            for (const auto &[name, content] : ablationTables(cells, info, paper))
                writeOutput(out + "/" + name, "--out", content);
            writeOutput(out + "/study.json", "--out", info.toJson().dump(2) + "\n");
        }

        void writeFigures(const std::string &out, const std::vector<Scenario> &scenarios, const AblationRun &run,
                          const AblationOptions &options)
        {
            fs::create_directories(out + "/figures");
            for (const Scenario &scenario : scenarios)
            {
                const auto found = run.prepared.find({scenario.name, "pushr"});
                if (found == run.prepared.end() || !found->second.plan || !found->second.plan->solved())
                    continue;
                writeOutput(out + "/figures/plan_" + scenario.name + ".svg", "--out",
                            renderPlanSvg(scenario, *found->second.plan));
            }
            if (options.shardIndex != 0)
                return;
            for (const Scenario &scenario : scenarios)
            {
                if (paperScenarioName(scenario.name) != "S4.b")
                    continue;
                if (options.log)
                    options.log("Fig. 7: planning every assignment of " + scenario.name);
                const std::vector<AssignmentMakespan> points =
                    assignmentMakespans(scenario, options.context.planner, options.jobs);
                std::ostringstream csv;
                csv << "rank,ta_cost,makespan_s\n";
                for (const AssignmentMakespan &p : points)
                    csv << p.rank + 1 << "," << p.cost << ","
                        << (std::isfinite(p.makespan) ? figureText(p.makespan) : std::string()) << "\n";
                writeOutput(out + "/figures/fig7_" + scenario.name + ".csv", "--out", csv.str());
                writeOutput(out + "/figures/fig7_" + scenario.name + ".svg", "--out",
                            assignmentScatterSvg(points, "Fig. 7: every assignment of S4.b (" + scenario.name + ")"));
            }
        }

        /** Reads the shard folders, checks they form one complete study, and writes it into \e out. */
        int mergeShards(const std::vector<std::string> &folders, const std::string &out)
        {
            std::vector<AblationStudyInfo> infos;
            std::vector<AblationTrial> trials;
            for (const std::string &folder : folders)
            {
                const std::string studyPath = folder + "/study.json";
                nlohmann::json json;
                try
                {
                    json = nlohmann::json::parse(readInputFile(studyPath, "a shard's study.json"));
                }
                catch (const nlohmann::json::parse_error &e)
                {
                    throw InputError(studyPath, "study.json", std::string("is not JSON: ") + e.what());
                }
                infos.push_back(AblationStudyInfo::fromJson(json, studyPath));
                const std::string trialsPath = folder + "/trials.csv";
                for (AblationTrial &trial : parseTrialsCsv(readInputFile(trialsPath, "a shard's trials"), trialsPath))
                    trials.push_back(std::move(trial));
            }
            const AblationStudyInfo &first = infos.front();
            std::set<std::size_t> shards;
            for (std::size_t f = 0; f < infos.size(); ++f)
            {
                const AblationStudyInfo &info = infos[f];
                const std::string where = folders[f] + "/study.json";
                if (info.seed != first.seed || info.trials != first.trials ||
                    info.perturbRadius != first.perturbRadius || info.timePerRound != first.timePerRound ||
                    info.manualAssignment != first.manualAssignment || info.scenarios != first.scenarios ||
                    info.algorithms != first.algorithms || info.shardCount != first.shardCount)
                    throw InputError(where, "study", "belongs to another study than " + folders.front());
                if (!shards.insert(info.shardIndex).second)
                    throw InputError(where, "shard", "is given twice", std::to_string(info.shardIndex + 1));
            }
            if (shards.size() != first.shardCount)
                throw InputError(
                    folders.front(), "shard",
                    std::to_string(shards.size()) + " of " + std::to_string(first.shardCount) + " shards given");
            std::set<std::tuple<std::string, std::string, std::size_t>> seen;
            for (const AblationTrial &trial : trials)
                if (!seen.insert({trial.scenario, trial.algorithm, trial.trial}).second)
                    throw InputError(folders.front(), "trials.csv",
                                     "trial " + std::to_string(trial.trial) + " of " + trial.algorithm + " on " +
                                         trial.scenario + " appears twice");
            const std::size_t expected = first.scenarios.size() * first.algorithms.size() * first.trials;
            if (trials.size() != expected)
                throw InputError(folders.front(), "trials.csv",
                                 "the shards hold " + std::to_string(trials.size()) + " trials, the study " +
                                     std::to_string(expected));
            std::sort(trials.begin(), trials.end(),
                      [&](const AblationTrial &a, const AblationTrial &b)
                      {
                          const auto position = [&](const AblationTrial &t)
                          {
                              const auto s = std::find(first.scenarios.begin(), first.scenarios.end(), t.scenario);
                              const auto g = std::find(first.algorithms.begin(), first.algorithms.end(), t.algorithm);
                              return std::make_tuple(s - first.scenarios.begin(), g - first.algorithms.begin(),
                                                     t.trial);
                          };
                          return position(a) < position(b);
                      });
            AblationStudyInfo merged = first;
            merged.shardIndex = 0;
            merged.shardCount = 1;
            merged.runtime = 0.0;
            for (const AblationStudyInfo &info : infos)
                merged.runtime += info.runtime;
            writeStudy(out, merged, trials);
            for (const std::string &folder : folders)
                if (fs::is_directory(folder + "/figures"))
                    for (const fs::directory_entry &entry : fs::directory_iterator(folder + "/figures"))
                    {
                        const fs::path target = fs::path(out) / "figures" / entry.path().filename();
                        if (fs::exists(target))
                            continue;
                        fs::create_directories(target.parent_path());
                        writeOutput(target.string(), "--out", readInputFile(entry.path().string(), "a figure"));
                    }
            std::cout << "merged " << folders.size() << " shards (" << trials.size() << " trials) into " << out << "\n";
            return static_cast<int>(kExitOk);
        }
    }  // namespace

    std::string figureText(double value)
    {
        std::ostringstream out;
        out.precision(4);
        out << value;
        return out.str();
    }

    int runAblation(const std::vector<std::string> &arguments)
    {
        CommandLine line(
            "ablation",
            "usage: pushr ablation SCENARIO_DIR --out DIR [--trials N] [--jobs J] [--seed S] [--shard K/N]\n"
            "       pushr ablation --merge SHARD_DIR... --out DIR\n\n"
            "The paper's ablation study (Sec. V-A): every algorithm (lc, ta-lc, gp, gp-ca, pushr) on every scenario\n"
            "file of SCENARIO_DIR, N trials each from the scenario's starts perturbed uniformly within R metres.\n"
            "Writes into DIR: results.csv (one row per scenario and algorithm), Tables I-III as Markdown and CSV\n"
            "beside the paper's values, trials.csv (one row per trial), study.json and figures/ (every scenario's\n"
            "PuSHR plan, Fig. 7 for S4.b). A trial that crashes or times out is a failed trial. With --shard K/N only\n"
            "the K-th of N disjoint slices of the trials runs; --merge combines the shard folders into the study a\n"
            "single run with the same seed writes");
        AblationOptions options;
        double timeLimit = options.context.planner.totalTimeLimit;
        std::string shard = "1/1";
        std::string algorithms = "all";
        std::string manual = "median";
        line.input("scenarios", "folder of scenario files", Presence::Optional);
        line.output("out", OutputKind::Folder, "folder the study is written into", Presence::Required);
        line.number("trials", &options.trials, Range<std::size_t>::between(1, limits::kMaxTrials),
                    "trials per scenario and algorithm");
        line.number("seed", &options.seed, Range<std::uint64_t>::atLeast(0), "study seed");
        line.jobs(&options.jobs, "worker threads");
        line.number("perturb", &options.perturbRadius, Range<double>::between(0.0, 1.0),
                    "start perturbation radius, metres");
        line.timeLimit(&timeLimit, "seconds of planning per scenario and algorithm");
        line.number("time-per-round", &options.context.timePerRound, Range<double>::between(0.0, 1e6),
                    "simulated seconds a trial may take per assignment round, for every algorithm (the original "
                    "autotest's 50); 0 = plans get their makespan plus slack, controllers without a plan 50");
        line.add()("shard", po::value<std::string>(&shard),
                   "K/N: run only the K-th of N disjoint slices of the trials");
        line.add()("merge", po::value<std::vector<std::string>>()->multitoken(),
                   "merge these shard folders (the --out folders of --shard runs) instead of running");
        line.add()("algorithms", po::value<std::string>(&algorithms),
                   "comma-separated algorithm names, or all (default)");
        line.choice("manual-assignment", &manual, {"median", "file-order"},
                    "manual TA of gp, gp-ca and lc: median = the median-ranked assignment by TA cost (the paper's), "
                    "file-order = the scenario file's own (the original scripts')");
        line.flag("no-figures", "do not write figures/");
        return runCommand(
            line, arguments,
            [&]
            {
                const std::string out = *line.text("out");
                if (line.has("merge"))
                {
                    if (line.has("scenarios"))
                        throw po::error("give either SCENARIO_DIR or --merge, not both");
                    return mergeShards(line.values()["merge"].as<std::vector<std::string>>(), out);
                }
                if (!line.has("scenarios"))
                    throw po::error("give SCENARIO_DIR (or --merge SHARD_DIR...)");
                std::tie(options.shardIndex, options.shardCount) = parseShard(shard);
                const AlgorithmRegistry registry = AlgorithmRegistry::standard();
                const std::vector<AblationAlgorithmPtr> chosen = selectAlgorithms(registry, algorithms);
                const std::vector<Scenario> scenarios = loadScenarioFolder(*line.text("scenarios"));
                // Fails on a bad tables file before any work.
                readPaperTables(paperTablesPath());

                options.context.planner.totalTimeLimit = timeLimit;
                options.context.planner.segmentTimeLimit =
                    std::min(options.context.planner.segmentTimeLimit, timeLimit);
                options.context.manualAssignment =
                    manual == "median" ? ManualAssignment::Median : ManualAssignment::FileOrder;
                options.context.plans = std::make_shared<PlanCache>();
                options.log = [](const std::string &message) { std::cerr << "pushr ablation: " << message << "\n"; };

                AblationStudyInfo info;
                info.seed = options.seed;
                info.trials = options.trials;
                info.perturbRadius = options.perturbRadius;
                info.timePerRound = options.context.timePerRound;
                info.manualAssignment = manual;
                info.shardIndex = options.shardIndex;
                info.shardCount = options.shardCount;
                for (const Scenario &scenario : scenarios)
                    info.scenarios.push_back(scenario.name);
                for (const AblationAlgorithmPtr &algorithm : chosen)
                {
                    info.algorithms.push_back(algorithm->name());
                    info.algorithmLabels[algorithm->name()] = algorithm->label();
                }
                std::cerr << "pushr ablation: " << scenarios.size() << " scenarios x " << chosen.size()
                          << " algorithms x " << options.trials << " trials, shard " << shard << ", " << options.jobs
                          << " jobs\n";
                const AblationRun run = runAblation(scenarios, chosen, options);
                info.runtime = run.runtime;
                writeStudy(out, info, run.trials);
                if (!line.has("no-figures"))
                    writeFigures(out, scenarios, run, options);
                std::cout << "pushr ablation: " << run.trials.size() << " trials in " << figureText(run.runtime)
                          << " s; wrote " << out << "/results.csv and Tables I-III\n";
                if (options.shardCount == 1)
                    std::cout << readInputFile(out + "/table1_success.md", "Table I");
                return static_cast<int>(kExitOk);
            });
    }
}  // namespace ompl_pushr::cli
