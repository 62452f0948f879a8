// ScenarioGenerator: every scenario it makes is one the loader accepts, the same per seed, inside the ranges
// asked for, and placed by its stated spacing rules (checked here from the scenario alone).
#include <algorithm>
#include <cmath>
#include <set>

#include <gtest/gtest.h>

#include "ompl_pushr/io/ScenarioLoader.h"
#include "ompl_pushr/io/ScenarioYaml.h"
#include "ompl_pushr/scenario/ScenarioGenerator.h"
#include "ompl_pushr/validity/Collision2D.h"
#include "ompl_pushr/validity/Footprint.h"

using namespace ompl_pushr;

namespace
{
    constexpr std::uint64_t kSeed = 20261217;
    constexpr std::size_t kCount = 40;

    const std::vector<Scenario> &defaultSet()
    {
        static const std::vector<Scenario> set = ScenarioGenerator().generateSet(kSeed, kCount);
        return set;
    }

    void expectSamePose(const Pose2 &a, const Pose2 &b, const std::string &what)
    {
        EXPECT_EQ(a.x, b.x) << what;
        EXPECT_EQ(a.y, b.y) << what;
        EXPECT_EQ(a.yaw, b.yaw) << what;
    }

    bool onBorderFacingIn(const Pose2 &start, const WorkspaceBounds &b)
    {
        const double eps = 1e-9;
        return (std::abs(start.y - b.minY) < eps && std::abs(start.yaw - M_PI / 2) < 1e-3) ||
               (std::abs(start.y - b.maxY) < eps && std::abs(start.yaw + M_PI / 2) < 1e-3) ||
               (std::abs(start.x - b.minX) < eps && std::abs(start.yaw) < 1e-3) ||
               (std::abs(start.x - b.maxX) < eps && std::abs(std::abs(start.yaw) - M_PI) < 2e-3);
    }
}  // namespace

TEST(ScenarioGenerator, EveryScenarioLoadsWithoutWarningsAndReadsBackBitForBit)
{
    for (const Scenario &generated : defaultSet())
    {
        SCOPED_TRACE(generated.name);
        const std::string text = formatScenarioYaml(generated);
        std::vector<std::string> warnings;
        Scenario loaded;
        ASSERT_NO_THROW(loaded = parseScenario(text, generated.name + ".yaml", &warnings)) << text;
        EXPECT_TRUE(warnings.empty()) << warnings.front();
        EXPECT_EQ(loaded.name, generated.name);
        EXPECT_EQ(loaded.format, generated.format);
        EXPECT_EQ(loaded.scale, generated.scale);
        EXPECT_EQ(loaded.bounds.maxX, generated.bounds.maxX);
        EXPECT_EQ(loaded.bounds.maxY, generated.bounds.maxY);
        ASSERT_EQ(loaded.robotCount(), generated.robotCount());
        for (std::size_t k = 0; k < loaded.robotCount(); ++k)
            expectSamePose(loaded.robots[k].start, generated.robots[k].start, generated.robots[k].name);
        ASSERT_EQ(loaded.blockCount(), generated.blockCount());
        for (std::size_t j = 0; j < loaded.blockCount(); ++j)
        {
            EXPECT_EQ(loaded.blocks[j].name, generated.blocks[j].name);
            expectSamePose(loaded.blocks[j].start, generated.blocks[j].start, generated.blocks[j].name);
            expectSamePose(loaded.blocks[j].goal, generated.blocks[j].goal, generated.blocks[j].name);
        }
        ASSERT_EQ(loaded.boxObstacles.size(), generated.boxObstacles.size());
        for (std::size_t o = 0; o < loaded.boxObstacles.size(); ++o)
        {
            EXPECT_EQ(loaded.boxObstacles[o].centerX, generated.boxObstacles[o].centerX);
            EXPECT_EQ(loaded.boxObstacles[o].halfLength, generated.boxObstacles[o].halfLength);
            EXPECT_EQ(loaded.boxObstacles[o].yaw, generated.boxObstacles[o].yaw);
        }
        EXPECT_EQ(loaded.givenAssignment, generated.givenAssignment);
        EXPECT_EQ(formatScenarioYaml(loaded), text) << "a loaded file writes back to the same text";
    }
}

