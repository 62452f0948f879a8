#include "AblationReport.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "PipelineSupport.h"
#include "ompl_pushr/io/InputError.h"
#include "ompl_pushr/io/InputFile.h"

namespace ompl_pushr::cli
{
    namespace
    {
        std::string exact(double value)
        {
            char buffer[32];
            std::snprintf(buffer, sizeof buffer, "%.17g", value);
            return buffer;
        }

        /** A figure for the tables: fixed decimals, "" when undefined. */
        std::string figure(double value, int decimals = 4)
        {
            if (!std::isfinite(value))
                return "";
            char buffer[32];
            std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
            return buffer;
        }

        std::vector<std::string> splitCsvLine(const std::string &line)
        {
            std::vector<std::string> fields;
            std::string field;
            bool quoted = false;
            for (std::size_t i = 0; i < line.size(); ++i)
            {
                const char c = line[i];
                if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"')
                {
                    field += '"';
                    ++i;
                }
                else if (c == '"')
                    quoted = !quoted;
                else if (c == ',' && !quoted)
                {
                    fields.push_back(field);
                    field.clear();
                }
                else
                    field += c;
            }
            fields.push_back(field);
            return fields;
        }

        std::string quoteCsv(const std::string &text)
        {
            if (text.find_first_of(",\"\n") == std::string::npos)
                return text;
            std::string quoted = "\"";
            for (char c : text)
                quoted += c == '"' ? std::string("\"\"") : std::string(1, c == '\n' ? ' ' : c);
            return quoted + "\"";
        }

        double parseDouble(const std::string &text, const std::string &path, const std::string &key)
        {
            char *end = nullptr;
            const double value = std::strtod(text.c_str(), &end);
            if (text.empty() || end != text.c_str() + text.size())
                throw InputError(path, key, "is not a number", text);
            return value;
        }

        std::uint64_t parseCount(const std::string &text, const std::string &path, const std::string &key)
        {
            if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos)
                throw InputError(path, key, "is not a non-negative integer", text);
            return std::strtoull(text.c_str(), nullptr, 10);
        }

        bool parseFlag(const std::string &text, const std::string &path, const std::string &key)
        {
            if (text != "0" && text != "1")
                throw InputError(path, key, "must be 0 or 1", text);
            return text == "1";
        }

