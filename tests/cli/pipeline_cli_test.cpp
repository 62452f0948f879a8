// `pushr plan`, `pushr simulate` and `pushr` (no arguments) as a user runs them: a subprocess, its exit
// code, stdout, stderr and the files it leaves behind.
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "CliTestSupport.h"

using namespace ompl_pushr::test;

namespace
{
    using PipelineCommands = PushrCommandTest;
}  // namespace

TEST_F(PipelineCommands, PlanWritesAValidPlanFileAndSvg)
{
    const fs::path plan = directory_ / "plan.json";
    const fs::path svg = directory_ / "plan.svg";
    const CommandRun result = run({"plan", scenarioFile("ex1"), "-o", plan.string(), "--svg", svg.string()});
    ASSERT_EQ(result.exitCode, 0) << result.err;
    EXPECT_NE(result.out.find("makespan"), std::string::npos) << result.out;
    EXPECT_NE(result.out.find("car1"), std::string::npos) << result.out;

    const nlohmann::json json = nlohmann::json::parse(readFile(plan));
    EXPECT_EQ(json["format"], "ompl_pushr.plan");
    EXPECT_EQ(json["status"], "solved");
    EXPECT_EQ(json["valid"], true);
    EXPECT_EQ(json["robots"].size(), 2u);
    EXPECT_EQ(json["segments"].size(), 5u);  // approach, final approach, push, final push, release
    EXPECT_GT(json["makespan_s"].get<double>(), 10.0);
    // The last point of each robot's trajectory is at the makespan.
    for (const auto &robot : json["robots"])
        EXPECT_DOUBLE_EQ(robot["trajectory"].back()["t"].get<double>(), json["makespan_s"].get<double>());

    const std::string picture = readFile(svg);
    EXPECT_EQ(picture.rfind("<svg", 0), 0u);
    EXPECT_NE(picture.find("</svg>"), std::string::npos);
    EXPECT_NE(picture.find("polyline"), std::string::npos);
}

TEST_F(PipelineCommands, PlanJsonHasTheDocumentedKeys)
{
    const fs::path plan = directory_ / "plan.json";
    const CommandRun result = run({"plan", scenarioFile("ex8"), "-o", plan.string(), "--json"});
    ASSERT_EQ(result.exitCode, 0) << result.err;
    const nlohmann::json json = nlohmann::json::parse(result.out);  // one object, nothing else
    for (const char *key : {"status", "planning_time_s", "makespan_s", "assignment"})
        EXPECT_TRUE(json.contains(key)) << key;
    EXPECT_EQ(json["status"], "solved");
    EXPECT_GT(json["makespan_s"].get<double>(), 0.0);
    EXPECT_EQ(json["assignment"]["source"], "ecbs-ta");
    ASSERT_EQ(json["assignment"]["robots"].size(), 4u);
    std::size_t idle = 0;
    for (const auto &robot : json["assignment"]["robots"])
        idle += robot["blocks"].empty() ? 1 : 0;
    EXPECT_EQ(idle, 1u);  // ex8: four robots, three blocks
}

TEST_F(PipelineCommands, GivenAssignmentFollowsTheFile)
{
    const fs::path plan = directory_ / "plan.json";
    const CommandRun result =
        run({"plan", scenarioFile("ex3"), "-o", plan.string(), "--assignment", "given", "--json"});
    ASSERT_EQ(result.exitCode, 0) << result.err;
    const nlohmann::json json = nlohmann::json::parse(result.out);
    EXPECT_EQ(json["assignment"]["source"], "given");
    EXPECT_EQ(json["assignment"]["robots"][1]["blocks"][0], "block2");
}

TEST_F(PipelineCommands, BadScenarioExitsOneAndLeavesNoFile)
{
    const fs::path bad = directory_ / "bad.yaml";
    std::ofstream(bad) << "num_agent: 2\nscale: [oops\n";
    const fs::path plan = directory_ / "plan.json";
    const fs::path svg = directory_ / "plan.svg";
    const CommandRun result = run({"plan", bad.string(), "-o", plan.string(), "--svg", svg.string()});
    EXPECT_EQ(result.exitCode, 1);
    EXPECT_EQ(result.out, "");
    EXPECT_EQ(lineCount(result.err), 1u) << result.err;
    EXPECT_NE(result.err.find("bad.yaml"), std::string::npos) << result.err;
    EXPECT_EQ(leftovers(), std::vector<std::string>{"bad.yaml"});

    const CommandRun missing = run({"plan", (directory_ / "missing.yaml").string(), "-o", plan.string()});
    EXPECT_EQ(missing.exitCode, 1);
    EXPECT_FALSE(fs::exists(plan));
}