TEST(ScenarioGenerator, SameSeedSameFilesWhateverTheCount)
{
    const ScenarioGenerator generator;
    const std::vector<Scenario> shortSet = generator.generateSet(kSeed, 5);
    for (std::size_t i = 0; i < shortSet.size(); ++i)
        EXPECT_EQ(formatScenarioYaml(shortSet[i]), formatScenarioYaml(defaultSet()[i])) << i;
    EXPECT_EQ(formatScenarioYaml(generator.generate(kSeed, 37)), formatScenarioYaml(defaultSet()[37]));
    EXPECT_NE(formatScenarioYaml(generator.generate(kSeed + 1, 0)), formatScenarioYaml(defaultSet()[0]));
    EXPECT_EQ(shortSet[3].name, "gen20261217_0003");
}

TEST(ScenarioGenerator, DefaultSetCoversEveryRangeOfTheIssue)
{
    std::set<std::size_t> robots, blocks, obstacles;
    std::set<double> scales, widths, heights;
    std::set<ScenarioFormat> formats;
    bool fewerRobots = false, moreRobots = false;
    for (const Scenario &s : defaultSet())
    {
        robots.insert(s.robotCount());
        blocks.insert(s.blockCount());
        obstacles.insert(s.boxObstacles.size());
        scales.insert(s.scale);
        widths.insert(s.bounds.width());
        heights.insert(s.bounds.height());
        formats.insert(s.format);
        fewerRobots = fewerRobots || s.robotCount() < s.blockCount();
        moreRobots = moreRobots || s.robotCount() > s.blockCount();
        EXPECT_GE(s.robotCount(), 2u);
        EXPECT_LE(s.robotCount(), 4u);
        EXPECT_GE(s.blockCount(), 2u);
        EXPECT_LE(s.blockCount(), 4u);
        EXPECT_LE(s.boxObstacles.size(), 4u);
        EXPECT_GE(s.bounds.width(), 3.0);
        EXPECT_LE(s.bounds.width(), 6.0);
        EXPECT_GE(s.bounds.height(), 4.0);
        EXPECT_LE(s.bounds.height(), 8.0);
        EXPECT_TRUE(s.scale == 2.0 || s.scale == 4.0);
    }
    EXPECT_EQ(robots, (std::set<std::size_t>{2, 3, 4}));
    EXPECT_EQ(blocks, (std::set<std::size_t>{2, 3, 4}));
    EXPECT_EQ(obstacles, (std::set<std::size_t>{0, 1, 2, 3, 4}));
    EXPECT_EQ(scales, (std::set<double>{2.0, 4.0}));
    EXPECT_EQ(formats.size(), 2u);
    EXPECT_TRUE(widths.count(3.0) && widths.count(6.0)) << "both ends of the width range";
    EXPECT_TRUE(heights.count(4.0) && heights.count(8.0)) << "both ends of the height range";
    EXPECT_TRUE(fewerRobots && moreRobots) << "n < m and n > m both occur";
}

TEST(ScenarioGenerator, NarrowSettingsAreHonoured)
{
    ScenarioGeneratorSettings settings;
    settings.robots = {3, 3};
    settings.blocks = {2, 2};
    settings.width = {4.5, 4.5};
    settings.height = {5.0, 6.0};
    settings.scales = {4.0};
    settings.obstacles = {2, 3};
    settings.formats = {ScenarioFormat::PerCarWaypoints};
    for (const Scenario &s : ScenarioGenerator(settings).generateSet(3, 15))
    {
        EXPECT_EQ(s.robotCount(), 3u);
        EXPECT_EQ(s.blockCount(), 2u);
        EXPECT_EQ(s.bounds.width(), 4.5);
        EXPECT_TRUE(s.bounds.height() == 5.0 || s.bounds.height() == 5.5 || s.bounds.height() == 6.0);
        EXPECT_EQ(s.scale, 4.0);
        EXPECT_GE(s.boxObstacles.size(), 2u);
        EXPECT_LE(s.boxObstacles.size(), 3u);
        EXPECT_EQ(s.format, ScenarioFormat::PerCarWaypoints);
        ASSERT_TRUE(s.givenAssignment.has_value());
        std::size_t assigned = 0;
        for (const auto &list : *s.givenAssignment)
        {
            EXPECT_LE(list.size(), 1u) << "m <= n: at most one block per robot";
            assigned += list.size();
        }
        EXPECT_EQ(assigned, 2u);
    }
}

