// The eight PuSHR evaluation files load with exactly the numbers they contain (docs/original-pushr.md §2.1),
// in both formats, plus the loader's own behaviour on valid input: yaw wrapping, warnings, extensions.
#include <cmath>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <ompl/util/Console.h>

#include "ScenarioTestSupport.h"
#include "ompl_pushr/io/InputError.h"
#include "ompl_pushr/io/ScenarioJson.h"
#include "ompl_pushr/io/ScenarioLoader.h"
#include "ompl_pushr/io/ScenarioSummary.h"

using namespace ompl_pushr;
using ompl_pushr::test::kFormatA;
using ompl_pushr::test::kFormatB;
using ompl_pushr::test::replaced;
using ompl_pushr::test::scenarioFile;

namespace
{
    struct ExpectedBlock
    {
        Pose2 start;
        Pose2 goal;
    };

    struct ExpectedScenario
    {
        std::string stem;
        ScenarioFormat format;
        double scale;
        StartPerturbation randomness;
        std::vector<Pose2> robots;
        std::vector<ExpectedBlock> blocks;
    };

    constexpr double kUp = 1.5708;
    constexpr double kDown = -1.5708;
    constexpr double kWest = 3.1415;
    const auto A = ScenarioFormat::PerCarWaypoints;
    const auto B = ScenarioFormat::CarsAndTasks;

    // Transcribed from the files by hand (docs/original-pushr.md §2.1).
    const std::vector<ExpectedScenario> kExpected = {
        {"ex1", A, 2, {0, 0, 0}, {{0, 0, kUp}, {4, 0, kUp}}, {{{1, 4, kUp}, {4, 6, 0}}, {{3, 4, kUp}, {0, 6, kWest}}}},
        {"ex2",
         A,
         2,
         {0.05, 0.05, 0},
         {{4, 0, kUp}, {2.5, 6, kDown}, {0, 0, kUp}},
         {{{1, 3, kUp}, {4, 6, 0}}, {{3, 3, kUp}, {0, 6, kWest}}, {{2, 3.5, kDown}, {3, 0, kDown}}}},
        {"ex3",
         A,
         2,
         {0, 0, 0},
         {{4, 0, kUp}, {2, 6, kDown}, {0, 0, kUp}, {0, 6, kDown}},
         {{{1.5, 3, kUp}, {4, 6, 0}},
          {{3.5, 3, kUp}, {0, 6, kWest}},
          {{2.5, 3.5, kDown}, {3, 0, kDown}},
          {{0.5, 3.5, kDown}, {0, 0, kDown}}}},
        {"ex4",
         A,
         4,
         {0, 0, 0},
         {{2, 0, 1.57}, {0.5, 0, 1.57}},
         {{{0.75, 2, 1.57}, {0, 6, 1.7}}, {{1.6, 2.5, 1.57}, {4, 6, 0.8}}}},
        {"ex5",
         A,
         2,
         {0, 0, 0},
         {{4, 0, kUp}, {0.5, 6, kDown}, {3, 6, kDown}},
         {{{1, 3, kDown}, {2, 0, kDown}}, {{2, 3.5, kWest}, {0, 6, kUp}}, {{2, 2.5, kWest}, {0, 0, kDown}}}},
        {"ex6",
         B,
         2,
         {0, 0, 0},
         {{4, 0, kUp}, {0.5, 6, kDown}, {1, 0, kUp}, {3, 6, kDown}},
         {{{1, 3.5, kDown}, {2, 0, kDown}},
          {{2, 3.5, kWest}, {0, 6, kUp}},
          {{2, 3, kWest}, {0, 0.5, kDown}},
          {{1.5, 3.5, kUp}, {4, 6, 0}}}},
        {"ex8",
         B,
         2,
         {0, 0, 0},
         {{4, 0, kUp}, {2, 6, kDown}, {0.5, 0, kUp}, {0, 6, kDown}},
         {{{1.5, 3, kUp}, {4, 6, 0}}, {{2.5, 3.5, kDown}, {3, 0, kDown}}, {{0.5, 3.5, kDown}, {0, 0, kDown}}}},
        {"ex9",
         B,
         2,
         {0, 0, 0},
         {{4, 0, kUp}, {2, 6, kDown}, {2, 0, kUp}},
         {{{3.5, 3, kUp}, {0, 6, kWest}},
          {{2.5, 3.5, kDown}, {3, 0, kDown}},
          {{0.5, 3.5, kDown}, {0, 0, kDown}},
          {{1.5, 3, kUp}, {4, 6, 0}}}},
    };

