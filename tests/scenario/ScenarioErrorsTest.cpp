// Every kind of bad input gets one InputError naming the file, the key path and the offending value.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <ompl/util/Console.h>

#include "ScenarioTestSupport.h"
#include "ompl_pushr/io/InputError.h"
#include "ompl_pushr/io/ScenarioLoader.h"

using namespace ompl_pushr;
using ompl_pushr::test::kFormatA;
using ompl_pushr::test::kFormatB;
using ompl_pushr::test::replaced;

namespace
{
    /** The InputError that parsing \e text throws; a test failure if it throws nothing (or anything else). */
    InputError errorFor(const std::string &text, const std::string &source = "bad.yaml")
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        try
        {
            parseScenario(text, source);
        }
        catch (const InputError &error)
        {
            EXPECT_EQ(error.file(), source);
            const std::string message = error.what();
            EXPECT_EQ(message.find('\n'), std::string::npos) << "message spans lines: " << message;
            EXPECT_EQ(message.rfind(source + ": ", 0), 0u) << message;
            if (!error.key().empty())
                EXPECT_NE(message.find(error.key()), std::string::npos) << message;
            if (!error.value().empty())
                EXPECT_NE(message.find("(got " + error.value() + ")"), std::string::npos) << message;
            return error;
        }
        ADD_FAILURE() << "no InputError for:\n" << text;
        return InputError(source, "", "");
    }

    bool has(const std::string &text, const std::string &part)
    {
        return text.find(part) != std::string::npos;
    }
}  // namespace

TEST(ScenarioErrors, FixturesAreValid)
{
    EXPECT_NO_THROW(parseScenario(kFormatA, "a.yaml"));
    EXPECT_NO_THROW(parseScenario(kFormatB, "b.yaml"));
}

TEST(ScenarioErrors, EmptyFile)
{
    EXPECT_TRUE(has(errorFor("").problem(), "the file is empty"));
    EXPECT_TRUE(has(errorFor("  \n\n").problem(), "the file is empty"));
    EXPECT_TRUE(has(errorFor("# only a comment\n").problem(), "holds no keys"));
}

TEST(ScenarioErrors, NotYaml)
{
    const InputError words = errorFor("just some words");
    EXPECT_TRUE(has(words.problem(), "not a PuSHR scenario"));
    EXPECT_EQ(words.value(), "just some words");

    const InputError list = errorFor("- 1\n- 2\n");
    EXPECT_TRUE(has(list.problem(), "expected a YAML mapping"));
    EXPECT_EQ(list.value(), "[1, 2]");

    const InputError syntax = errorFor("num_agent: 2\nscale: 2: 3\n");
    EXPECT_TRUE(has(syntax.problem(), "not valid YAML: line 2, column")) << syntax.what();
    EXPECT_EQ(syntax.value(), "scale: 2: 3");

    EXPECT_TRUE(has(errorFor(std::string("num_agent: 2\0\x01\x02", 15)).problem(), "NUL"));
}

TEST(ScenarioErrors, UnclosedBracketReportsYamlCppsPositionAndTheOpener)
{
    // car1's waypoints list (line 11, column 14) loses its closing bracket.
    const InputError error = errorFor(replaced(kFormatA, "[[1, 4, 1.5708], [4, 6, 0]]", "[[1, 4, 1.5708], [4, 6, 0]"));
    EXPECT_TRUE(has(error.problem(), "not valid YAML: line ")) << error.what();
    EXPECT_TRUE(has(error.problem(), "end of sequence flow not found")) << error.what();
    EXPECT_TRUE(has(error.problem(), "the bracket opened at line 11, column 14 is never closed")) << error.what();

    const InputError brace = errorFor(replaced(kFormatA, "randomness: [0, 0, 0]", "randomness: {dx: 0"));
    EXPECT_TRUE(has(brace.problem(), "end of map flow not found")) << brace.what();
    EXPECT_TRUE(has(brace.problem(), "line 8, column 13")) << brace.what();
}

