#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/util/Console.h>

#include "AssignmentTestSupport.h"
#include "ompl_pushr/assignment/AssignmentRanking.h"
#include "ompl_pushr/assignment/ScenarioAssignment.h"
#include "ompl_pushr/io/ScenarioLoader.h"
#include "support/TestData.h"

using namespace ompl_pushr;

namespace
{
    const std::string kScenarios = ompl_pushr::test::sourceDir() + "/data/scenarios/";

    /** The optimal first-round assignments of docs/original-pushr.md §4 (robot -> block, 0-based, -1 idle) and
        their Manhattan costs. */
    struct Expected
    {
        std::vector<int> taskOfRobot;
        double cost;
    };
    const std::map<std::string, Expected> kFirstRound = {
        {"ex1", {{0, 1}, 40}},       {"ex4", {{1, 0}, 64}},        {"ex2", {{1, 2, 0}, 55}},
        {"ex5", {{2, 0, 1}, 49}},    {"ex9", {{0, 1, 2}, 52}},     {"ex3", {{1, 2, 0, 3}, 68}},
        {"ex6", {{2, 0, 3, 1}, 68}}, {"ex8", {{-1, 1, 0, 2}, 47}},
    };

    ScenarioAssignment assign(const Scenario &scenario, double w)
    {
        AssignmentOptions options;
        options.suboptimality = w;
        return assignScenario(scenario, options, ompl::base::timedPlannerTerminationCondition(20.0));
    }

    /** Sum over the robots' pairs of Manhattan distance start -> block -> goal in cells (the
        scenarios have no obstacles). */
    double manhattanCost(const Scenario &scenario, const AssignmentRound &round)
    {
        const GridMap grid = GridMap::covering(scenario.bounds, 1.0 / scenario.scale);
        double cost = 0.0;
        for (std::size_t i = 0; i < round.taskOfRobot.size(); ++i)
        {
            if (round.taskOfRobot[i] < 0)
                continue;
            const Block &block = scenario.blocks[static_cast<std::size_t>(round.taskOfRobot[i])];
            const GridCell start = round.startCells[i];
            const GridCell pickup = grid.cellOf(block.start.x, block.start.y);
            const GridCell delivery = grid.cellOf(block.goal.x, block.goal.y);
            cost += std::abs(start.x - pickup.x) + std::abs(start.y - pickup.y) + std::abs(pickup.x - delivery.x) +
                    std::abs(pickup.y - delivery.y);
        }
        return cost;
    }

    class ScenarioAssignmentTest : public ::testing::TestWithParam<std::string>
    {
    protected:
        void SetUp() override { ompl::msg::setLogLevel(ompl::msg::LOG_WARN); }
    };
}  // namespace

TEST_P(ScenarioAssignmentTest, FirstRoundIsTheOptimalAssignmentOfPushrCodeSection4)
{
    const std::string name = GetParam();
    const Scenario scenario = loadScenario(kScenarios + name + ".yaml");
    const Expected &expected = kFirstRound.at(name);
    for (double w : {1.0, 1.3})
    {
        SCOPED_TRACE(name + " w " + std::to_string(w));
        const ScenarioAssignment result = assign(scenario, w);
        ASSERT_EQ(result.status, PlanningStatus::Solved) << result.message;
        ASSERT_FALSE(result.rounds.empty());
        const AssignmentRound &first = result.rounds.front();
        EXPECT_DOUBLE_EQ(first.assignmentCost, expected.cost);
        EXPECT_DOUBLE_EQ(manhattanCost(scenario, first), expected.cost);
        // ex9 has four and ex6 two optimal first rounds; ties go to the one nearest robot k -> block k,
        // which for both is the one docs/original-pushr.md lists.
        EXPECT_EQ(first.taskOfRobot, expected.taskOfRobot);
        EXPECT_GE(first.cost, first.assignmentCost);
        EXPECT_LE(first.cost, w * first.lowerBound + 1e-9);
        EXPECT_EQ(first.paths.size(), scenario.robotCount());
        EXPECT_EQ(result.grid->cellSize(), 1.0 / scenario.scale);
    }
}

INSTANTIATE_TEST_SUITE_P(PushrScenarios, ScenarioAssignmentTest,
                         ::testing::Values("ex1", "ex4", "ex2", "ex5", "ex9", "ex3", "ex6", "ex8"));

TEST(ScenarioAssignment, TiedOptimaOfEx9AndEx6AllCostTheSame)
{
    // The alternatives docs/original-pushr.md §4 counts: 4 optimal first rounds in ex9, 2 in ex6.
    for (const auto &[name, ties] : std::map<std::string, std::size_t>{{"ex9", 4}, {"ex6", 2}})
    {
        const Scenario scenario = loadScenario(kScenarios + name + ".yaml");
        const std::vector<RankedAssignment> ranking = rankAssignments(scenario);
        const double best = ranking.front().cost;
        std::set<std::vector<int>> firstRounds;
        const double firstRoundCost = kFirstRound.at(name).cost;
        // Group full assignments by their first round; count the first rounds of optimal cost.
        const ScenarioAssignment result = assign(scenario, 1.0);
        ASSERT_EQ(result.status, PlanningStatus::Solved);
        for (const auto &entry : ranking)
        {
            std::vector<int> round(scenario.robotCount(), -1);
            for (std::size_t i = 0; i < entry.blocksOfRobot.size(); ++i)
                if (!entry.blocksOfRobot[i].empty())
                    round[i] = entry.blocksOfRobot[i].front();
            AssignmentRound asRound;
            asRound.taskOfRobot = round;
            for (const Robot &robot : scenario.robots)
                asRound.startCells.push_back(result.grid->cellOf(robot.start.x, robot.start.y));
            if (manhattanCost(scenario, asRound) == firstRoundCost)
                firstRounds.insert(round);
        }
        EXPECT_EQ(firstRounds.size(), ties) << name;
        EXPECT_TRUE(firstRounds.count(result.rounds.front().taskOfRobot)) << name;
        EXPECT_LE(best, result.cost) << name;
    }
}