    void expectPose(const Pose2 &actual, const Pose2 &expected, const std::string &what)
    {
        EXPECT_DOUBLE_EQ(actual.x, expected.x) << what;
        EXPECT_DOUBLE_EQ(actual.y, expected.y) << what;
        EXPECT_DOUBLE_EQ(actual.yaw, expected.yaw) << what;
    }

    void expectScenario(const Scenario &scenario, const ExpectedScenario &expected)
    {
        EXPECT_EQ(scenario.name, expected.stem);
        EXPECT_EQ(scenario.format, expected.format);
        EXPECT_DOUBLE_EQ(scenario.scale, expected.scale);
        EXPECT_DOUBLE_EQ(scenario.bounds.minX, 0.0);
        EXPECT_DOUBLE_EQ(scenario.bounds.minY, 0.0);
        EXPECT_DOUBLE_EQ(scenario.bounds.maxX, 4.0);
        EXPECT_DOUBLE_EQ(scenario.bounds.maxY, 6.0);
        EXPECT_DOUBLE_EQ(scenario.randomness.dx, expected.randomness.dx);
        EXPECT_DOUBLE_EQ(scenario.randomness.dy, expected.randomness.dy);
        EXPECT_DOUBLE_EQ(scenario.randomness.dyaw, expected.randomness.dyaw);
        EXPECT_TRUE(scenario.boxObstacles.empty());
        EXPECT_TRUE(scenario.circleObstacles.empty());

        ASSERT_EQ(scenario.robots.size(), expected.robots.size());
        for (std::size_t k = 0; k < expected.robots.size(); ++k)
        {
            EXPECT_EQ(scenario.robots[k].name, "car" + std::to_string(k + 1));
            expectPose(scenario.robots[k].start, expected.robots[k], scenario.robots[k].name);
        }
        ASSERT_EQ(scenario.blocks.size(), expected.blocks.size());
        for (std::size_t j = 0; j < expected.blocks.size(); ++j)
        {
            const Block &block = scenario.blocks[j];
            EXPECT_DOUBLE_EQ(block.size, 0.1);
            EXPECT_EQ(block.name, (expected.format == A ? "block" : "task") + std::to_string(j + 1));
            expectPose(block.start, expected.blocks[j].start, block.name + " start");
            expectPose(block.goal, expected.blocks[j].goal, block.name + " goal");
        }

        if (expected.format == A)
        {
            // All evaluation files have num_waypoint 2: car k pushes block k.
            ASSERT_TRUE(scenario.givenAssignment.has_value());
            ASSERT_EQ(scenario.givenAssignment->size(), expected.robots.size());
            for (std::size_t k = 0; k < expected.robots.size(); ++k)
                EXPECT_EQ((*scenario.givenAssignment)[k], std::vector<int>{static_cast<int>(k)});
        }
        else
            EXPECT_FALSE(scenario.givenAssignment.has_value());
    }

    std::string readFile(const std::string &path)
    {
        std::ifstream in(path);
        std::ostringstream text;
        text << in.rdbuf();
        return text.str();
    }
}  // namespace

class ScenarioFiles : public ::testing::TestWithParam<ExpectedScenario>
{
protected:
    void SetUp() override { ompl::msg::setLogLevel(ompl::msg::LOG_WARN); }
};

