// The CL-CBS benchmark format: every shipped instance parses into the original's car, bad files
// are rejected with the file, key and value named, and solutions come out in the original's schema.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>

#include <gtest/gtest.h>
#include <ompl/util/Console.h>
#include <yaml-cpp/yaml.h>

#include "ompl_pushr/io/ClcbsInstanceFormat.h"
#include "ompl_pushr/io/InputError.h"
#include "support/TestData.h"

using namespace ompl_pushr;
namespace fs = std::filesystem;

namespace
{
    const std::string kBenchmarkDir = ompl_pushr::test::clcbsInstanceDir();
    const std::string kSmallInstance = kBenchmarkDir + "/map50by50/agents5/obstacle/map_50by50_obst25_agents5_ex0.yaml";

    class ClcbsInstanceFormatTest : public ::testing::Test
    {
    protected:
        void SetUp() override
        {
            ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
            directory_ = fs::temp_directory_path() /
                         ("clcbs_format_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                          "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
            fs::create_directories(directory_);
        }
        void TearDown() override { fs::remove_all(directory_); }

        std::string writeFile(const std::string &name, const std::string &content) const
        {
            const std::string path = (directory_ / name).string();
            std::ofstream(path) << content;
            return path;
        }

        /** Reading \e content must fail naming \e key and, if given, quoting \e value. */
        void expectRejected(const std::string &content, const std::string &key, const std::string &value = "")
        {
            const std::string path = writeFile("bad.yaml", content);
            try
            {
                readClcbsInstance(path);
                ADD_FAILURE() << "accepted:\n" << content;
            }
            catch (const InputError &error)
            {
                EXPECT_EQ(error.file(), path);
                EXPECT_EQ(error.key(), key) << error.what();
                if (!value.empty())
                {
                    EXPECT_EQ(error.value(), value) << error.what();
                }
            }
        }

        /** Reading \e content in \e format must fail naming \e key. */
        void expectRejectedAs(const std::string &content, ClcbsFormat format, const std::string &key)
        {
            const std::string path = writeFile("bad.yaml", content);
            try
            {
                readClcbsInstance(path, format);
                ADD_FAILURE() << "accepted as " << toString(format) << ":\n" << content;
            }
            catch (const InputError &error)
            {
                EXPECT_EQ(error.key(), key) << error.what();
            }
        }

        fs::path directory_;
    };

    const std::string kValidInstance = R"(agents:
  - start: [10, 2, 0]
    name: agent0
    goal: [20, 14, 1.57]
  - start: [30, 40, 3.14]
    name: agent1
    goal: [5, 5, -1.57]
map:
  dimensions: [50, 40]
  obstacles:
    - [-1, -1]
    - [25.5, 20.25]
)";

    std::string replaced(std::string text, const std::string &from, const std::string &to)
    {
        const std::size_t at = text.find(from);
        EXPECT_NE(at, std::string::npos) << from;
        return text.replace(at, from.size(), to);
    }
}  // namespace

TEST_F(ClcbsInstanceFormatTest, EveryBenchmarkInstanceParsesWithTheCountsInItsName)
{
    const std::regex name(R"(map_(\d+)by(\d+)_obst(\d+)_agents(\d+)_ex\d+\.yaml)");
    std::size_t files = 0;
    for (const auto &entry : fs::recursive_directory_iterator(kBenchmarkDir))
    {
        if (!entry.is_regular_file() || entry.path().extension() != ".yaml")
            continue;
        std::smatch match;
        const std::string filename = entry.path().filename().string();
        ASSERT_TRUE(std::regex_match(filename, match, name)) << filename;
        const ClcbsInstance instance = readClcbsInstance(entry.path().string());
        ++files;
        EXPECT_DOUBLE_EQ(instance.width, std::stod(match[1]));
        EXPECT_DOUBLE_EQ(instance.height, std::stod(match[2]));
        EXPECT_EQ(instance.problem.environment.circleObstacles.size(), std::stoul(match[3])) << filename;
        EXPECT_EQ(instance.problem.robotCount(), std::stoul(match[4])) << filename;
        EXPECT_EQ(instance.agentNames.size(), instance.problem.robotCount());
        EXPECT_EQ(instance.agentNames.front(), "agent0");
        for (std::size_t i = 0; i < instance.problem.robotCount(); ++i)
        {
            for (const Pose2 &pose : {instance.problem.starts[i], instance.problem.goals[i]})
            {
                EXPECT_GE(pose.yaw, -M_PI);
                EXPECT_LT(pose.yaw, M_PI);
                EXPECT_TRUE(instance.problem.environment.bounds.contains(pose.x, pose.y)) << filename;
            }
        }
    }
    EXPECT_EQ(files, 500u);
}

