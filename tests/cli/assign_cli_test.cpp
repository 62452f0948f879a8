// `pushr assign` as a user runs it: a subprocess on PuSHR scenarios and ECBS-TA instances, its exit
// code, its JSON and the original-schema file it writes.
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include "CliTestSupport.h"

using namespace ompl_pushr::test;

namespace
{
    const std::string kInstances = ompl_pushr::test::ecbsTaInstanceDir();

    class AssignCommand : public PushrCommandTest
    {
    protected:
        AssignCommand() : PushrCommandTest("assign") {}
    };
}  // namespace

TEST_F(AssignCommand, PrintsTheOptimalAssignmentOfAScenarioAsJson)
{
    const CommandRun result = run({scenarioFile("ex6"), "--json"});
    ASSERT_EQ(result.exitCode, 0) << result.err;
    const nlohmann::json json = result.json();
    EXPECT_EQ(json["status"], "solved");
    EXPECT_EQ(json["input_format"], "pushr");
    ASSERT_EQ(json["assignment"].size(), 4u);
    // docs/original-pushr.md §4: car1 -> task3, car2 -> task1, car3 -> task4, car4 -> task2 (0-based below).
    const std::vector<std::vector<int>> expected{{2}, {0}, {3}, {1}};
    for (std::size_t i = 0; i < 4; ++i)
    {
        EXPECT_EQ(json["assignment"][i]["robot"], i);
        EXPECT_EQ(json["assignment"][i]["tasks"].get<std::vector<int>>(), expected[i]);
    }
    EXPECT_EQ(json["rounds"][0]["assignment_cost"], 68.0);
    EXPECT_GE(json["cost"].get<double>(), 68.0);
    EXPECT_LE(json["cost"].get<double>(), 1.3 * 68.0);
    EXPECT_GE(json["runtime_s"].get<double>(), 0.0);
    EXPECT_EQ(json["rounds"][0]["paths"].size(), 4u);
}

TEST_F(AssignCommand, AssignsInRoundsWhenBlocksOutnumberRobots)
{
    const CommandRun result = run({scenarioFile("ex9"), "--json", "--w", "1.0"});
    ASSERT_EQ(result.exitCode, 0) << result.err;
    const nlohmann::json json = result.json();
    EXPECT_EQ(json["rounds"].size(), 2u);
    EXPECT_EQ(json["assignment"][0]["tasks"].get<std::vector<int>>(), (std::vector<int>{0, 3}));
    EXPECT_EQ(json["assignment"][1]["tasks"].get<std::vector<int>>(), (std::vector<int>{1}));
    EXPECT_EQ(json["assignment"][2]["tasks"].get<std::vector<int>>(), (std::vector<int>{2}));
    EXPECT_EQ(json["cost"], 72.0);
}

TEST_F(AssignCommand, PrintsATextReportWithPathsAndRanking)
{
    const CommandRun result = run({scenarioFile("ex8"), "--rank"});
    ASSERT_EQ(result.exitCode, 0) << result.err;
    EXPECT_NE(result.out.find("car1 -> idle"), std::string::npos) << result.out;
    EXPECT_NE(result.out.find("car3 -> task1"), std::string::npos) << result.out;
    EXPECT_NE(result.out.find("grid paths:"), std::string::npos);
    EXPECT_NE(result.out.find("ranking: 24 assignments; cheapest 47"), std::string::npos) << result.out;
}

TEST_F(AssignCommand, SolvesAnEcbsTaInstanceAndWritesTheOriginalSchema)
{
    const std::string output = (directory_ / "solution.yaml").string();
    const CommandRun result = run({kInstances + "u_map_8by8_obst12_agents19_ex0.yaml", "--json", "--output", output});
    ASSERT_EQ(result.exitCode, 0) << result.err;
    const nlohmann::json json = result.json();
    EXPECT_EQ(json["status"], "solved");
    EXPECT_EQ(json["input_format"], "ecbs_ta");
    EXPECT_EQ(json["objective"], "original");
    EXPECT_EQ(json["assignment"].size(), 19u);
    std::set<int> goals;
    for (const auto &entry : json["assignment"])
    {
        ASSERT_EQ(entry["tasks"].size(), 1u);
        goals.insert(entry["tasks"][0].get<int>());
    }
    EXPECT_EQ(goals.size(), 19u);  // every agent its own goal
    EXPECT_LE(json["cost"].get<double>(), 1.3 * json["lower_bound"].get<double>() + 1e-9);
    const YAML::Node written = YAML::LoadFile(output);
    EXPECT_EQ(written["statistics"]["cost"].as<long>(), json["cost"].get<long>());
    EXPECT_EQ(written["schedule"].size(), 19u);
}

TEST_F(AssignCommand, BadInputIsOneLineAndExitCodeOne)
{
    const std::string bad = write("bad.yaml", "map:\n  dimensions: [4, 4]\nagents:\n- {start: [9, 9], goal: [0, 0]}\n");
    const CommandRun result = run({bad, "--json"});
    EXPECT_EQ(result.exitCode, 1);
    EXPECT_NE(result.err.find("agents[0].start"), std::string::npos) << result.err;
    EXPECT_EQ(lineCount(result.err), 1u) << result.err;
    EXPECT_EQ(run({(directory_ / "missing.yaml").string()}).exitCode, 1);
    EXPECT_EQ(run({scenarioFile("ex1"), "--w", "0.5"}).exitCode, 2);
    EXPECT_EQ(run({scenarioFile("ex1"), "--output", "x.yaml"}).exitCode, 2);
}

TEST_F(AssignCommand, UnsolvableInstanceExitsThreeWithItsStatus)
{
    // Two agents that must swap ends of a dead-end corridor.
    const std::string swap =
        write("swap.yaml",
              "map:\n  dimensions: [3, 1]\n  obstacles: []\nagents:\n- {name: a, start: [0, 0], goal: "
              "[2, 0]}\n- {name: b, start: [2, 0], goal: [0, 0]}\n");
    const CommandRun result = run({swap, "--json", "--time-limit", "1"});
    EXPECT_EQ(result.exitCode, 3) << result.err;
    const nlohmann::json json = result.json();
    EXPECT_TRUE(json["status"] == "timeout" || json["status"] == "infeasible") << json.dump();
}
