// `pushr clcbs` as a user runs it: a subprocess on CL-CBS benchmark instances, its exit code, its
// JSON and the solution file it writes (or does not write).
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include "CliTestSupport.h"

using namespace ompl_pushr::test;

namespace
{
    const std::string kBenchmarkDir = ompl_pushr::test::clcbsInstanceDir();
    const std::string kEmpty5 = kBenchmarkDir + "/map50by50/agents5/empty/map_50by50_obst0_agents5_ex0.yaml";
    const std::string kObstacle5 = kBenchmarkDir + "/map50by50/agents5/obstacle/map_50by50_obst25_agents5_ex1.yaml";
    const std::string kLargest = kBenchmarkDir + "/map300by300/agents100/empty/map_300by300_obst0_agents100_ex0.yaml";

    class ClcbsCommand : public PushrCommandTest
    {
    protected:
        ClcbsCommand() : PushrCommandTest("clcbs") {}
    };

    /** The schedule must start at the instance's starts and end at its goals, in the file's yaw. */
    void expectScheduleMatchesInstance(const YAML::Node &solution, const std::string &instancePath)
    {
        const YAML::Node instance = YAML::LoadFile(instancePath);
        for (const auto &agent : instance["agents"])
        {
            const YAML::Node schedule = solution["schedule"][agent["name"].as<std::string>()];
            ASSERT_TRUE(schedule.IsSequence()) << agent["name"];
            ASSERT_GE(schedule.size(), 2u);
            const YAML::Node first = schedule[0];
            const YAML::Node last = schedule[schedule.size() - 1];
            EXPECT_EQ(first["t"].as<int>(), 0);
            EXPECT_EQ(last["t"].as<int>(), static_cast<int>(schedule.size()) - 1);
            for (const auto &[point, pose] :
                 {std::make_pair(first, agent["start"]), std::make_pair(last, agent["goal"])})
            {
                EXPECT_NEAR(point["x"].as<double>(), pose[0].as<double>(), 1e-3);
                EXPECT_NEAR(point["y"].as<double>(), pose[1].as<double>(), 1e-3);
                const double yawError = std::remainder(point["yaw"].as<double>() - pose[2].as<double>(), 2.0 * M_PI);
                EXPECT_NEAR(yawError, 0.0, 1e-3) << agent["name"];
            }
        }
    }
}  // namespace

TEST_F(ClcbsCommand, SolvesAndValidatesASmallInstanceAndWritesTheOriginalSchema)
{
    const CommandRun result = run({kEmpty5, "-o", file("solution.yaml"), "--json", "--time-limit", "60"});
    ASSERT_EQ(result.exitCode, 0) << result.out << result.err;
    const nlohmann::json json = result.json();
    EXPECT_EQ(json["status"], "solved");
    EXPECT_EQ(json["validated"], true);
    EXPECT_EQ(json["agents"], 5);
    EXPECT_GE(json["runtime_s"].get<double>(), 0.0);
    // Five agents, each at least a few steps from its goal: the makespan is a multiple of 2.118.
    const double makespan = json["makespan"].get<double>();
    EXPECT_GT(makespan, 5 * 2.118);
    EXPECT_NEAR(std::remainder(makespan, 2.118), 0.0, 1e-6);
    EXPECT_GE(json["flowtime"].get<double>(), makespan);
    EXPECT_GT(json["cost"].get<double>(), 0.0);

    const YAML::Node solution = YAML::LoadFile(file("solution.yaml"));
    EXPECT_NEAR(solution["statistics"]["makespan"].as<double>(), makespan, 1e-6);
    EXPECT_NEAR(solution["statistics"]["flowtime"].as<double>(), json["flowtime"].get<double>(), 1e-6);
    expectScheduleMatchesInstance(solution, kEmpty5);
}

TEST_F(ClcbsCommand, PrioritizedPlannerAndUnbatchedSearchAlsoValidate)
{
    for (const std::vector<std::string> &extra :
         {std::vector<std::string>{"--planner", "pp"}, std::vector<std::string>{"--batch", "0"}})
    {
        std::vector<std::string> arguments = {kObstacle5, "-o", file("solution.yaml"), "--json"};
        arguments.insert(arguments.end(), extra.begin(), extra.end());
        const CommandRun result = run(arguments);
        ASSERT_EQ(result.exitCode, 0) << extra[0] << " " << extra[1] << ": " << result.out << result.err;
        EXPECT_EQ(result.json()["validated"], true);
        expectScheduleMatchesInstance(YAML::LoadFile(file("solution.yaml")), kObstacle5);
        fs::remove(file("solution.yaml"));
    }
}

