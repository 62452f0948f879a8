// `pushr check` as a user runs it: a plan written by `pushr plan` passes (exit 0), a tampered one is
// invalid with its first violation named (exit 5), bad files exit 1 and bad command lines 2.
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "CliTestSupport.h"

using namespace ompl_pushr::test;

namespace
{
    class CheckCommand : public PushrCommandTest
    {
    protected:
        CheckCommand() : PushrCommandTest("check") {}

        /** Plans ex1 with `pushr plan` into the test directory and returns the plan file. */
        std::string planned() const
        {
            const std::string plan = file("plan.json");
            const CommandRun result = runPushr({"plan", scenarioFile("ex1"), "-o", plan}, directory_);
            EXPECT_EQ(result.exitCode, 0) << result.err;
            return plan;
        }

        /** Writes the plan file with the first robot's first point inside a forward run moved 0.2 m sideways. */
        std::string jumped(const std::string &plan) const
        {
            nlohmann::json json = nlohmann::json::parse(readFile(plan));
            nlohmann::json &trajectory = json["robots"][0]["trajectory"];
            for (std::size_t j = 1; j < trajectory.size(); ++j)
                if (trajectory[j - 1]["direction"] == "forward" && trajectory[j]["direction"] == "forward")
                {
                    trajectory[j]["x"] = trajectory[j]["x"].get<double>() + 0.2;
                    break;
                }
            return write("jumped.json", json.dump());
        }
    };
}  // namespace

TEST_F(CheckCommand, PlanOfPushrPlanIsValid)
{
    const std::string plan = planned();
    const CommandRun result = run({scenarioFile("ex1"), plan});
    EXPECT_EQ(result.exitCode, 0) << result.out << result.err;
    EXPECT_NE(result.out.find("valid for ex1"), std::string::npos) << result.out;
    EXPECT_TRUE(result.err.empty()) << result.err;

    const CommandRun json = run({scenarioFile("ex1"), plan, "--json"});
    ASSERT_EQ(json.exitCode, 0) << json.err;
    const nlohmann::json report = json.json();
    EXPECT_EQ(report["command"], "check");
    EXPECT_EQ(report["valid"], true);
    EXPECT_EQ(report["violation_count"], 0);
    EXPECT_TRUE(report["violations"].empty());
    EXPECT_GT(report["min_robot_distance_m"].get<double>(), 0.0);
    EXPECT_NEAR(report["physics"]["stable_push_steering_rad"].get<double>(), 0.17, 1e-3);
}

TEST_F(CheckCommand, TamperedPlanIsInvalidWithItsFirstViolationNamed)
{
    const std::string plan = jumped(planned());
    const CommandRun result = run({scenarioFile("ex1"), plan});
    EXPECT_EQ(result.exitCode, 5) << result.out << result.err;
    EXPECT_NE(result.out.find("INVALID"), std::string::npos) << result.out;
    // One line on stderr: robot, time, what.
    EXPECT_EQ(lineCount(result.err), 1u) << result.err;
    EXPECT_EQ(result.err.rfind("pushr check: invalid plan: robot 0, t = ", 0), 0u) << result.err;
    EXPECT_NE(result.err.find("no single straight or arc"), std::string::npos) << result.err;

    const CommandRun json = run({scenarioFile("ex1"), plan, "--json"});
    EXPECT_EQ(json.exitCode, 5);
    const nlohmann::json report = json.json();
    EXPECT_EQ(report["valid"], false);
    ASSERT_FALSE(report["violations"].empty());
    EXPECT_EQ(report["violations"][0]["kind"], "not a car motion");
    EXPECT_EQ(report["violations"][0]["robot"], 0);
    EXPECT_TRUE(report["violations"][0]["time_s"].is_number());
    EXPECT_GT(report["count_by_kind"]["not a car motion"].get<int>(), 0);
}

TEST_F(CheckCommand, AnotherBumperFrictionIsAPhysicsMismatch)
{
    const std::string plan = planned();
    const CommandRun result = run({scenarioFile("ex1"), plan, "--bumper-friction", "0.35"});
    EXPECT_EQ(result.exitCode, 5) << result.out << result.err;
    EXPECT_NE(result.err.find("another physics: bumper friction"), std::string::npos) << result.err;
}

TEST_F(CheckCommand, BadFilesExitOne)
{
    const std::string plan = planned();
    const CommandRun missingPlan = run({scenarioFile("ex1"), file("nothing.json")});
    EXPECT_EQ(missingPlan.exitCode, 1) << missingPlan.err;
    EXPECT_NE(missingPlan.err.find("nothing.json"), std::string::npos) << missingPlan.err;
    EXPECT_LE(lineCount(missingPlan.err), 3u) << missingPlan.err;

    const CommandRun notAPlan = run({scenarioFile("ex1"), write("broken.json", "{\"format\": 3")});
    EXPECT_EQ(notAPlan.exitCode, 1) << notAPlan.err;
    EXPECT_NE(notAPlan.err.find("broken.json"), std::string::npos) << notAPlan.err;

    const CommandRun missingScenario = run({file("nowhere.yaml"), plan});
    EXPECT_EQ(missingScenario.exitCode, 1) << missingScenario.err;
    EXPECT_NE(missingScenario.err.find("nowhere.yaml"), std::string::npos) << missingScenario.err;
    EXPECT_TRUE(missingScenario.out.empty()) << missingScenario.out;
}

TEST_F(CheckCommand, BadCommandLinesExitTwo)
{
    const std::string plan = planned();
    for (const std::vector<std::string> &arguments :
         std::vector<std::vector<std::string>>{{},
                                               {scenarioFile("ex1")},
                                               {scenarioFile("ex1"), plan, "--no-such-option"},
                                               {scenarioFile("ex1"), plan, "--bumper-friction", "-1"},
                                               {scenarioFile("ex1"), plan, "--bumper-friction", "grippy"},
                                               {scenarioFile("ex1"), plan, "extra"}})
    {
        const CommandRun result = run(arguments);
        EXPECT_EQ(result.exitCode, 2) << result.err;
        EXPECT_LE(lineCount(result.err), 3u) << result.err;
    }
    const CommandRun help = run({"--help"});
    EXPECT_EQ(help.exitCode, 0);
    EXPECT_NE(help.out.find("pushr check SCENARIO.yaml PLAN.json"), std::string::npos) << help.out;
}