TEST(ScenarioErrors, MissingKey)
{
    EXPECT_EQ(errorFor(replaced(kFormatA, "scale: 2\n", "")).key(), "scale");
    EXPECT_EQ(errorFor(replaced(kFormatA, "maxy: 6\n", "")).key(), "maxy");
    EXPECT_EQ(errorFor(replaced(kFormatA, "num_agent: 2\n", "")).key(), "num_agent");
    EXPECT_EQ(errorFor(replaced(kFormatA, "  start: [4, 0, 1.5708]\n", "")).key(), "car2.start");
    EXPECT_EQ(errorFor(replaced(kFormatA, "  waypoints: [[1, 4, 1.5708], [4, 6, 0]]\n", "")).key(), "car1.waypoints");
    EXPECT_EQ(errorFor(replaced(kFormatB, "num_task: 3\n", "")).key(), "num_task");
    // car2 absent while car3 exists: the count is right, the entry is missing.
    const InputError gap =
        errorFor(replaced(kFormatB, "car2: [4, 0, 1.5708]", "car3: [4, 0, 1.5708]") + "car4: [2, 0, 0]\n");
    EXPECT_EQ(gap.key(), "car2");
    EXPECT_TRUE(has(gap.problem(), "missing key (num_agent is 2)"));
    const InputError task = errorFor(replaced(kFormatB, "task2:", "task7:"));
    EXPECT_EQ(task.key(), "task2");
}

TEST(ScenarioErrors, WrongType)
{
    const InputError scale = errorFor(replaced(kFormatA, "scale: 2", "scale: big"));
    EXPECT_EQ(scale.key(), "scale");
    EXPECT_EQ(scale.value(), "big");
    EXPECT_TRUE(has(scale.problem(), "expected a number"));

    const InputError component = errorFor(replaced(kFormatA, "[0, 6, 3.1415]", "[west, 6, 3.1415]"));
    EXPECT_EQ(component.key(), "car2.waypoints[1][0]");
    EXPECT_EQ(component.value(), "west");

    const InputError start = errorFor(replaced(kFormatA, "start: [0, 0, 1.5708]", "start: {x: 0, y: 0}"));
    EXPECT_EQ(start.key(), "car1.start");
    EXPECT_EQ(start.value(), "{x: 0, y: 0}");
    EXPECT_TRUE(has(start.problem(), "expected a pose [x, y, yaw]"));

    const InputError shortPose = errorFor(replaced(kFormatB, "car2: [4, 0, 1.5708]", "car2: [4, 0]"));
    EXPECT_EQ(shortPose.key(), "car2");
    EXPECT_EQ(shortPose.value(), "[4, 0]");

    const InputError count = errorFor(replaced(kFormatA, "num_agent: 2", "num_agent: 1.5"));
    EXPECT_EQ(count.key(), "num_agent");
    EXPECT_EQ(count.value(), "1.5");

    const InputError empty = errorFor(replaced(kFormatA, "minx: 0", "minx:"));
    EXPECT_EQ(empty.key(), "minx");
    EXPECT_TRUE(has(empty.problem(), "has no value"));

    const InputError list = errorFor(replaced(kFormatA, "waypoints: [[1, 4, 1.5708], [4, 6, 0]]", "waypoints: 7"));
    EXPECT_EQ(list.key(), "car1.waypoints");
    EXPECT_EQ(list.value(), "7");

    // Mixing formats: car2 written as a bare pose in a format A file.
    const InputError mixed =
        errorFor(replaced(kFormatA, "car2:\n  start: [4, 0, 1.5708]\n  waypoints", "car2: [4, 0, 0]\nx"));
    EXPECT_EQ(mixed.key(), "car2");
    EXPECT_TRUE(has(mixed.problem(), "format A"));

    const InputError firstCar = errorFor(replaced(kFormatB, "car1: [0, 0, 1.5708]", "car1: here"));
    EXPECT_EQ(firstCar.key(), "car1");
    EXPECT_EQ(firstCar.value(), "here");
}

TEST(ScenarioErrors, NanAndInfinity)
{
    const InputError nan = errorFor(replaced(kFormatA, "minx: 0", "minx: .nan"));
    EXPECT_EQ(nan.key(), "minx");
    EXPECT_EQ(nan.value(), ".nan");
    EXPECT_TRUE(has(nan.problem(), "finite"));

    const InputError inf = errorFor(replaced(kFormatA, "[4, 6, 0]", "[4, 6, -.inf]"));
    EXPECT_EQ(inf.key(), "car1.waypoints[1][2]");
    EXPECT_EQ(inf.value(), "-.inf");

    EXPECT_EQ(errorFor(replaced(kFormatB, "car2: [4, 0, 1.5708]", "car2: [nan, 0, 1.5708]")).key(), "car2[0]");
    const InputError huge = errorFor(replaced(kFormatB, "scale: 2", "scale: 1e999"));
    EXPECT_EQ(huge.key(), "scale");
    EXPECT_TRUE(has(huge.problem(), "finite"));
}