// A stock OMPL planner of the registry as a centralised baseline: its plan passes the same validator, and the
// schedule runs from the starts to the goals (its times are not on the step lattice).
TEST_F(ClcbsCommand, StockPlannerFromTheRegistryPlansTheJointSpace)
{
    const CommandRun result =
        run({kEmpty5, "-o", file("solution.yaml"), "--json", "--time-limit", "20", "--planner", "RRTConnect"});
    ASSERT_TRUE(result.exitCode == 0 || result.exitCode == 3) << result.out << result.err;
    const nlohmann::json json = result.json();
    EXPECT_EQ(json["planner"], "RRTConnect");
    if (result.exitCode == 3)
    {
        EXPECT_EQ(json["status"], "timeout");
        EXPECT_FALSE(fs::exists(file("solution.yaml")));
        return;
    }
    EXPECT_EQ(json["status"], "solved");
    EXPECT_EQ(json["validated"], true);
    const YAML::Node solution = YAML::LoadFile(file("solution.yaml"));
    const YAML::Node instance = YAML::LoadFile(kEmpty5);
    for (const auto &agent : instance["agents"])
    {
        const YAML::Node schedule = solution["schedule"][agent["name"].as<std::string>()];
        ASSERT_GE(schedule.size(), 2u) << agent["name"];
        EXPECT_NEAR(schedule[0]["t"].as<double>(), 0.0, 1e-9);
        for (const auto &[point, pose] : {std::make_pair(schedule[0], agent["start"]),
                                          std::make_pair(schedule[schedule.size() - 1], agent["goal"])})
        {
            EXPECT_NEAR(point["x"].as<double>(), pose[0].as<double>(), 1e-3);
            EXPECT_NEAR(point["y"].as<double>(), pose[1].as<double>(), 1e-3);
        }
    }
}

// Robot 2 starts 1 cm from an obstacle: the old swept check, which counted a near-touch within 2 % of
// the car's length as contact, saw no way out and called it infeasible (the original benchmark's only
// false "infeasible" in our runs). The exact check plans it, with CL-CBS and the prioritized planner.
TEST_F(ClcbsCommand, StartNearlyTouchingAnObstacleIsSolvedNotInfeasible)
{
    const std::string instance =
        kBenchmarkDir + "/map300by300/agents70/obstacle/map_300by300_obst100_agents70_ex2.yaml";
    for (const char *planner : {"clcbs", "pp"})
    {
        const CommandRun result = run({instance, "--json", "--time-limit", "60", "--planner", planner});
        ASSERT_EQ(result.exitCode, 0) << planner << ": " << result.err;
        EXPECT_EQ(result.json()["status"], "solved") << planner;
        EXPECT_EQ(result.json()["validated"], true) << planner;
    }
}

