// benchmarks/pushr_stress on two tiny generated scenarios with one trial each: it runs to the end, and its
// CSVs have their columns and a cause (or success) on every row. Timings are never asserted.
#include <string>

#include <gtest/gtest.h>

#include "CliTestSupport.h"

using namespace ompl_pushr::test;

namespace
{
    std::vector<std::string> csvLines(const std::string &text)
    {
        std::vector<std::string> lines;
        std::istringstream in(text);
        for (std::string line; std::getline(in, line);)
            lines.push_back(line);
        return lines;
    }

    /** Fields of a CSV line without quoted commas (the smoke test's rows have none before the detail). */
    std::vector<std::string> fields(const std::string &line)
    {
        std::vector<std::string> cells;
        std::istringstream in(line);
        for (std::string cell; std::getline(in, cell, ',');)
            cells.push_back(cell);
        return cells;
    }

    CommandRun runStress(const std::vector<std::string> &arguments, const fs::path &scratch)
    {
        return runProgram(OMPL_PUSHR_BINARY_DIR "/bin/pushr_stress", arguments, scratch);
    }

    class StressSmoke : public PushrCommandTest
    {
    };
}  // namespace

TEST_F(StressSmoke, TwoTinyScenariosGiveOneRowPerTrialEachWithACause)
{
    const CommandRun result = runStress({"--seed",
                                         "5",
                                         "--count",
                                         "2",
                                         "--robots",
                                         "2",
                                         "--blocks",
                                         "2",
                                         "--scale",
                                         "2",
                                         "--obstacles",
                                         "0",
                                         "--width",
                                         "4",
                                         "--height",
                                         "5",
                                         "--trials",
                                         "1",
                                         "--jobs",
                                         "2",
                                         "--plan-time-limit",
                                         "30",
                                         "--trials-csv",
                                         file("trials.csv"),
                                         "--summary-csv",
                                         file("summary.csv")},
                                        directory_);
    ASSERT_EQ(result.exitCode, 0) << result.err;
    EXPECT_NE(result.err.find("[2/2"), std::string::npos) << "progress on stderr: " << result.err;
    EXPECT_NE(result.out.find("| all | 2 | 2 |"), std::string::npos) << result.out;
    EXPECT_NE(result.out.find("failure causes"), std::string::npos) << result.out;

    const std::vector<std::string> trials = csvLines(readFile(file("trials.csv")));
    ASSERT_EQ(trials.size(), 3u) << "a header and one row per trial";
    const std::vector<std::string> header = fields(trials[0]);
    const std::vector<std::string> expected = {"scenario",
                                               "robots",
                                               "blocks",
                                               "width_m",
                                               "height_m",
                                               "scale",
                                               "obstacles",
                                               "format",
                                               "plan_status",
                                               "planning_time_s",
                                               "plan_makespan_s",
                                               "trial",
                                               "trial_seed",
                                               "success",
                                               "cause",
                                               "detail",
                                               "worst_block_error_m",
                                               "blocks_off_goal",
                                               "makespan_s",
                                               "min_distance_m",
                                               "sim_duration_s",
                                               "trial_wall_s"};
    ASSERT_EQ(header, expected);
    for (std::size_t i = 1; i < trials.size(); ++i)
    {
        const std::vector<std::string> row = fields(trials[i]);
        ASSERT_GE(row.size(), 16u) << trials[i];
        EXPECT_EQ(row[0], "gen5_000" + std::to_string(i - 1));
        EXPECT_EQ(row[1], "2");
        EXPECT_EQ(row[2], "2");
        EXPECT_EQ(row[5], "2.0000");
        EXPECT_FALSE(row[14].empty()) << trials[i];
        EXPECT_EQ(row[13] == "1", row[14] == "success") << trials[i];
        if (row[13] != "1")
            EXPECT_NE(row[14], "success");
    }

    const std::vector<std::string> summary = csvLines(readFile(file("summary.csv")));
    ASSERT_EQ(summary.size(), 3u) << "a header, the one setting, and all";
    EXPECT_EQ(fields(summary[0])[0], "robots");
    EXPECT_EQ(fields(summary[0]).size(), fields(summary[1]).size());
    EXPECT_EQ(summary[2].rfind("all,all,all,all,2,2,", 0), 0u) << summary[2];
}

TEST_F(StressSmoke, ABadCommandLineExitsTwoAndAMissingFolderOne)
{
    EXPECT_EQ(runStress({"--count", "2", "--scenarios", file("none")}, directory_).exitCode, 2);
    EXPECT_EQ(runStress({"--count", "1", "--trials", "0"}, directory_).exitCode, 2);
    EXPECT_EQ(runStress({"--scenarios", file("none")}, directory_).exitCode, 1);
}