TEST(ScenarioErrors, CountsLargerThanTheEntriesGiven)
{
    const InputError agents = errorFor(replaced(kFormatA, "num_agent: 2", "num_agent: 3"));
    EXPECT_EQ(agents.key(), "num_agent");
    EXPECT_EQ(agents.value(), "3");
    EXPECT_TRUE(has(agents.problem(), "larger than the number of car entries given (2)"));

    const InputError tasks = errorFor(replaced(kFormatB, "num_task: 3", "num_task: 5"));
    EXPECT_EQ(tasks.key(), "num_task");
    EXPECT_EQ(tasks.value(), "5");
    EXPECT_TRUE(has(tasks.problem(), "task entries given (3)"));

    EXPECT_EQ(errorFor(replaced(kFormatA, "num_agent: 2", "num_agent: 100000000")).key(), "num_agent");
    EXPECT_EQ(errorFor(replaced(kFormatA, "num_agent: 2", "num_agent: -1")).key(), "num_agent");
}

TEST(ScenarioErrors, ZeroRobotsOrBlocks)
{
    const InputError robots = errorFor(replaced(kFormatA, "num_agent: 2", "num_agent: 0"));
    EXPECT_EQ(robots.key(), "num_agent");
    EXPECT_TRUE(has(robots.problem(), "needs robots"));

    const InputError tasks = errorFor(replaced(kFormatB, "num_task: 3", "num_task: 0"));
    EXPECT_EQ(tasks.key(), "num_task");
    EXPECT_TRUE(has(tasks.problem(), "needs blocks"));

    std::string noWaypoints = replaced(kFormatA, "num_waypoint: 2\n", "");
    noWaypoints = replaced(noWaypoints, "waypoints: [[1, 4, 1.5708], [4, 6, 0]]", "waypoints: []");
    noWaypoints = replaced(noWaypoints, "waypoints: [[3, 4, 1.5708], [0, 6, 3.1415]]", "waypoints: []");
    EXPECT_TRUE(has(errorFor(noWaypoints).problem(), "needs blocks"));

    EXPECT_EQ(errorFor("num_agent: 0\nscale: 2\nminx: 0\nminy: 0\nmaxx: 4\nmaxy: 6\n").key(), "num_agent");
}

TEST(ScenarioErrors, PoseOutsideTheBounds)
{
    const InputError start = errorFor(replaced(kFormatA, "start: [0, 0, 1.5708]", "start: [5, 0, 1.5708]"));
    EXPECT_EQ(start.key(), "car1.start");
    EXPECT_EQ(start.value(), "[5, 0, 1.5708]");
    EXPECT_TRUE(has(start.problem(), "outside the workspace x in [0, 4], y in [0, 6]"));

    const InputError goal = errorFor(replaced(kFormatB, "[2, 5, 1.5708]", "[2, 6.01, 1.5708]"));
    EXPECT_EQ(goal.key(), "task3[1]");
    EXPECT_EQ(goal.value(), "[2, 6.01, 1.5708]");

    const InputError obstacle = errorFor(kFormatB + "obstacles: [{circle: [-1, 3, 0.2]}]\n");
    EXPECT_EQ(obstacle.key(), "obstacles[0].circle");
}

TEST(ScenarioErrors, InvertedBounds)
{
    std::string swapped = replaced(kFormatA, "minx: 0", "minx: 4");
    swapped = replaced(swapped, "maxx: 4", "maxx: 0");
    const InputError x = errorFor(swapped);
    EXPECT_EQ(x.key(), "maxx");
    EXPECT_EQ(x.value(), "0");
    EXPECT_TRUE(has(x.problem(), "greater than minx = 4"));

    const InputError y = errorFor(replaced(kFormatA, "maxy: 6", "maxy: 0"));
    EXPECT_EQ(y.key(), "maxy");
    EXPECT_TRUE(has(y.problem(), "inverted bounds"));
}