// --shortcut: the shortened plan is what is validated, reported and written; no statistic gets worse.
TEST_F(ClcbsCommand, ShortcutShortensThePlanItValidatesAndWrites)
{
    const std::string instance = kBenchmarkDir + "/map50by50/agents20/empty/map_50by50_obst0_agents20_ex0.yaml";
    const CommandRun plain = run({instance, "--json", "--time-limit", "60"});
    ASSERT_EQ(plain.exitCode, 0) << plain.err;
    const CommandRun result =
        run({instance, "-o", file("solution.yaml"), "--json", "--time-limit", "60", "--shortcut"});
    ASSERT_EQ(result.exitCode, 0) << result.out << result.err;
    const nlohmann::json json = result.json();
    EXPECT_EQ(json["validated"], true);
    ASSERT_TRUE(json.contains("shortcut")) << json.dump();
    const nlohmann::json &pass = json["shortcut"];
    // The search is deterministic: "before" is the plain run's plan.
    EXPECT_NEAR(pass["makespan_before"].get<double>(), plain.json()["makespan"].get<double>(), 1e-6);
    EXPECT_NEAR(pass["flowtime_before"].get<double>(), plain.json()["flowtime"].get<double>(), 1e-6);
    EXPECT_LE(json["makespan"].get<double>(), pass["makespan_before"].get<double>() + 1e-9);
    // Measured: 13 steps saved (flowtime 559.2 -> 531.6 in the original's units), the cost not raised.
    EXPECT_GE(pass["steps_saved"].get<int>(), 5);
    EXPECT_NEAR(pass["flowtime_before"].get<double>() - json["flowtime"].get<double>(),
                2.118 * pass["steps_saved"].get<int>(), 1e-6);
    EXPECT_EQ(pass["reverted"], false);
    EXPECT_LE(json["cost"].get<double>(), plain.json()["cost"].get<double>() + 1e-6);
    const YAML::Node solution = YAML::LoadFile(file("solution.yaml"));
    EXPECT_NEAR(solution["statistics"]["flowtime"].as<double>(), json["flowtime"].get<double>(), 1e-6);
    expectScheduleMatchesInstance(solution, instance);
    // Without --json the summary names the pass.
    const CommandRun summary = run({instance, "--shortcut"});
    EXPECT_NE(summary.out.find("shortcut: "), std::string::npos) << summary.out;
}

TEST_F(ClcbsCommand, HumanReadableSummaryWithoutJson)
{
    const CommandRun result = run({kEmpty5});
    ASSERT_EQ(result.exitCode, 0) << result.out << result.err;
    EXPECT_NE(result.out.find("solved"), std::string::npos) << result.out;
    EXPECT_NE(result.out.find("validated: yes"), std::string::npos) << result.out;
}

TEST_F(ClcbsCommand, OverlappingGoalsAreInfeasibleAndWriteNothing)
{
    const std::string instance = write("overlapping.yaml", R"(agents:
  - {name: agent0, start: [5, 5, 0], goal: [25, 25, 0]}
  - {name: agent1, start: [5, 40, 0], goal: [26, 25, 0]}
map:
  dimensions: [50, 50]
  obstacles:
    - [-1, -1]
)");
    const CommandRun result = run({instance, "-o", file("solution.yaml"), "--json"});
    EXPECT_EQ(result.exitCode, 3) << result.out << result.err;
    EXPECT_EQ(result.json()["status"], "infeasible");
    EXPECT_EQ(result.json()["validated"], false);
    EXPECT_TRUE(result.json()["makespan"].is_null());
    EXPECT_FALSE(fs::exists(file("solution.yaml")));
}

TEST_F(ClcbsCommand, TimeLimitGivesTimeoutAndWritesNothing)
{
    const CommandRun result =
        run({kLargest, "-o", file("solution.yaml"), "--json", "--time-limit", "0.001", "--batch", "0"});
    EXPECT_EQ(result.exitCode, 3) << result.out << result.err;
    EXPECT_EQ(result.json()["status"], "timeout");
    EXPECT_FALSE(fs::exists(file("solution.yaml")));
}

TEST_F(ClcbsCommand, BadInputAndUsageGiveOneLineAndTheirExitCodes)
{
    const std::string broken = write("broken.yaml",
                                     "agents:\n  - {name: a, start: [1, 2, nan], goal: [3, 4, 0]}\n"
                                     "map: {dimensions: [10, 10]}\n");
    const CommandRun input = run({broken, "-o", file("solution.yaml")});
    EXPECT_EQ(input.exitCode, 1);
    EXPECT_NE(input.err.find("agents[0].start[2]"), std::string::npos) << input.err;
    EXPECT_EQ(lineCount(input.err), 1u) << input.err;
    EXPECT_FALSE(fs::exists(file("solution.yaml")));

    const CommandRun inputJson = run({broken, "--json"});
    EXPECT_EQ(inputJson.exitCode, 1);
    EXPECT_EQ(inputJson.json()["status"], "input_error");
    EXPECT_EQ(inputJson.json()["error"]["key"], "agents[0].start[2]");

    EXPECT_EQ(run({kEmpty5, "--planner", "rrt"}).exitCode, 2);
    EXPECT_EQ(run({kEmpty5, "--time-limit", "-1"}).exitCode, 2);
    EXPECT_EQ(run({}).exitCode, 2);
    EXPECT_EQ(run({"--help"}).exitCode, 0);
}