TEST_P(ScenarioFiles, BundledFileLoadsWithItsExactNumbers)
{
    std::vector<std::string> warnings;
    const Scenario scenario = loadScenario(scenarioFile(GetParam().stem), &warnings);
    expectScenario(scenario, GetParam());
    EXPECT_EQ(scenario.sourcePath, scenarioFile(GetParam().stem));
    if (GetParam().stem == "ex9")
    {
        ASSERT_EQ(warnings.size(), 1u);
        EXPECT_EQ(warnings[0], "car4: ignored: num_agent is 3");
    }
    else
        EXPECT_TRUE(warnings.empty()) << warnings.front();
}

TEST_P(ScenarioFiles, BundledFileNamesItsPaperScenarioAndOrigin)
{
    const std::string text = readFile(scenarioFile(GetParam().stem));
    EXPECT_EQ(text.rfind("# PuSHR scenario S", 0), 0u) << "header comment missing";
    EXPECT_NE(text.find("mushr_pixelart_mpc"), std::string::npos) << "origin missing from the header";
}

TEST_P(ScenarioFiles, YawsLieInOmplsHalfOpenInterval)
{
    const Scenario scenario = loadScenario(scenarioFile(GetParam().stem));
    for (const auto &robot : scenario.robots)
    {
        EXPECT_GE(robot.start.yaw, -M_PI);
        EXPECT_LT(robot.start.yaw, M_PI);
    }
    for (const auto &block : scenario.blocks)
        for (const Pose2 &pose : {block.start, block.goal})
        {
            EXPECT_GE(pose.yaw, -M_PI);
            EXPECT_LT(pose.yaw, M_PI);
        }
}

INSTANTIATE_TEST_SUITE_P(PushrEvaluation, ScenarioFiles, ::testing::ValuesIn(kExpected),
                         [](const auto &info) { return info.param.stem; });

TEST(ScenarioLoader, DefaultScenarioIsS4a)
{
    const std::string text = readFile(scenarioFile("ex3"));
    EXPECT_NE(text.find("S4.a"), std::string::npos);
    EXPECT_NE(text.find("default"), std::string::npos);
}

TEST(ScenarioLoader, WrapsYawsIntoMinusPiToPi)
{
    std::string text = replaced(kFormatA, "start: [0, 0, 1.5708]", "start: [0, 0, 3.141592653589793]");
    text = replaced(text, "start: [4, 0, 1.5708]", "start: [4, 0, -7.5]");
    text = replaced(text, "[4, 6, 0]", "[4, 6, 4.0]");
    const Scenario scenario = parseScenario(text, "wrap.yaml");
    EXPECT_DOUBLE_EQ(scenario.robots[0].start.yaw, -M_PI);  // +pi would abort Debian's OMPL
    EXPECT_NEAR(scenario.robots[1].start.yaw, -7.5 + 2.0 * M_PI, 1e-12);
    EXPECT_NEAR(scenario.blocks[0].goal.yaw, 4.0 - 2.0 * M_PI, 1e-12);
    // Values already in range are kept bit for bit, so 3.1415 stays just below pi.
    EXPECT_EQ(scenario.blocks[1].goal.yaw, 3.1415);
    EXPECT_EQ(scenario.blocks[0].start.yaw, 1.5708);
}

TEST(ScenarioLoader, FormatAWithTwoBlocksPerCarAssignsThemInOrder)
{
    std::string text = replaced(kFormatA, "num_waypoint: 2", "num_waypoint: 4");
    text = replaced(text, "waypoints: [[1, 4, 1.5708], [4, 6, 0]]",
                    "waypoints: [[1, 4, 1.5708], [4, 6, 0], [2, 2, 0], [2, 5, 1.5708]]");
    text = replaced(text, "waypoints: [[3, 4, 1.5708], [0, 6, 3.1415]]",
                    "waypoints: [[3, 4, 1.5708], [0, 6, 3.1415], [3, 1, 0], [1, 1, 3]]");
    const Scenario scenario = parseScenario(text, "two_each.yaml");
    ASSERT_EQ(scenario.blocks.size(), 4u);
    ASSERT_TRUE(scenario.givenAssignment);
    EXPECT_EQ(*scenario.givenAssignment, (std::vector<std::vector<int>>{{0, 1}, {2, 3}}));
    expectPose(scenario.blocks[1].start, {2, 2, 0}, "car1's second block");
    expectPose(scenario.blocks[3].goal, {1, 1, 3}, "car2's second block");
    EXPECT_EQ(scenario.blocks[3].name, "block4");
}