TEST_F(ClcbsInstanceFormatTest, FileYawIsClockwiseAndBecomesOurCounterClockwiseYaw)
{
    const ClcbsInstance instance = readClcbsInstance(writeFile("valid.yaml", kValidInstance));
    ASSERT_EQ(instance.problem.robotCount(), 2u);
    EXPECT_EQ(instance.agentNames, (std::vector<std::string>{"agent0", "agent1"}));
    EXPECT_DOUBLE_EQ(instance.problem.starts[0].x, 10.0);
    EXPECT_DOUBLE_EQ(instance.problem.starts[0].y, 2.0);
    EXPECT_DOUBLE_EQ(instance.problem.starts[0].yaw, 0.0);
    EXPECT_DOUBLE_EQ(instance.problem.goals[0].yaw, -1.57);
    EXPECT_DOUBLE_EQ(instance.problem.goals[1].yaw, 1.57);
    EXPECT_DOUBLE_EQ(instance.problem.starts[1].yaw, -3.14);
    // The [-1, -1] placeholder is no obstacle.
    ASSERT_EQ(instance.problem.environment.circleObstacles.size(), 1u);
    EXPECT_DOUBLE_EQ(instance.problem.environment.circleObstacles[0].centerX, 25.5);
    EXPECT_DOUBLE_EQ(instance.problem.environment.circleObstacles[0].centerY, 20.25);
}

TEST_F(ClcbsInstanceFormatTest, ProblemUsesTheOriginalCar)
{
    const ClcbsInstance instance = readClcbsInstance(kSmallInstance);
    const MultiRobotProblem &problem = instance.problem;
    EXPECT_NEAR(problem.stepLength(), 2.118, 1e-12);
    EXPECT_DOUBLE_EQ(problem.stepDuration, 1.0);
    // One arc step at the minimum radius turns the original's deltat.
    EXPECT_NEAR(problem.stepLength() / problem.robots[0].minTurningRadius(), 0.706, 1e-12);
    EXPECT_NEAR(problem.robots[0].minTurningRadius(), 3.0, 1e-12);
    EXPECT_TRUE(problem.robots[0].allowReverse);
    EXPECT_DOUBLE_EQ(problem.robots[0].footprint.front, 2.0);
    EXPECT_DOUBLE_EQ(problem.robots[0].footprint.back, 1.0);
    EXPECT_DOUBLE_EQ(problem.robots[0].footprint.halfWidth, 1.0);
    EXPECT_DOUBLE_EQ(problem.environment.circleObstacles[0].radius, 0.8);
    EXPECT_EQ(problem.environment.boundsPolicy, BoundsPolicy::ReferencePointOnly);
    EXPECT_DOUBLE_EQ(problem.environment.bounds.maxX, 50.0);
    EXPECT_DOUBLE_EQ(problem.environment.bounds.maxY, 50.0);
    EXPECT_DOUBLE_EQ(instance.parameters.penaltyTurning, 1.5);
    EXPECT_DOUBLE_EQ(instance.parameters.penaltyReversing, 2.0);
    EXPECT_DOUBLE_EQ(instance.parameters.penaltyDirectionChange, 2.0);
    EXPECT_EQ(instance.parameters.constraintSteps, 2u);
    EXPECT_EQ(instance.parameters.batchSize, 10u);
}

TEST_F(ClcbsInstanceFormatTest, BadFilesNameFileKeyAndValue)
{
    expectRejected("agents: [\n", "");
    expectRejected(replaced(kValidInstance, "map:", "mapp:"), "mapp");
    expectRejected(replaced(kValidInstance, "    name: agent1\n", "    nmae: agent1\n"), "agents[1].nmae");
    expectRejected(replaced(kValidInstance, "[30, 40, 3.14]", "[30, 40, nan]"), "agents[1].start[2]", "nan");
    expectRejected(replaced(kValidInstance, "[30, 40, 3.14]", "[30, forty, 3.14]"), "agents[1].start[1]", "forty");
    expectRejected(replaced(kValidInstance, "[30, 40, 3.14]", "[30, 40]"), "agents[1].start", "[30, 40]");
    expectRejected(replaced(kValidInstance, "[20, 14, 1.57]", "[51, 14, 1.57]"), "agents[0].goal[0]", "51");
    expectRejected(replaced(kValidInstance, "[20, 14, 1.57]", "[20, -0.5, 1.57]"), "agents[0].goal[1]", "-0.5");
    expectRejected(replaced(kValidInstance, "[50, 40]", "[50, 0]"), "map.dimensions[1]", "0");
    expectRejected(replaced(kValidInstance, "[25.5, 20.25]", "[25.5, 20.25, 1]"), "map.obstacles[1]");
    expectRejected(replaced(kValidInstance, "name: agent1", "name: agent0"), "agents[1].name", "agent0");
    expectRejected("agents: []\nmap:\n  dimensions: [5, 5]\n", "agents");
    expectRejected("map:\n  dimensions: [5, 5]\n", "agents");
    expectRejected(replaced(kValidInstance, "    goal: [5, 5, -1.57]\n", ""), "agents[1].goal");
    expectRejected("- 1\n- 2\n", "");
}