TEST(ScenarioGenerator, SpacingAndPlacementRulesHold)
{
    const ScenarioGeneratorSettings settings;
    const Footprint car = Footprint::planning();
    double closestGoals = 1e9;
    for (const Scenario &s : defaultSet())
    {
        SCOPED_TRACE(s.name);
        for (std::size_t k = 0; k < s.robotCount(); ++k)
        {
            EXPECT_TRUE(onBorderFacingIn(s.robots[k].start, s.bounds))
                << s.robots[k].name << " at " << s.robots[k].start.x << ", " << s.robots[k].start.y << ", "
                << s.robots[k].start.yaw;
            for (std::size_t i = 0; i < k; ++i)
                EXPECT_GE(distanceXY(s.robots[k].start, s.robots[i].start), settings.startSpacing);
            for (const OrientedBox &obstacle : s.boxObstacles)
                EXPECT_FALSE(overlaps(car.inflated(0.1).at(s.robots[k].start), obstacle));
        }
        for (std::size_t j = 0; j < s.blockCount(); ++j)
        {
            const Block &block = s.blocks[j];
            EXPECT_TRUE(s.bounds.contains(block.start.x, block.start.y));
            EXPECT_TRUE(s.bounds.contains(block.goal.x, block.goal.y));
            // A push of 1.5-3 m along a path turning at most 90 degrees: the chord is shorter, but not much.
            const double chord = distanceXY(block.start, block.goal);
            EXPECT_LE(chord, settings.pushLength.max + 0.05);
            EXPECT_GE(chord, 0.85 * settings.pushLength.min);
            EXPECT_LE(std::abs(angleDifference(block.goal.yaw, block.start.yaw)), M_PI / 2 + 0.01);
            for (std::size_t i = 0; i < j; ++i)
            {
                const Block &other = s.blocks[i];
                EXPECT_GE(distanceXY(block.goal, other.goal), settings.goalSpacing);
                EXPECT_GE(distanceXY(block.start, other.start), settings.blockSpacing);
                EXPECT_GE(distanceXY(block.start, other.goal), settings.blockSpacing);
                EXPECT_GE(distanceXY(block.goal, other.start), settings.blockSpacing);
                closestGoals = std::min(closestGoals, distanceXY(block.goal, other.goal));
            }
            for (const OrientedBox &obstacle : s.boxObstacles)
            {
                EXPECT_FALSE(overlaps(OrientedBox::square(block.start, 0.3), obstacle));
                EXPECT_FALSE(overlaps(OrientedBox::square(block.goal, 0.3), obstacle));
                EXPECT_TRUE(insideBounds(obstacle, s.bounds, 0.0));
            }
        }
    }
    EXPECT_LT(closestGoals, settings.goalSpacing + 0.3) << "goals close together must occur";
}

TEST(ScenarioGenerator, BadSettingsAreRefusedAndImpossibleOnesFailClearly)
{
    ScenarioGeneratorSettings upsideDown;
    upsideDown.robots = {4, 2};
    EXPECT_NE(upsideDown.problem().find("robots"), std::string::npos);
    EXPECT_THROW(ScenarioGenerator{upsideDown}, std::invalid_argument);

    ScenarioGeneratorSettings tooClose;
    tooClose.goalSpacing = 0.5;
    EXPECT_THROW(ScenarioGenerator{tooClose}, std::invalid_argument);

    ScenarioGeneratorSettings crowded;
    crowded.robots = {8, 8};
    crowded.blocks = {8, 8};
    crowded.obstacles = {20, 20};
    crowded.width = {2.0, 2.0};
    crowded.height = {2.0, 2.0};
    try
    {
        ScenarioGenerator(crowded).generate(1, 0);
        FAIL() << "8 robots, 8 blocks and 20 obstacles fit in 2 x 2 m?";
    }
    catch (const ScenarioGenerationError &e)
    {
        EXPECT_NE(std::string(e.what()).find("2 x 2 m"), std::string::npos) << e.what();
    }
}

TEST(ScenarioYaml, WritesTheBundledScenariosBackToTheSameValues)
{
    for (const char *stem : {"ex1", "ex4", "ex9", "ex8"})
    {
        const Scenario original =
            loadScenario(std::string(OMPL_PUSHR_SOURCE_DIR) + "/data/scenarios/" + stem + ".yaml");
        const Scenario again = parseScenario(formatScenarioYaml(original), std::string(stem) + ".yaml");
        ASSERT_EQ(again.blockCount(), original.blockCount()) << stem;
        for (std::size_t j = 0; j < again.blockCount(); ++j)
        {
            expectSamePose(again.blocks[j].start, original.blocks[j].start, stem);
            expectSamePose(again.blocks[j].goal, original.blocks[j].goal, stem);
        }
        EXPECT_EQ(again.givenAssignment, original.givenAssignment) << stem;
        EXPECT_EQ(again.format, original.format) << stem;
    }
}