TEST(ScenarioErrors, TwoBlocksAtOnePlace)
{
    const InputError starts = errorFor(replaced(kFormatA, "[3, 4, 1.5708]", "[1.05, 4, 0]"));
    EXPECT_EQ(starts.key(), "car2.waypoints[0]");
    EXPECT_EQ(starts.value(), "[1.05, 4, 0]");
    EXPECT_TRUE(has(starts.problem(), "0.05 m from car1.waypoints[0], closer than the block size 0.1 m"))
        << starts.what();

    const InputError goals = errorFor(replaced(kFormatB, "[2, 5, 1.5708]", "[4, 6, 1.5708]"));
    EXPECT_EQ(goals.key(), "task3[1]");
    EXPECT_TRUE(has(goals.problem(), "from task1[1]"));

    // A larger block_size makes blocks that were apart collide.
    const InputError size = errorFor(kFormatB + "block_size: 2.5\n");
    EXPECT_TRUE(has(size.problem(), "closer than the block size 2.5 m")) << size.what();
}

TEST(ScenarioErrors, TaskOrWaypointListWithOnePose)
{
    std::string single = replaced(kFormatA, "num_waypoint: 2\n", "");
    single = replaced(single, "waypoints: [[1, 4, 1.5708], [4, 6, 0]]", "waypoints: [[1, 4, 1.5708]]");
    const InputError waypoint = errorFor(single);
    EXPECT_EQ(waypoint.key(), "car1.waypoints");
    EXPECT_TRUE(has(waypoint.problem(), "has 1 pose"));

    const InputError task =
        errorFor(replaced(kFormatB, "task2: [[3, 4, 1.5708], [0, 6, 3.1415]]", "task2: [[3, 4, 1.5708]]"));
    EXPECT_EQ(task.key(), "task2");
    EXPECT_TRUE(has(task.problem(), "has 1 pose; a task needs a block start and a goal pose"));

    const InputError three = errorFor(
        replaced(kFormatB, "task2: [[3, 4, 1.5708], [0, 6, 3.1415]]", "task2: [[3, 4, 0], [0, 6, 0], [1, 1, 0]]"));
    EXPECT_EQ(three.key(), "task2");
}

TEST(ScenarioErrors, OddWaypointCount)
{
    const InputError count = errorFor(replaced(kFormatA, "num_waypoint: 2", "num_waypoint: 3"));
    EXPECT_EQ(count.key(), "num_waypoint");
    EXPECT_EQ(count.value(), "3");

    std::string odd = replaced(kFormatA, "num_waypoint: 2\n", "");
    odd = replaced(odd, "[[3, 4, 1.5708], [0, 6, 3.1415]]", "[[3, 4, 1.5708], [0, 6, 3.1415], [2, 2, 0]]");
    const InputError list = errorFor(odd);
    EXPECT_EQ(list.key(), "car2.waypoints");
    EXPECT_TRUE(has(list.problem(), "odd number of poses (3)"));

    const InputError mismatch = errorFor(
        replaced(kFormatA, "[[3, 4, 1.5708], [0, 6, 3.1415]]", "[[3, 4, 0], [0, 6, 0], [2, 2, 0], [1, 1, 0]]"));
    EXPECT_EQ(mismatch.key(), "car2.waypoints");
    EXPECT_TRUE(has(mismatch.problem(), "has 4 poses but num_waypoint is 2"));

    EXPECT_EQ(errorFor(replaced(kFormatB, "num_waypoint: 2", "num_waypoint: 4")).key(), "num_waypoint");
}

TEST(ScenarioErrors, NonPositiveScale)
{
    for (const std::string value : {"0", "-2"})
    {
        const InputError error = errorFor(replaced(kFormatA, "scale: 2", "scale: " + value));
        EXPECT_EQ(error.key(), "scale");
        EXPECT_EQ(error.value(), value);
        EXPECT_TRUE(has(error.problem(), "must be positive"));
    }
}

TEST(ScenarioErrors, RandomnessNotThreeNumbers)
{
    const InputError two = errorFor(replaced(kFormatA, "randomness: [0, 0, 0]", "randomness: [0, 0]"));
    EXPECT_EQ(two.key(), "randomness");
    EXPECT_EQ(two.value(), "[0, 0]");
    EXPECT_TRUE(has(two.problem(), "expected 3 numbers [dx, dy, dyaw]"));

    EXPECT_EQ(errorFor(replaced(kFormatA, "randomness: [0, 0, 0]", "randomness: 0.1")).key(), "randomness");
    const InputError word = errorFor(replaced(kFormatA, "randomness: [0, 0, 0]", "randomness: [0, 0, some]"));
    EXPECT_EQ(word.key(), "randomness[2]");
    EXPECT_EQ(word.value(), "some");
    EXPECT_EQ(errorFor(replaced(kFormatA, "randomness: [0, 0, 0]", "randomness: [0, -0.1, 0]")).key(), "randomness[1]");
}