TEST_F(ClcbsInstanceFormatTest, MissingFileAndDirectoryAreInputErrors)
{
    EXPECT_THROW(readClcbsInstance((directory_ / "absent.yaml").string()), InputError);
    EXPECT_THROW(readClcbsInstance(directory_.string()), InputError);
}

TEST_F(ClcbsInstanceFormatTest, SolutionIsWrittenInTheOriginalSchemaAndUnits)
{
    const ClcbsInstance instance = readClcbsInstance(writeFile("valid.yaml", kValidInstance));
    const double step = instance.problem.stepLength();
    MultiRobotSolution solution;
    solution.status = PlanningStatus::Solved;
    solution.cost = 12.5;
    solution.runtime = 0.25;
    // Agent 0 drives two straight steps and then waits two steps for agent 1; agent 1 arrives at t = 4
    // after a wait in the middle.
    const Pose2 a0 = instance.problem.starts[0];
    const Pose2 a1 = offsetAlongHeading(a0, step);
    const Pose2 a2 = offsetAlongHeading(a1, step);
    solution.trajectories.push_back({{0.0, a0, Direction::Forward},
                                     {1.0, a1, Direction::Forward},
                                     {2.0, a2, Direction::Stopped},
                                     {3.0, a2, Direction::Stopped},
                                     {4.0, a2, Direction::Stopped}});
    const Pose2 b0 = instance.problem.starts[1];
    const Pose2 b1 = offsetAlongHeading(b0, step);
    const Pose2 b3 = offsetAlongHeading(b1, step);
    solution.trajectories.push_back({{0.0, b0, Direction::Forward},
                                     {1.0, b1, Direction::Stopped},
                                     {2.0, b1, Direction::Forward},
                                     {3.0, b3, Direction::Forward},
                                     {4.0, offsetAlongHeading(b3, 0.5 * step), Direction::Stopped}});
    EXPECT_EQ(arrivalTimes(solution.trajectories), (std::vector<double>{2.0, 4.0}));

    const ClcbsStatistics statistics = clcbsStatistics(instance, solution);
    EXPECT_NEAR(statistics.makespan, 4.0 * 2.118, 1e-9);
    EXPECT_NEAR(statistics.flowtime, 6.0 * 2.118, 1e-9);

    const std::string path = (directory_ / "solution.yaml").string();
    writeClcbsSolution(path, instance, solution);
    const YAML::Node written = YAML::LoadFile(path);
    EXPECT_DOUBLE_EQ(written["statistics"]["cost"].as<double>(), 12.5);
    EXPECT_NEAR(written["statistics"]["makespan"].as<double>(), 8.472, 1e-9);
    EXPECT_NEAR(written["statistics"]["flowtime"].as<double>(), 12.708, 1e-9);
    EXPECT_DOUBLE_EQ(written["statistics"]["runtime"].as<double>(), 0.25);
    const YAML::Node agent0 = written["schedule"]["agent0"];
    ASSERT_EQ(agent0.size(), 3u);  // ends on arrival, as the original's schedules do
    EXPECT_EQ(agent0[2]["t"].as<int>(), 2);
    EXPECT_NEAR(agent0[2]["x"].as<double>(), 10.0 + 2.0 * 2.118, 1e-9);
    const YAML::Node agent1 = written["schedule"]["agent1"];
    ASSERT_EQ(agent1.size(), 5u);
    // Our yaw -3.14 is written back clockwise-positive: 3.14.
    EXPECT_NEAR(agent1[0]["yaw"].as<double>(), 3.14, 1e-9);
    EXPECT_EQ(agent1[4]["t"].as<int>(), 4);
    EXPECT_FALSE(written["schedule"]["agent2"].IsDefined());
}

TEST_F(ClcbsInstanceFormatTest, FailedWriteLeavesNoFile)
{
    const ClcbsInstance instance = readClcbsInstance(writeFile("valid.yaml", kValidInstance));
    MultiRobotSolution oneTrajectoryShort;
    oneTrajectoryShort.status = PlanningStatus::Solved;
    oneTrajectoryShort.trajectories.push_back({{0.0, instance.problem.starts[0], Direction::Stopped}});
    const std::string path = (directory_ / "solution.yaml").string();
    EXPECT_THROW(writeClcbsSolution(path, instance, oneTrajectoryShort), std::runtime_error);
    EXPECT_FALSE(fs::exists(path));
    EXPECT_THROW(writeClcbsSolution((directory_ / "missing" / "solution.yaml").string(), instance, oneTrajectoryShort),
                 std::runtime_error);
    EXPECT_EQ(std::distance(fs::directory_iterator(directory_), fs::directory_iterator{}), 1);  // valid.yaml
}

