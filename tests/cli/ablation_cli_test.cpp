// pushr ablation and pushr simulate --algorithm, end to end: files, shards and their merge, bad input.
#include <filesystem>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "CliTestSupport.h"
#include "support/TestData.h"

namespace fs = std::filesystem;
using ompl_pushr::test::CommandRun;
using ompl_pushr::test::readFile;

namespace
{
    class AblationCommand : public ompl_pushr::test::PushrCommandTest
    {
    protected:
        AblationCommand() : PushrCommandTest("ablation") {}

        /** A scenario folder holding the bundled S2.a. */
        std::string scenarios() const
        {
            const std::string folder = file("scenarios");
            fs::create_directories(folder);
            fs::copy_file(ompl_pushr::test::scenarioFile("ex1"), folder + "/ex1.yaml",
                          fs::copy_options::overwrite_existing);
            return folder;
        }

        CommandRun study(const std::string &out, const std::vector<std::string> &extra = {}) const
        {
            std::vector<std::string> arguments = {
                scenarios(), "--trials", "2", "--algorithms", "gp,ta-lc,pushr", "--seed",
                "5",         "--out",    out, "--no-figures"};
            arguments.insert(arguments.end(), extra.begin(), extra.end());
            return run(arguments);
        }
    };

    const std::vector<std::string> kStudyFiles = {
        "results.csv",        "trials.csv",          "table1_success.md",      "table1_success.csv",
        "table2_makespan.md", "table2_makespan.csv", "table3_min_distance.md", "table3_min_distance.csv"};
}  // namespace

TEST_F(AblationCommand, WritesTheResultsAndTheTablesBesideThePapers)
{
    const CommandRun result = study(file("out"));
    ASSERT_EQ(result.exitCode, 0) << result.err;
    const std::string results = readFile(file("out") + "/results.csv");
    EXPECT_EQ(results.substr(0, results.find('\n')),
              "scenario,algorithm,trials,success_rate,makespan_mean_s,makespan_std_s,min_distance_mean_m,"
              "min_distance_std_m");
    EXPECT_EQ(ompl_pushr::test::lineCount(results), 4u);
    EXPECT_NE(results.find("\nex1,gp,2,1.0000,"), std::string::npos) << results;
    EXPECT_NE(results.find("\nex1,pushr,2,1.0000,"), std::string::npos) << results;
    EXPECT_EQ(ompl_pushr::test::lineCount(readFile(file("out") + "/trials.csv")), 7u);
    const std::string table = readFile(file("out") + "/table1_success.md");
    EXPECT_NE(table.find("S2.a (ex1)"), std::string::npos);
    EXPECT_NE(table.find("| PuSHR | 1.00 (1.00) |"), std::string::npos) << table;
    EXPECT_NE(table.find("| GP | 1.00 (0.99) |"), std::string::npos) << table;
    EXPECT_NE(readFile(file("out") + "/table2_makespan.csv").find("pushr,ex1,S2.a,"), std::string::npos);
    const nlohmann::json info = nlohmann::json::parse(readFile(file("out") + "/study.json"));
    EXPECT_EQ(info["seed"], 5);
    EXPECT_EQ(info["algorithms"], (std::vector<std::string>{"gp", "ta-lc", "pushr"}));
    EXPECT_NE(result.err.find("trial 6/6"), std::string::npos) << result.err;
}

TEST_F(AblationCommand, MergedShardsEqualASingleRun)
{
    ASSERT_EQ(study(file("single")).exitCode, 0);
    ASSERT_EQ(study(file("shard1"), {"--shard", "1/2"}).exitCode, 0);
    ASSERT_EQ(study(file("shard2"), {"--shard", "2/2"}).exitCode, 0);
    EXPECT_LT(ompl_pushr::test::lineCount(readFile(file("shard1") + "/trials.csv")), 7u);
    const CommandRun merged = run({"--merge", file("shard1"), file("shard2"), "--out", file("merged")});
    ASSERT_EQ(merged.exitCode, 0) << merged.err;
    for (const std::string &name : kStudyFiles)
        EXPECT_EQ(readFile(file("merged") + "/" + name), readFile(file("single") + "/" + name)) << name;

    // An incomplete or doubled set of shards is refused, and nothing is written.
    const CommandRun missing = run({"--merge", file("shard1"), "--out", file("partial")});
    EXPECT_EQ(missing.exitCode, 1);
    EXPECT_NE(missing.err.find("1 of 2 shards"), std::string::npos) << missing.err;
    EXPECT_FALSE(fs::exists(file("partial") + "/results.csv"));
    const CommandRun twice = run({"--merge", file("shard1"), file("shard1"), "--out", file("partial")});
    EXPECT_EQ(twice.exitCode, 1);
    EXPECT_NE(twice.err.find("given twice"), std::string::npos) << twice.err;
}

TEST_F(AblationCommand, RefusesBadArguments)
{
    EXPECT_EQ(study(file("out"), {"--shard", "3/2"}).exitCode, 2);
    EXPECT_EQ(run({scenarios(), "--algorithms", "gp,nope", "--out", file("out")}).exitCode, 2);
    const CommandRun missing = run({file("no-such-folder"), "--out", file("out")});
    EXPECT_EQ(missing.exitCode, 1);
    EXPECT_NE(missing.err.find("no-such-folder"), std::string::npos) << missing.err;
    EXPECT_FALSE(fs::exists(file("out") + "/results.csv"));
}

TEST(SimulateAlgorithm, RunsOneBaselineAsTheAblationDoes)
{
    const fs::path scratch =
        fs::temp_directory_path() / ("ompl_pushr_simulate_algorithm_" + std::to_string(::getpid()));
    fs::create_directories(scratch);
    const CommandRun result = ompl_pushr::test::runPushr(
        {"simulate", ompl_pushr::test::scenarioFile("ex1"), "--algorithm", "ta-lc", "--trials", "2", "--json"},
        scratch);
    fs::remove_all(scratch);
    ASSERT_EQ(result.exitCode, 0) << result.err;
    const nlohmann::json json = nlohmann::json::parse(result.out);
    EXPECT_EQ(json["algorithm"], "ta-lc");
    EXPECT_TRUE(json["plan"].is_null());  // LC has no global plan
    EXPECT_EQ(json["trials"], 2);
    EXPECT_GE(json["success_rate"].get<double>(), 0.5);
}