TEST(ScenarioErrors, DuplicateKey)
{
    const InputError error = errorFor(replaced(kFormatA, "scale: 2\n", "scale: 2\nscale: 4\n"));
    EXPECT_EQ(error.key(), "scale");
    EXPECT_TRUE(has(error.problem(), "duplicate key"));
    EXPECT_EQ(errorFor(replaced(kFormatA, "  start: [0, 0, 1.5708]\n", "  start: [0, 0, 1.5708]\n  start: [1, 0, 0]\n"))
                  .key(),
              "car1.start");
}

TEST(ScenarioErrors, BadObstacles)
{
    EXPECT_EQ(errorFor(kFormatB + "obstacles: {box: [1, 1, 0, 1, 1]}\n").key(), "obstacles");
    EXPECT_EQ(errorFor(kFormatB + "obstacles: [{box: [1, 1, 0, 1]}]\n").key(), "obstacles[0].box");
    EXPECT_EQ(errorFor(kFormatB + "obstacles: [{box: [1, 1, 0, 1, 0]}]\n").key(), "obstacles[0].box[4]");
    EXPECT_EQ(errorFor(kFormatB + "obstacles: [{circle: [1, 1, -0.5]}]\n").key(), "obstacles[0].circle[2]");
    EXPECT_TRUE(has(errorFor(kFormatB + "obstacles: [{triangle: [1, 1, 1]}]\n").problem(), "exactly one shape"));
    EXPECT_TRUE(
        has(errorFor(kFormatB + "obstacles: [{box: [1, 1, 0, 1, 1], circle: [1, 1, 1]}]\n").problem(), "exactly one"));

    const InputError blocked =
        errorFor(kFormatB + "obstacles: [{circle: [0.5, 0.5, 0.2]}, {box: [2, 2, 0.5, 1, 0.3]}]\n");
    EXPECT_EQ(blocked.key(), "task3[0]");
    EXPECT_TRUE(has(blocked.problem(), "block starts inside obstacles[1]"));

    const InputError car = errorFor(kFormatB + "obstacles: [{circle: [4, 0, 0.3]}]\n");
    EXPECT_EQ(car.key(), "car2");
    EXPECT_TRUE(has(car.problem(), "the car's footprint at its start overlaps obstacles[0]")) << car.problem();
}

TEST(ScenarioErrors, BadBlockSize)
{
    EXPECT_EQ(errorFor(kFormatB + "block_size: 0\n").key(), "block_size");
    EXPECT_EQ(errorFor(kFormatB + "block_size: [0.1]\n").key(), "block_size");
}

TEST(ScenarioErrors, MessagesQuoteLongValuesShortly)
{
    const std::string longList = "[" + std::string(400, '1') + ", 2]";
    const InputError error = errorFor(replaced(kFormatA, "randomness: [0, 0, 0]", "randomness: " + longList));
    EXPECT_LE(error.value().size(), 70u);
    // A self-referencing alias must not make the message (or the loader) loop.
    const InputError alias = errorFor(replaced(kFormatA, "randomness: [0, 0, 0]", "randomness: &r [*r, 0]"));
    EXPECT_EQ(alias.key(), "randomness");
}

TEST(ScenarioErrors, FileProblems)
{
    const std::string missing = "/nonexistent/dir/ex42.yaml";
    try
    {
        loadScenario(missing);
        ADD_FAILURE() << "no error for a missing file";
    }
    catch (const InputError &error)
    {
        EXPECT_EQ(error.file(), missing);
        EXPECT_EQ(std::string(error.what()), missing + ": no such file");
    }
    EXPECT_THROW(loadScenario(OMPL_PUSHR_SOURCE_DIR "/data/scenarios"), InputError);

    const auto path =
        std::filesystem::temp_directory_path() / ("ompl_pushr_empty_" + std::to_string(::getpid()) + ".yaml");
    std::ofstream(path).close();
    try
    {
        loadScenario(path.string());
        ADD_FAILURE() << "no error for an empty file";
    }
    catch (const InputError &error)
    {
        EXPECT_EQ(error.file(), path.string());
        EXPECT_TRUE(has(error.problem(), "empty"));
    }
    std::filesystem::remove(path);
}