namespace
{
    // CSDO's convention: every obstacle [x, y, r] with its own radius, yaw counter-clockwise-positive.
    const std::string kCsdoInstance = R"(agents:
  - start: [10, 2, 0.5]
    name: agent0
    goal: [20, 14, -1.2]
  - start: [30, 30, 3.0]
    name: agent1
    goal: [5, 5, -3.1]
map:
  dimensions: [50, 40]
  obstacles:
  - [25.5, 20.25, 0.5]
  - [40.0, 10.0, 2.25]
)";
}  // namespace

TEST_F(ClcbsInstanceFormatTest, CsdoObstaclesKeepTheirRadiusAndYawIsCounterClockwise)
{
    for (const ClcbsFormat format : {ClcbsFormat::Auto, ClcbsFormat::Csdo})
    {
        const ClcbsInstance instance = readClcbsInstance(writeFile("csdo.yaml", kCsdoInstance), format);
        EXPECT_EQ(instance.format, ClcbsFormat::Csdo);
        const std::vector<Circle> &discs = instance.problem.environment.circleObstacles;
        ASSERT_EQ(discs.size(), 2u);
        EXPECT_DOUBLE_EQ(discs[0].centerX, 25.5);
        EXPECT_DOUBLE_EQ(discs[0].centerY, 20.25);
        EXPECT_DOUBLE_EQ(discs[0].radius, 0.5);
        EXPECT_DOUBLE_EQ(discs[1].radius, 2.25);
        // No sign change: the file's yaw is ours.
        EXPECT_DOUBLE_EQ(instance.problem.starts[0].yaw, 0.5);
        EXPECT_DOUBLE_EQ(instance.problem.goals[0].yaw, -1.2);
        EXPECT_DOUBLE_EQ(instance.problem.starts[1].yaw, 3.0);
        EXPECT_DOUBLE_EQ(instance.problem.goals[1].yaw, -3.1);
        // The car and the search are CL-CBS's.
        EXPECT_NEAR(instance.problem.robots[0].minTurningRadius(), 3.0, 1e-12);
        EXPECT_EQ(instance.parameters.batchSize, 10u);
    }
    // A map with no obstacles at all is CSDO's (CL-CBS's generator always writes a placeholder).
    const ClcbsInstance empty = readClcbsInstance(writeFile(
        "empty.yaml", "agents:\n  - {name: a, start: [1, 2, 0.3], goal: [8, 9, 0]}\nmap: {dimensions: [10, 10]}\n"));
    EXPECT_EQ(empty.format, ClcbsFormat::Csdo);
    EXPECT_DOUBLE_EQ(empty.problem.starts[0].yaw, 0.3);
    // Each convention rejects the other's obstacles, naming the first one.
    expectRejectedAs(kCsdoInstance, ClcbsFormat::Clcbs, "map.obstacles[0]");
    expectRejectedAs(kValidInstance, ClcbsFormat::Csdo, "map.obstacles[0]");
    expectRejectedAs(replaced(kCsdoInstance, "[40.0, 10.0, 2.25]", "[40.0, 10.0, 0]"), ClcbsFormat::Auto,
                     "map.obstacles[1][2]");
    expectRejectedAs(replaced(kCsdoInstance, "[40.0, 10.0, 2.25]", "[40.0, 10.0]"), ClcbsFormat::Auto,
                     "map.obstacles[1]");
}

TEST_F(ClcbsInstanceFormatTest, CsdoSolutionKeepsTheFilesYawConvention)
{
    const ClcbsInstance instance = readClcbsInstance(writeFile("csdo.yaml", kCsdoInstance));
    MultiRobotSolution solution;
    solution.status = PlanningStatus::Solved;
    for (std::size_t i = 0; i < 2; ++i)
        solution.trajectories.push_back({{0.0, instance.problem.starts[i], Direction::Forward},
                                         {1.0, instance.problem.goals[i], Direction::Stopped}});
    const std::string path = (directory_ / "solution.yaml").string();
    writeClcbsSolution(path, instance, solution);
    const YAML::Node written = YAML::LoadFile(path);
    EXPECT_NEAR(written["schedule"]["agent0"][0]["yaw"].as<double>(), 0.5, 1e-12);
    EXPECT_NEAR(written["schedule"]["agent0"][1]["yaw"].as<double>(), -1.2, 1e-12);
    EXPECT_NEAR(written["schedule"]["agent1"][0]["yaw"].as<double>(), 3.0, 1e-12);
}
