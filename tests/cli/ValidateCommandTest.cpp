// `pushr validate` as a user runs it: a subprocess, its exit code, stdout and stderr.
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "CliTestSupport.h"

using namespace ompl_pushr::test;

namespace
{
    using ValidateCommand = PushrCommandTest;
}  // namespace

TEST_F(ValidateCommand, GoodFormatAFilePrintsSummaryAndExitsZero)
{
    const CommandRun result = run({"validate", scenarioFile("ex3")});
    EXPECT_EQ(result.exitCode, 0) << result.err;
    EXPECT_EQ(result.err, "");
    EXPECT_NE(result.out.find("scenario    ex3"), std::string::npos) << result.out;
    EXPECT_NE(result.out.find("format      A (per-car waypoints)"), std::string::npos) << result.out;
    EXPECT_NE(result.out.find("x [0, 4], y [0, 6] m"), std::string::npos) << result.out;
    EXPECT_NE(result.out.find("car2    ( 2.000,  6.000, -1.571)"), std::string::npos) << result.out;
    EXPECT_NE(result.out.find("block1  ( 1.500,  3.000,  1.571) -> ( 4.000,  6.000,  0.000)"), std::string::npos)
        << result.out;
    EXPECT_NE(result.out.find("given by the file"), std::string::npos) << result.out;
    EXPECT_NE(result.out.find("car4    -> block4"), std::string::npos) << result.out;
    EXPECT_NE(result.out.find("valid: 4 robots, 4 blocks"), std::string::npos) << result.out;
    EXPECT_LE(lineCount(result.out), 40u) << "more than one screen";
}

TEST_F(ValidateCommand, FormatBFileShowsNoAssignmentAndTheWarning)
{
    const CommandRun result = run({"validate", scenarioFile("ex9")});
    EXPECT_EQ(result.exitCode, 0) << result.err;
    EXPECT_NE(result.out.find("none (ECBS-TA will assign)"), std::string::npos) << result.out;
    EXPECT_NE(result.out.find("warnings    1\n  car4: ignored: num_agent is 3"), std::string::npos) << result.out;
    EXPECT_NE(result.out.find("valid: 3 robots, 4 blocks"), std::string::npos) << result.out;
}

TEST_F(ValidateCommand, JsonIsOneParsableObject)
{
    const CommandRun result = run({"validate", scenarioFile("ex6"), "--json"});
    EXPECT_EQ(result.exitCode, 0) << result.err;
    const nlohmann::json json = nlohmann::json::parse(result.out);  // throws (fails) on anything else
    EXPECT_EQ(json["command"], "validate");
    EXPECT_EQ(json["valid"], true);
    EXPECT_EQ(json["scenario"]["name"], "ex6");
    EXPECT_EQ(json["scenario"]["format"], "B");
    EXPECT_EQ(json["scenario"]["robots"].size(), 4u);
    EXPECT_DOUBLE_EQ(json["scenario"]["blocks"][2]["start"]["x"].get<double>(), 2.0);
    EXPECT_DOUBLE_EQ(json["scenario"]["blocks"][2]["goal"]["y"].get<double>(), 0.5);
    EXPECT_TRUE(json["scenario"]["given_assignment"].is_null());
    EXPECT_TRUE(json["warnings"].empty());
}

TEST_F(ValidateCommand, BadFileNamesFileKeyAndValueAndExitsOne)
{
    std::string text = std::string(readFile(scenarioFile("ex1")));
    text.replace(text.find("[3, 4, 1.5708]"), 14, "[3, 4, nan]");
    const std::string path = write("nan.yaml", text);
    const CommandRun result = run({"validate", path});
    EXPECT_EQ(result.exitCode, 1);
    EXPECT_EQ(result.out, "");
    EXPECT_EQ(result.err,
              "pushr validate: error: " + path + ": car2.waypoints[0][2]: must be a finite number (got nan)\n");
}

TEST_F(ValidateCommand, SyntaxErrorIsAtMostThreeLines)
{
    std::string text = readFile(scenarioFile("ex6"));
    text.erase(text.rfind(']'));  // unclosed task4
    const CommandRun result = run({"validate", write("unclosed.yaml", text)});
    EXPECT_EQ(result.exitCode, 1);
    EXPECT_GE(lineCount(result.err), 1u);
    EXPECT_LE(lineCount(result.err), 3u);
    EXPECT_NE(result.err.find("not valid YAML: line"), std::string::npos) << result.err;
    EXPECT_NE(result.err.find("is never closed"), std::string::npos) << result.err;
}

TEST_F(ValidateCommand, BadFileWithJsonPrintsTheErrorObject)
{
    const std::string path = write("zero.yaml", "num_agent: 0\nscale: 2\nminx: 0\nminy: 0\nmaxx: 4\nmaxy: 6\n");
    const CommandRun result = run({"validate", "--json", path});
    EXPECT_EQ(result.exitCode, 1);
    const nlohmann::json json = nlohmann::json::parse(result.out);
    EXPECT_EQ(json["valid"], false);
    EXPECT_EQ(json["error"]["file"], path);
    EXPECT_EQ(json["error"]["key"], "num_agent");
    EXPECT_EQ(json["error"]["value"], "0");
    EXPECT_NE(result.err.find("num_agent"), std::string::npos);
}

TEST_F(ValidateCommand, MissingFileExitsOne)
{
    const CommandRun result = run({"validate", (directory_ / "absent.yaml").string()});
    EXPECT_EQ(result.exitCode, 1);
    EXPECT_NE(result.err.find("absent.yaml: no such file"), std::string::npos) << result.err;
}

TEST_F(ValidateCommand, UsageErrorsExitTwo)
{
    EXPECT_EQ(run({"validate"}).exitCode, 2);
    const CommandRun unknown = run({"validate", scenarioFile("ex1"), "--frobnicate"});
    EXPECT_EQ(unknown.exitCode, 2);
    EXPECT_NE(unknown.err.find("frobnicate"), std::string::npos) << unknown.err;
}

TEST_F(ValidateCommand, HelpExitsZero)
{
    const CommandRun result = run({"validate", "--help"});
    EXPECT_EQ(result.exitCode, 0);
    EXPECT_NE(result.out.find("usage: pushr validate SCENARIO.yaml [--json]"), std::string::npos) << result.out;
    EXPECT_NE(result.out.find("--json"), std::string::npos);
}