TEST(ScenarioLoader, FormatAWithoutNumWaypointTakesEachCarsList)
{
    std::string text = replaced(kFormatA, "num_waypoint: 2\n", "");
    text = replaced(text, "waypoints: [[3, 4, 1.5708], [0, 6, 3.1415]]",
                    "waypoints: [[3, 4, 1.5708], [0, 6, 3.1415], [3, 1, 0], [1, 1, 3]]");
    const Scenario scenario = parseScenario(text, "uneven.yaml");
    EXPECT_EQ(*scenario.givenAssignment, (std::vector<std::vector<int>>{{0}, {1, 2}}));
}

TEST(ScenarioLoader, FormatBGivesNoAssignmentAndIgnoresExtraEntries)
{
    std::string text = replaced(kFormatB, "num_task: 3", "num_task: 2");
    text += "car3: [2, 0, 0]\n";
    std::vector<std::string> warnings;
    const Scenario scenario = parseScenario(text, "dir/sub/tasks.yaml", &warnings);
    EXPECT_EQ(scenario.name, "tasks");
    EXPECT_EQ(scenario.format, ScenarioFormat::CarsAndTasks);
    EXPECT_FALSE(scenario.givenAssignment);
    EXPECT_EQ(scenario.robots.size(), 2u);
    EXPECT_EQ(scenario.blocks.size(), 2u);
    EXPECT_EQ(warnings, (std::vector<std::string>{"car3: ignored: num_agent is 2", "task3: ignored: num_task is 2"}));
}

TEST(ScenarioLoader, UnknownKeysAreWarningsNotErrors)
{
    std::string text = replaced(kFormatA, "car1:\n", "colour: red\ncar1:\n  name: alpha\n");
    text += "obstacles:\n  - {circle: [2, 3, 0.2], label: pillar}\n";
    std::vector<std::string> warnings;
    const Scenario scenario = parseScenario(text, "chatty.yaml", &warnings);
    EXPECT_EQ(scenario.robots.size(), 2u);
    EXPECT_EQ(warnings, (std::vector<std::string>{"colour: unknown key, ignored", "car1.name: unknown key, ignored",
                                                  "obstacles[0].label: unknown key, ignored"}));
}

TEST(ScenarioLoader, FormatAIgnoresTaskKeysWithAWarning)
{
    std::vector<std::string> warnings;
    parseScenario(kFormatA + "num_task: 1\ntask1: [[2, 2, 0], [2, 5, 0]]\n", "a.yaml", &warnings);
    ASSERT_EQ(warnings.size(), 2u);
    EXPECT_EQ(warnings[0].rfind("num_task: ignored", 0), 0u);
    EXPECT_EQ(warnings[1].rfind("task1: ignored", 0), 0u);
}

TEST(ScenarioLoader, RejectsCarsStartingOnTopOfEachOther)
{
    // 0.2 m apart side by side: two 0.35 m wide MuSHR footprints overlap, which no planner could start from.
    try
    {
        parseScenario(replaced(kFormatA, "start: [4, 0, 1.5708]", "start: [0.2, 0, 1.5708]"), "close.yaml");
        FAIL() << "overlapping cars were accepted";
    }
    catch (const InputError &error)
    {
        EXPECT_EQ(error.key(), "car2");
        EXPECT_NE(error.problem().find("overlaps car1's"), std::string::npos) << error.what();
    }
    // 0.4 m apart they clear each other.
    EXPECT_NO_THROW(
        parseScenario(replaced(kFormatA, "start: [4, 0, 1.5708]", "start: [0.4, 0, 1.5708]"), "apart.yaml"));
}

