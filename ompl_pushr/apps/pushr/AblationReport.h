#ifndef OMPL_PUSHR_APPS_PUSHR_ABLATION_REPORT_H
#define OMPL_PUSHR_APPS_PUSHR_ABLATION_REPORT_H

#include <map>
#include <string>
#include <tuple>
#include <vector>

#include <nlohmann/json.hpp>

#include "ompl_pushr/ablation/AblationStudy.h"

// The files of `pushr ablation`: what a study (or a shard of one) writes into its --out folder, and how
// shards are read back to be merged. Every file is a function of the trials alone (no timings), so that
// merged shards and a single run with the same seed write the same bytes.
namespace ompl_pushr::cli
{
    /** \brief What identifies a study: its settings, scenario and algorithm lists (study.json). */
    struct AblationStudyInfo
    {
        std::uint64_t seed{1};
        std::size_t trials{0};
        double perturbRadius{0.05};
        double timePerRound{50.0};  ///< trial budget per assignment round, s (0 = each algorithm's own)
        std::string manualAssignment;
        std::size_t shardIndex{0};  ///< 0-based
        std::size_t shardCount{1};
        std::vector<std::string> scenarios;                  ///< file stems, in table order
        std::vector<std::string> algorithms;                 ///< names, in table order
        std::map<std::string, std::string> algorithmLabels;  ///< name -> paper label
        double runtime{0.0};

        nlohmann::json toJson() const;
        /** \brief Throws InputError naming \e path on a malformed file. */
        static AblationStudyInfo fromJson(const nlohmann::json &json, const std::string &path);
    };

    /** \brief The paper's Tables I-III (data/paper/paper-tables.csv): (metric, algorithm label, paper
        scenario) -> value; absent = N/A. */
    using PaperTables = std::map<std::tuple<std::string, std::string, std::string>, double>;

    /** \brief Reads the paper's tables; throws InputError on a malformed file. */
    PaperTables readPaperTables(const std::string &path);

    /** \brief One row per trial: scenario, algorithm, trial, seed, success, collision, timeout, crashed,
        makespan_s, min_distance_m, worst_block_error_m, message (doubles exact, %.17g). */
    std::string trialsCsv(const std::vector<AblationTrial> &trials);

    /** \brief Parses trialsCsv(); throws InputError naming \e path and the line. */
    std::vector<AblationTrial> parseTrialsCsv(const std::string &text, const std::string &path);

    /** \brief The long format: scenario, algorithm, trials, success_rate, makespan_mean_s, makespan_std_s,
        min_distance_mean_m, min_distance_std_m (empty where undefined). */
    std::string resultsCsv(const std::vector<AblationCell> &cells);

    /** \brief Tables I, II, III as (file name, content) pairs: table1_success.{md,csv},
        table2_makespan.{md,csv}, table3_min_distance.{md,csv}, ours beside the paper's. */
    std::vector<std::pair<std::string, std::string>> ablationTables(const std::vector<AblationCell> &cells,
                                                                    const AblationStudyInfo &info,
                                                                    const PaperTables &paper);
}  // namespace ompl_pushr::cli

#endif
