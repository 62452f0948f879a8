// `pushr generate` as a user runs it: the files it writes pass `pushr validate`, the same seed writes the
// same bytes, nothing is overwritten without --overwrite, bad options exit 2 and settings without room 3.
#include <string>

#include <gtest/gtest.h>

#include "CliTestSupport.h"

using namespace ompl_pushr::test;

namespace
{
    class GenerateCommand : public PushrCommandTest
    {
    protected:
        GenerateCommand() : PushrCommandTest("generate") {}

        std::vector<fs::path> yamlFiles(const std::string &folder) const
        {
            std::vector<fs::path> files;
            for (const auto &entry : fs::directory_iterator(folder))
                files.push_back(entry.path());
            std::sort(files.begin(), files.end());
            return files;
        }
    };
}  // namespace

TEST_F(GenerateCommand, WritesFilesThatValidateAndTheSameSeedWritesTheSameBytes)
{
    const std::string first = file("first");
    const CommandRun result = run({"--seed", "11", "--count", "6", "--out", first});
    ASSERT_EQ(result.exitCode, 0) << result.err;
    EXPECT_NE(result.out.find("wrote 6 scenarios (seed 11)"), std::string::npos) << result.out;
    const std::vector<fs::path> files = yamlFiles(first);
    ASSERT_EQ(files.size(), 6u);
    EXPECT_EQ(files.front().filename(), "gen11_0000.yaml");
    for (const fs::path &path : files)
    {
        const CommandRun validate = runPushr({"validate", path.string()}, directory_);
        EXPECT_EQ(validate.exitCode, 0) << path << ": " << validate.err;
        EXPECT_EQ(validate.err, "") << path;
        EXPECT_NE(validate.out.find("warnings    none"), std::string::npos) << validate.out;
    }

    const std::string second = file("second");
    ASSERT_EQ(run({"--count", "3", "--seed", "11", "--out", second}).exitCode, 0);
    const std::vector<fs::path> again = yamlFiles(second);
    ASSERT_EQ(again.size(), 3u);
    for (std::size_t i = 0; i < again.size(); ++i)
        EXPECT_EQ(readFile(again[i]), readFile(files[i])) << again[i] << " differs from " << files[i];
}

TEST_F(GenerateCommand, NeverOverwritesWithoutBeingAsked)
{
    const std::string folder = file("set");
    ASSERT_EQ(run({"--seed", "2", "--count", "2", "--out", folder}).exitCode, 0);
    const std::string kept = folder + "/gen2_0000.yaml";
    std::ofstream(kept) << "# mine\n";
    const CommandRun refused = run({"--seed", "2", "--count", "3", "--out", folder});
    EXPECT_EQ(refused.exitCode, 2);
    EXPECT_NE(refused.err.find("--overwrite"), std::string::npos) << refused.err;
    EXPECT_EQ(lineCount(refused.err), 1u) << refused.err;
    EXPECT_EQ(readFile(kept), "# mine\n");
    EXPECT_FALSE(fs::exists(folder + "/gen2_0002.yaml")) << "no partial output";

    EXPECT_EQ(run({"--seed", "2", "--count", "3", "--out", folder, "--overwrite"}).exitCode, 0);
    EXPECT_NE(readFile(kept), "# mine\n");
    EXPECT_TRUE(fs::exists(folder + "/gen2_0002.yaml"));
}

TEST_F(GenerateCommand, HonoursTheSettingsItIsGiven)
{
    const std::string folder = file("b");
    ASSERT_EQ(run({"--count", "3", "--out", folder, "--robots", "3", "--blocks", "2-3", "--scale", "4", "--format", "B",
                   "--obstacles", "1", "--width", "5", "--height", "6"})
                  .exitCode,
              0);
    for (const fs::path &path : yamlFiles(folder))
    {
        const CommandRun validate = runPushr({"validate", path.string(), "--json"}, directory_);
        ASSERT_EQ(validate.exitCode, 0) << validate.err;
        const nlohmann::json scenario = validate.json()["scenario"];
        EXPECT_EQ(scenario["format"], "B");
        EXPECT_EQ(scenario["robots"].size(), 3u);
        EXPECT_GE(scenario["blocks"].size(), 2u);
        EXPECT_LE(scenario["blocks"].size(), 3u);
        EXPECT_EQ(scenario["scale"], 4.0);
        EXPECT_EQ(scenario["bounds"]["max_x"], 5.0);
        EXPECT_EQ(scenario["bounds"]["max_y"], 6.0);
    }
}

TEST_F(GenerateCommand, BadOptionsExitTwoAndCrowdedSettingsExitThreeWritingNothing)
{
    for (const std::vector<std::string> &bad : {std::vector<std::string>{"--out", file("x"), "--robots", "4-2"},
                                                {"--out", file("x"), "--goal-spacing", "0.5"},
                                                {"--out", file("x"), "--scale", "3"},
                                                {"--out", file("x"), "--count", "0"},
                                                {"--out", file("x"), "--frobnicate"},
                                                {"--count", "2"}})
    {
        const CommandRun result = run(bad);
        EXPECT_EQ(result.exitCode, 2) << bad[bad.size() - 2] << " " << bad.back() << ": " << result.err;
        EXPECT_LE(lineCount(result.err), 2u) << result.err;
    }
    const CommandRun crowded = run(
        {"--out", file("x"), "--robots", "8", "--blocks", "8", "--obstacles", "20", "--width", "2", "--height", "2"});
    EXPECT_EQ(crowded.exitCode, 3) << crowded.err;
    EXPECT_NE(crowded.err.find("nothing was written"), std::string::npos) << crowded.err;
    EXPECT_FALSE(fs::exists(file("x")));
}

TEST_F(GenerateCommand, HelpStatesTheRules)
{
    const CommandRun result = run({"--help"});
    EXPECT_EQ(result.exitCode, 0);
    EXPECT_NE(result.out.find("facing straight in"), std::string::npos) << result.out;
    EXPECT_NE(result.out.find("--goal-spacing"), std::string::npos);
    EXPECT_NE(result.out.find("in any order"), std::string::npos);
}