        const char *const kTrialColumns =
            "scenario,algorithm,trial,seed,success,collision,timeout,crashed,"
            "makespan_s,min_distance_m,worst_block_error_m,message";
    }  // namespace

    nlohmann::json AblationStudyInfo::toJson() const
    {
        return {{"seed", seed},
                {"trials", trials},
                {"perturb_m", perturbRadius},
                {"time_per_round_s", timePerRound},
                {"manual_assignment", manualAssignment},
                {"shard", std::to_string(shardIndex + 1) + "/" + std::to_string(shardCount)},
                {"scenarios", scenarios},
                {"algorithms", algorithms},
                {"algorithm_labels", algorithmLabels},
                {"runtime_s", runtime}};
    }

    AblationStudyInfo AblationStudyInfo::fromJson(const nlohmann::json &json, const std::string &path)
    {
        AblationStudyInfo info;
        try
        {
            info.seed = json.at("seed").get<std::uint64_t>();
            info.trials = json.at("trials").get<std::size_t>();
            info.perturbRadius = json.at("perturb_m").get<double>();
            info.timePerRound = json.at("time_per_round_s").get<double>();
            info.manualAssignment = json.at("manual_assignment").get<std::string>();
            const std::string shard = json.at("shard").get<std::string>();
            const std::size_t slash = shard.find('/');
            if (slash == std::string::npos)
                throw InputError(path, "shard", "must be K/N", shard);
            info.shardIndex = parseCount(shard.substr(0, slash), path, "shard") - 1;
            info.shardCount = parseCount(shard.substr(slash + 1), path, "shard");
            info.scenarios = json.at("scenarios").get<std::vector<std::string>>();
            info.algorithms = json.at("algorithms").get<std::vector<std::string>>();
            info.algorithmLabels = json.at("algorithm_labels").get<std::map<std::string, std::string>>();
            info.runtime = json.value("runtime_s", 0.0);
        }
        catch (const nlohmann::json::exception &e)
        {
            throw InputError(path, "study.json", std::string("is malformed: ") + e.what());
        }
        return info;
    }

    PaperTables readPaperTables(const std::string &path)
    {
        std::istringstream in(readInputFile(path, "the paper's tables"));
        std::string line;
        std::getline(in, line);
        const std::vector<std::string> header = splitCsvLine(line);
        if (header.size() < 3 || header[0] != "metric" || header[1] != "algorithm")
            throw InputError(path, "header", "must start with metric,algorithm", line);
        PaperTables tables;
        while (std::getline(in, line))
        {
            if (line.empty())
                continue;
            const std::vector<std::string> fields = splitCsvLine(line);
            if (fields.size() != header.size())
                throw InputError(
                    path, fields[0],
                    "has " + std::to_string(fields.size()) + " fields, expected " + std::to_string(header.size()));
            for (std::size_t c = 2; c < fields.size(); ++c)
                if (!fields[c].empty())
                    tables[{fields[0], fields[1], header[c]}] = parseDouble(fields[c], path, fields[0]);
        }
        return tables;
    }

    std::string trialsCsv(const std::vector<AblationTrial> &trials)
    {
        std::ostringstream out;
        out << kTrialColumns << "\n";
        for (const AblationTrial &t : trials)
            out << quoteCsv(t.scenario) << "," << quoteCsv(t.algorithm) << "," << t.trial << "," << t.seed << ","
                << t.success << "," << t.collision << "," << t.timeout << "," << t.crashed << "," << exact(t.makespan)
                << "," << exact(t.minDistance) << "," << exact(t.worstBlockError) << "," << quoteCsv(t.message) << "\n";
        return out.str();
    }

    std::vector<AblationTrial> parseTrialsCsv(const std::string &text, const std::string &path)
    {
        std::istringstream in(text);
        std::string line;
        if (!std::getline(in, line) || line != kTrialColumns)
            throw InputError(path, "header", std::string("must be ") + kTrialColumns, line);
        std::vector<AblationTrial> trials;
        std::size_t number = 1;
        while (std::getline(in, line))
        {
            ++number;
            if (line.empty())
                continue;
            const std::vector<std::string> f = splitCsvLine(line);
            const std::string where = "line " + std::to_string(number);
            if (f.size() != 12)
                throw InputError(path, where, "has " + std::to_string(f.size()) + " fields, expected 12");
            AblationTrial t;
            t.scenario = f[0];
            t.algorithm = f[1];
            t.trial = parseCount(f[2], path, where + " trial");
            t.seed = parseCount(f[3], path, where + " seed");
            t.success = parseFlag(f[4], path, where + " success");
            t.collision = parseFlag(f[5], path, where + " collision");
            t.timeout = parseFlag(f[6], path, where + " timeout");
            t.crashed = parseFlag(f[7], path, where + " crashed");
            t.makespan = parseDouble(f[8], path, where + " makespan_s");
            t.minDistance = parseDouble(f[9], path, where + " min_distance_m");
            t.worstBlockError = parseDouble(f[10], path, where + " worst_block_error_m");
            t.message = f[11];
            trials.push_back(std::move(t));
        }
        return trials;
    }

    std::string resultsCsv(const std::vector<AblationCell> &cells)
    {
        std::ostringstream out;
        out << "scenario,algorithm,trials,success_rate,makespan_mean_s,makespan_std_s,min_distance_mean_m,"
               "min_distance_std_m\n";
        for (const AblationCell &cell : cells)
        {
            const MonteCarloSummary &s = cell.summary;
            out << quoteCsv(cell.scenario) << "," << quoteCsv(cell.algorithm) << "," << s.trials << ","
                << figure(s.successRate) << "," << figure(s.makespanMean) << "," << figure(s.makespanStd) << ","
                << figure(s.minDistanceMean) << "," << figure(s.minDistanceStd) << "\n";
        }
        return out.str();
    }

    namespace
    {
        struct TableSpec
        {
            std::string file;
            std::string title;
            std::string metric;  ///< the paper's metric prefix: success_rate, makespan, min_distance
            std::string unit;    ///< "" for the rate
        };

        /** (mean, std) of a cell for a table; std NaN for the success rate. */
        std::pair<double, double> ours(const AblationCell &cell, const TableSpec &spec)
        {
            const MonteCarloSummary &s = cell.summary;
            if (spec.metric == "success_rate")
                return {s.successRate, std::nan("")};
            if (spec.metric == "makespan")
                return {s.makespanMean, s.makespanStd};
            return {s.minDistanceMean, s.minDistanceStd};
        }

        std::pair<double, double> paperValue(const PaperTables &paper, const TableSpec &spec, const std::string &label,
                                             const std::string &scenario)
        {
            const auto lookup = [&](const std::string &metric)
            {
                const auto found = paper.find({metric, label, scenario});
                return found == paper.end() ? std::nan("") : found->second;
            };
            if (spec.metric == "success_rate")
                return {lookup("success_rate"), std::nan("")};
            const std::string suffix = spec.unit == "s" ? "_s" : "_m";
            return {lookup(spec.metric + "_mean" + suffix), lookup(spec.metric + "_std" + suffix)};
        }

        std::string cellText(std::pair<double, double> value, bool rate)
        {
            if (!std::isfinite(value.first))
                return "N/A";
            return rate ? figure(value.first, 2) : figure(value.first, 2) + " ± " + figure(value.second, 2);
        }
    }  // namespace

    std::vector<std::pair<std::string, std::string>> ablationTables(const std::vector<AblationCell> &cells,
                                                                    const AblationStudyInfo &info,
                                                                    const PaperTables &paper)
    {
        const std::vector<TableSpec> specs = {
            {"table1_success", "Table I: success rate", "success_rate", ""},
            {"table2_makespan", "Table II: makespan (s), mean ± std over successful trials", "makespan", "s"},
            {"table3_min_distance", "Table III: minimum distance (m), mean ± std over successful trials",
             "min_distance", "m"}};
        std::map<std::pair<std::string, std::string>, const AblationCell *> byKey;
        for (const AblationCell &cell : cells)
            byKey[{cell.scenario, cell.algorithm}] = &cell;
        std::vector<std::pair<std::string, std::string>> files;
        for (const TableSpec &spec : specs)
        {
            const bool rate = spec.unit.empty();
            std::ostringstream md, csv;
            md << "# " << spec.title << "\n\n"
               << info.trials << " trials per cell, start perturbation " << info.perturbRadius << " m, ";
            if (info.timePerRound > 0.0)
                md << "at most " << info.timePerRound << " s per assignment round (every algorithm)";
            else
                md << "each algorithm's own time budget";
            md << ", seed " << info.seed << ", manual TA = " << info.manualAssignment
               << ". Each cell: ours (the paper's in parentheses).\n\n| algorithm |";
            for (const std::string &scenario : info.scenarios)
            {
                const std::string name = paperScenarioName(scenario);
                md << " " << (name.empty() ? scenario : name + " (" + scenario + ")") << " |";
            }
            md << "\n|---|";
            for (std::size_t s = 0; s < info.scenarios.size(); ++s)
                md << "---|";
            md << "\n";
            csv << (rate ? "algorithm,scenario,paper_scenario,ours,paper\n"
                         : "algorithm,scenario,paper_scenario,ours_mean,ours_std,paper_mean,paper_std\n");
            for (const std::string &algorithm : info.algorithms)
            {
                const auto labelFound = info.algorithmLabels.find(algorithm);
                const std::string label = labelFound == info.algorithmLabels.end() ? algorithm : labelFound->second;
                md << "| " << label << " |";
                for (const std::string &scenario : info.scenarios)
                {
                    const auto found = byKey.find({scenario, algorithm});
                    const std::pair<double, double> mine = found == byKey.end()
                                                               ? std::pair<double, double>{std::nan(""), std::nan("")}
                                                               : ours(*found->second, spec);
                    const std::string paperName = paperScenarioName(scenario);
                    const std::pair<double, double> theirs = paperValue(paper, spec, label, paperName);
                    md << " " << cellText(mine, rate) << " (" << cellText(theirs, rate) << ") |";
                    csv << quoteCsv(algorithm) << "," << quoteCsv(scenario) << "," << paperName << ","
                        << figure(mine.first);
                    if (!rate)
                        csv << "," << figure(mine.second);
                    csv << "," << figure(theirs.first);
                    if (!rate)
                        csv << "," << figure(theirs.second);
                    csv << "\n";
                }
                md << "\n";
            }
            files.emplace_back(spec.file + ".md", md.str());
            files.emplace_back(spec.file + ".csv", csv.str());
        }
        return files;
    }
}  // namespace ompl_pushr::cli