TEST_F(PipelineCommands, UnwritableOutputIsAUsageErrorBeforePlanning)
{
    const CommandRun result = run({"plan", scenarioFile("ex1"), "-o", (directory_ / "no/such/dir/plan.json").string()});
    EXPECT_EQ(result.exitCode, 2) << result.err;
    EXPECT_NE(result.err.find("does not exist"), std::string::npos) << result.err;
    EXPECT_EQ(result.out, "");  // refused before any planning
}

TEST_F(PipelineCommands, BadOptionValuesAreUsageErrors)
{
    const fs::path plan = directory_ / "plan.json";
    EXPECT_EQ(run({"plan", scenarioFile("ex1"), "-o", plan.string(), "--assignment", "best"}).exitCode, 2);
    EXPECT_EQ(run({"plan", scenarioFile("ex1"), "-o", plan.string(), "--time-limit", "-1"}).exitCode, 2);
    EXPECT_EQ(run({"plan", scenarioFile("ex1")}).exitCode, 2);  // -o is required
    EXPECT_EQ(run({"simulate", scenarioFile("ex1"), "--trials", "0"}).exitCode, 2);
    EXPECT_FALSE(fs::exists(plan));
}

TEST_F(PipelineCommands, PlanningFailureExitsThreeAndLeavesNoFile)
{
    // A wall across the workspace between the robots and the blocks: no approach exists.
    std::string text = readFile(scenarioFile("ex1"));
    text += "\nobstacles: [{box: [2.0, 1.5, 0.0, 5.0, 0.1]}]\n";
    const fs::path walled = directory_ / "walled.yaml";
    std::ofstream(walled) << text;
    const fs::path plan = directory_ / "plan.json";
    for (const char *assignment : {"ta", "given"})
    {
        const CommandRun result =
            run({"plan", walled.string(), "-o", plan.string(), "--time-limit", "20", "--assignment", assignment});
        EXPECT_EQ(result.exitCode, 3) << result.err;
        EXPECT_NE(result.err.find("infeasible"), std::string::npos) << result.err;
        EXPECT_FALSE(fs::exists(plan));
        EXPECT_EQ(leftovers(), std::vector<std::string>{"walled.yaml"});
    }
}

TEST_F(PipelineCommands, TimeoutExitsThreeWithJsonStatus)
{
    const fs::path plan = directory_ / "plan.json";
    const CommandRun result = run({"plan", scenarioFile("ex3"), "-o", plan.string(), "--time-limit", "1e-9", "--json"});
    EXPECT_EQ(result.exitCode, 3) << result.err;
    const nlohmann::json json = nlohmann::json::parse(result.out);
    EXPECT_EQ(json["status"], "timeout");
    EXPECT_FALSE(fs::exists(plan));
}

TEST_F(PipelineCommands, SimulateReportsThePapersMetrics)
{
    const fs::path svg = directory_ / "run.svg";
    const CommandRun result = run({"simulate", scenarioFile("ex4"), "--trials", "3", "--jobs", "2", "--seed", "5",
                                   "--svg", svg.string(), "--json"});
    ASSERT_EQ(result.exitCode, 0) << result.err;
    const nlohmann::json json = nlohmann::json::parse(result.out);
    for (const char *key :
         {"trials", "success_rate", "makespan_mean_s", "makespan_std_s", "min_distance_mean_m", "min_distance_std_m"})
        EXPECT_TRUE(json.contains(key)) << key;
    EXPECT_EQ(json["trials"], 3);
    EXPECT_GE(json["success_rate"].get<double>(), 0.0);
    EXPECT_LE(json["success_rate"].get<double>(), 1.0);
    EXPECT_NE(result.err.find("trial 3/3"), std::string::npos) << "progress goes to stderr: " << result.err;
    EXPECT_NE(readFile(svg).find("executed"), std::string::npos);
}

TEST_F(PipelineCommands, PushrWithoutArgumentsRunsTheDefaultScenarioAndSucceeds)
{
    const CommandRun result = run({});
    EXPECT_EQ(result.exitCode, 0) << result.out << result.err;
    EXPECT_NE(result.out.find("SUCCESS"), std::string::npos) << result.out;
    EXPECT_NE(result.out.find("S4.a"), std::string::npos) << result.out;
    EXPECT_NE(result.out.find("makespan"), std::string::npos) << result.out;
    EXPECT_NE(result.out.find("min distance"), std::string::npos) << result.out;
    EXPECT_EQ(leftovers(), std::vector<std::string>{});
}