TEST(ScenarioAssignment, MoreRobotsThanBlocksLeavesTheDearestRobotIdle)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const Scenario scenario = loadScenario(kScenarios + "ex8.yaml");
    const ScenarioAssignment result = assign(scenario, 1.3);
    ASSERT_EQ(result.status, PlanningStatus::Solved) << result.message;
    ASSERT_EQ(result.rounds.size(), 1u);
    EXPECT_EQ(result.blocksOfRobot, (std::vector<std::vector<int>>{{}, {1}, {0}, {2}}));
    // The idle robot (car1) has no path to speak of: it stays where it is.
    EXPECT_EQ(result.rounds[0].paths[0].back(), result.rounds[0].startCells[0]);
}

TEST(ScenarioAssignment, FewerRobotsThanBlocksAssignsInRoundsFromTheGoalCells)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const Scenario scenario = loadScenario(kScenarios + "ex9.yaml");
    const ScenarioAssignment result = assign(scenario, 1.3);
    ASSERT_EQ(result.status, PlanningStatus::Solved) << result.message;
    ASSERT_EQ(result.rounds.size(), 2u);
    // Round 2 starts at the round-1 goal cells (0, 12), (6, 0), (0, 0) (docs/original-pushr.md §4).
    EXPECT_EQ(result.rounds[1].startCells, (std::vector<GridCell>{{0, 12}, {6, 0}, {0, 0}}));
    EXPECT_EQ(result.rounds[1].taskOfRobot, (std::vector<int>{3, -1, -1}));
    EXPECT_DOUBLE_EQ(result.rounds[1].assignmentCost, 20.0);
    EXPECT_EQ(result.blocksOfRobot, (std::vector<std::vector<int>>{{0, 3}, {1}, {2}}));
    EXPECT_DOUBLE_EQ(result.cost, result.rounds[0].cost + result.rounds[1].cost);
}

TEST(ScenarioAssignment, RankingStartsAtTheOptimumAndHasAMedian)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    for (const auto &[name, count] :
         std::map<std::string, std::size_t>{{"ex1", 2}, {"ex3", 24}, {"ex8", 24}, {"ex9", 72}})
    {
        const Scenario scenario = loadScenario(kScenarios + name + ".yaml");
        const std::vector<RankedAssignment> ranking = rankAssignments(scenario);
        ASSERT_EQ(ranking.size(), count) << name;
        for (std::size_t k = 1; k < ranking.size(); ++k)
            EXPECT_LE(ranking[k - 1].cost, ranking[k].cost);
        const ScenarioAssignment result = assign(scenario, 1.0);
        ASSERT_EQ(result.status, PlanningStatus::Solved);
        if (scenario.robotCount() >= scenario.blockCount())
        {
            // One round: the ranking's best is the optimal assignment ECBS-TA starts from.
            EXPECT_DOUBLE_EQ(ranking.front().cost, result.rounds.front().assignmentCost) << name;
            EXPECT_EQ(ranking.front().blocksOfRobot, result.blocksOfRobot) << name;
        }
        else
        {
            // Rounds are optimised one at a time, so the best over all rounds can only be cheaper.
            double greedy = 0.0;
            for (const auto &round : result.rounds)
                greedy += round.assignmentCost;
            EXPECT_LE(ranking.front().cost, greedy) << name;
        }
        const RankedAssignment &median = medianAssignment(ranking);
        EXPECT_EQ(&median, &ranking[ranking.size() / 2]);  // the (floor(k/2)+1)-th of k
        EXPECT_GE(median.cost, ranking.front().cost);
    }
    EXPECT_THROW(medianAssignment({}), std::invalid_argument);
}

TEST(ScenarioAssignment, ObstaclesBlockCellsAndUnreachableBlocksAreInfeasible)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    Scenario scenario = loadScenario(kScenarios + "ex1.yaml");
    // A wall across the arena at y = 2 .. 2.4 m cuts the robots off from the blocks.
    scenario.boxObstacles.push_back(OrientedBox{2.0, 2.2, 0.0, 2.5, 0.2});
    const auto grid = scenarioGrid(scenario);
    EXPECT_FALSE(grid->isFree(grid->cellOf(2.0, 2.2)));
    const ScenarioAssignment result = assign(scenario, 1.3);
    EXPECT_EQ(result.status, PlanningStatus::Infeasible);
    EXPECT_NE(result.message.find("round 1"), std::string::npos);
    EXPECT_THROW(rankAssignments(scenario), std::invalid_argument);
}