TEST(ScenarioLoader, ReadsBlockSizeAndObstacles)
{
    const std::string text = kFormatB + "block_size: 0.2\n" +
                             "obstacles:\n"
                             "  - box: [2, 1, 3.5, 0.6, 0.2]\n"
                             "  - circle: [3, 3, 0.25]\n"
                             "  - box: [1, 5, 0, 0.4, 0.4]\n";
    const Scenario scenario = parseScenario(text, "extended.yaml");
    for (const auto &block : scenario.blocks)
        EXPECT_DOUBLE_EQ(block.size, 0.2);
    ASSERT_EQ(scenario.boxObstacles.size(), 2u);
    ASSERT_EQ(scenario.circleObstacles.size(), 1u);
    const OrientedBox &box = scenario.boxObstacles[0];
    EXPECT_DOUBLE_EQ(box.centerX, 2.0);
    EXPECT_DOUBLE_EQ(box.centerY, 1.0);
    EXPECT_NEAR(box.yaw, 3.5 - 2.0 * M_PI, 1e-12);
    EXPECT_DOUBLE_EQ(box.halfLength, 0.3);
    EXPECT_DOUBLE_EQ(box.halfWidth, 0.1);
    EXPECT_DOUBLE_EQ(scenario.boxObstacles[1].centerY, 5.0);
    EXPECT_DOUBLE_EQ(scenario.circleObstacles[0].radius, 0.25);

    const Environment environment = scenario.staticEnvironment();
    EXPECT_EQ(environment.obstacleCount(), 3u);
    EXPECT_DOUBLE_EQ(environment.bounds.maxY, 6.0);
}

TEST(ScenarioJson, CarriesEveryField)
{
    const Scenario a = loadScenario(scenarioFile("ex2"));
    const nlohmann::json json = toJson(a);
    EXPECT_EQ(json["name"], "ex2");
    EXPECT_EQ(json["format"], "A");
    EXPECT_DOUBLE_EQ(json["bounds"]["max_y"].get<double>(), 6.0);
    EXPECT_DOUBLE_EQ(json["randomness"]["dx"].get<double>(), 0.05);
    EXPECT_EQ(json["robots"].size(), 3u);
    EXPECT_EQ(json["robots"][1]["name"], "car2");
    EXPECT_DOUBLE_EQ(json["robots"][1]["start"]["x"].get<double>(), 2.5);
    EXPECT_DOUBLE_EQ(json["blocks"][2]["goal"]["yaw"].get<double>(), -1.5708);
    EXPECT_EQ(json["given_assignment"], nlohmann::json::parse("[[0], [1], [2]]"));

    const nlohmann::json b = toJson(parseScenario(kFormatB + "obstacles: [{circle: [3, 3, 0.25]}]\n", "b.yaml"));
    EXPECT_EQ(b["format"], "B");
    EXPECT_TRUE(b["given_assignment"].is_null());
    EXPECT_EQ(b["obstacles"][0]["type"], "circle");
    EXPECT_DOUBLE_EQ(b["obstacles"][0]["radius"].get<double>(), 0.25);
}

TEST(ScenarioSummary, ShowsAssignmentOrItsAbsence)
{
    const std::string a = formatScenarioSummary(loadScenario(scenarioFile("ex3")));
    EXPECT_NE(a.find("format      A (per-car waypoints)"), std::string::npos) << a;
    EXPECT_NE(a.find("car4    -> block4"), std::string::npos) << a;
    EXPECT_NE(a.find("block2  ( 3.500,  3.000,  1.571) -> ( 0.000,  6.000,  3.142)"), std::string::npos) << a;

    const std::string b = formatScenarioSummary(loadScenario(scenarioFile("ex9")), {"car4: ignored"});
    EXPECT_NE(b.find("none (ECBS-TA will assign); 4 blocks for 3 robots need at least 2 rounds"), std::string::npos)
        << b;
    EXPECT_NE(b.find("warnings    1\n  car4: ignored\n"), std::string::npos) << b;
}
