// PushrPlanner beyond the paper's eight scenarios: pushes that need the same place go one after the other,
// a delivered car leaves the way, fine resolutions plan, and impossible scenarios are refused before any
// search with the blocks and the reason named.
#include <algorithm>
#include <cmath>
#include <string>

#include <gtest/gtest.h>
#include <ompl/util/Console.h>

#include "ompl_pushr/io/ScenarioLoader.h"
#include "ompl_pushr/pipeline/PushOrder.h"
#include "ompl_pushr/pipeline/PushrPlanner.h"
#include "ompl_pushr/pipeline/ScenarioFeasibility.h"
#include "ompl_pushr/plan/PlanChecker.h"
#include "ompl_pushr/scenario/ScenarioGenerator.h"
#include "ompl_pushr/validity/Collision2D.h"
#include "support/TestData.h"

using namespace ompl_pushr;

namespace
{
    constexpr double kHalfPi = 1.5707963267948966;

    Scenario emptyWorkspace(double width, double height)
    {
        Scenario scenario;
        scenario.name = "generated";
        scenario.bounds = {0.0, 0.0, width, height};
        scenario.format = ScenarioFormat::PerCarWaypoints;
        return scenario;
    }

    void addBlock(Scenario &scenario, const std::string &name, Pose2 start, Pose2 goal)
    {
        scenario.blocks.push_back({start, goal, 0.1, name});
    }

    /** Two pushes whose goals are 0.92 m apart, converging at right angles: car1 pushes block1 along +x and
        its car, once delivered, stands across the lane in which car2 pushes block2 along +y. */
    Scenario convergingGoals()
    {
        Scenario scenario = emptyWorkspace(4.0, 6.0);
        scenario.robots = {{"car1", {0.0, 2.3, 0.0}}, {"car2", {2.0, 0.0, kHalfPi}}};
        addBlock(scenario, "block1", {1.0, 2.3, 0.0}, {2.6, 2.3, 0.0});
        addBlock(scenario, "block2", {2.0, 1.1, kHalfPi}, {2.0, 3.0, kHalfPi});
        scenario.givenAssignment = std::vector<std::vector<int>>{{0}, {1}};
        return scenario;
    }

    double blockGoalDistance(const Scenario &scenario)
    {
        return distanceXY(scenario.blocks[0].goal, scenario.blocks[1].goal);
    }

    void expectCheckedPlan(const Scenario &scenario, const Plan &plan)
    {
        ASSERT_TRUE(plan.solved()) << plan.message;
        EXPECT_TRUE(plan.valid) << (plan.violations.empty() ? "" : plan.violations.front());
        // The independent checker agrees, and every block ends on its goal.
        const PlanValidationReport report = checkPlan(scenario, plan);
        EXPECT_TRUE(report.valid) << (report.violations.empty() ? "" : report.violations.front());
    }
}  // namespace

TEST(PushOrder, PushesWhoseCarsMeetGoInConsecutiveRounds)
{
    const Scenario scenario = convergingGoals();
    ASSERT_NEAR(blockGoalDistance(scenario), 0.92, 0.01);
    const PushOrder order(scenario, 0.5);
    EXPECT_FALSE(order.sameRoundConflict(0, 1).empty());
    // Neither block must come first: car1's car is in the way only until it leaves.
    EXPECT_TRUE(order.precedence(0, 1).empty());
    EXPECT_TRUE(order.precedence(1, 0).empty());
    EXPECT_FALSE(order.findCycle());
    const std::vector<std::vector<int>> split = order.splitRounds({{0, 1}});
    ASSERT_EQ(split.size(), 2u);
    EXPECT_EQ(split[0], (std::vector<int>{0, -1}));
    EXPECT_EQ(split[1], (std::vector<int>{-1, 1}));
}

TEST(PushrPlanner, ADeliveredCarBacksOutOfTheNextPushesWay)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const Scenario scenario = convergingGoals();
    PushrPlannerParameters parameters;
    parameters.useGivenAssignment = true;
    const Plan plan = PushrPlanner(parameters).plan(scenario);
    expectCheckedPlan(scenario, plan);
    ASSERT_EQ(plan.rounds.size(), 2u);

    // In the second round car1 has no block, yet it drives (backing off, labelled so) out of block2's lane.
    const auto secondRound = std::find_if(plan.segments.begin(), plan.segments.end(),
                                          [](const PlanSegment &segment) { return segment.round == 1; });
    ASSERT_NE(secondRound, plan.segments.end());
    const Pose2 delivered = poseAtTime(plan.trajectories[0], secondRound->startTime);
    const Pose2 parked = plan.trajectories[0].back().pose;
    EXPECT_GT(distanceXY(delivered, parked), 0.25);
    bool backedOff = false;
    for (const TrajectoryPoint &point : plan.trajectories[0])
        if (point.time > secondRound->startTime && point.phase == Phase::BackOff &&
            point.direction == Direction::Reverse)
            backedOff = true;
    EXPECT_TRUE(backedOff);
    // Where car1 waits in the end is clear of block2's delivering car.
    const Footprint car = Footprint::planning(scenario.physics.car);
    const Footprint carrying = Footprint::carrying(0.1, scenario.physics.car);
    EXPECT_FALSE(footprintsOverlap(car, parked, carrying, plan.trajectories[1].back().pose));
}

TEST(PushrPlanner, ConvergingGoalsPlanWithTheTaskAssignmentToo)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const Scenario scenario = convergingGoals();
    expectCheckedPlan(scenario, PushrPlanner().plan(scenario));
}

TEST(PushrPlanner, ScaleFourPlansAtTheCoarseStep)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    Scenario scenario = loadScenario(test::scenarioFile("ex3"));
    scenario.scale = 4.0;
    PushrPlannerParameters parameters;
    EXPECT_DOUBLE_EQ(parameters.planningStepDuration(4.0), 0.5);
    EXPECT_DOUBLE_EQ(parameters.planningStepDuration(1.0), 1.0);
    const Plan plan = PushrPlanner(parameters).plan(scenario);
    expectCheckedPlan(scenario, plan);
    for (const PlanSegment &segment : plan.segments)
        EXPECT_DOUBLE_EQ(segment.problem.stepDuration, 0.5);
}

TEST(PushrPlanner, PushesThatExcludeEachOtherAreSplitIntoRounds)
{
    // Generated scenario 161 of seed 10: two cars, three blocks in 4.5 x 6 m with an obstacle. ECBS-TA gives
    // round 1 two pushes whose approaches exclude each other (whichever car parks first blocks the other; the
    // joint search branches past 30 s): the round is split, one push after the other.
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const Scenario scenario = ScenarioGenerator().generate(10, 161);
    ASSERT_EQ(scenario.robotCount(), 2u);
    ASSERT_EQ(scenario.blockCount(), 3u);
    const Plan plan = PushrPlanner().plan(scenario);
    expectCheckedPlan(scenario, plan);
    ASSERT_EQ(plan.rounds.size(), 3u);
    for (const std::vector<int> &round : plan.rounds)
        EXPECT_EQ(std::count_if(round.begin(), round.end(), [](int block) { return block >= 0; }), 1);
}

TEST(PushrPlanner, ALongJointSearchFallsBackOnPrioritizedPlanning)
{
    // Generated scenario 152 of seed 10: three cars in a 3 x 8 m corridor. CL-CBS finds no joint approach in
    // its first try; the robots planned one after the other do.
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const Scenario scenario = ScenarioGenerator().generate(10, 152);
    PushrPlannerParameters parameters;
    parameters.firstJointSearchLimit = 1.0;
    const Plan plan = PushrPlanner(parameters).plan(scenario);
    expectCheckedPlan(scenario, plan);
    EXPECT_TRUE(std::any_of(plan.segments.begin(), plan.segments.end(),
                            [](const PlanSegment &segment) { return segment.planner == "prioritized"; }));
}

TEST(ScenarioFeasibility, OverlappingGoalsAreNamed)
{
    Scenario scenario = emptyWorkspace(4.0, 6.0);
    scenario.robots = {{"car1", {0.0, 1.0, 0.0}}, {"car2", {0.0, 4.0, 0.0}}};
    addBlock(scenario, "block1", {1.0, 1.0, 0.0}, {3.0, 3.0, 0.0});
    addBlock(scenario, "block2", {1.0, 4.0, 0.0}, {3.05, 3.05, 0.0});
    const auto reason = findInfeasibility(scenario);
    ASSERT_TRUE(reason);
    EXPECT_EQ(*reason, "block1 and block2: their goals overlap");
    const Plan plan = PushrPlanner().plan(scenario);
    EXPECT_EQ(plan.status, PlanningStatus::Infeasible);
    EXPECT_EQ(plan.message, *reason);
    EXPECT_TRUE(plan.segments.empty());
}

TEST(ScenarioFeasibility, SwappedBlocksHaveNoOrder)
{
    // Each block's goal is the other's start: whichever is pushed first lands on the other.
    Scenario scenario = emptyWorkspace(4.0, 6.0);
    scenario.robots = {{"car1", {0.0, 2.0, 0.0}}, {"car2", {4.0, 2.0, -2.0 * kHalfPi}}};
    addBlock(scenario, "block1", {1.5, 2.0, 0.0}, {2.5, 2.0, 0.0});
    addBlock(scenario, "block2", {2.5, 2.0, -2.0 * kHalfPi}, {1.5, 2.0, -2.0 * kHalfPi});
    const auto reason = findInfeasibility(scenario);
    ASSERT_TRUE(reason);
    EXPECT_NE(reason->find("no order of pushes works"), std::string::npos) << *reason;
    EXPECT_NE(reason->find("block1's goal covers block2's start"), std::string::npos) << *reason;
    EXPECT_NE(reason->find("block2's goal covers block1's start"), std::string::npos) << *reason;
}

TEST(ScenarioFeasibility, AGoalNoCarCanReachIsNamedWithTheObstacle)
{
    Scenario scenario = emptyWorkspace(4.0, 6.0);
    scenario.robots = {{"car1", {0.0, 1.0, 0.0}}};
    addBlock(scenario, "block1", {1.0, 1.0, 0.0}, {3.0, 3.0, 0.0});
    // A box right behind the goal, where the delivering car would stand.
    scenario.boxObstacles.push_back(OrientedBox::square({2.6, 3.0, 0.0}, 0.2));
    const auto reason = findInfeasibility(scenario);
    ASSERT_TRUE(reason);
    EXPECT_NE(reason->find("block1: no car can deliver it to its goal"), std::string::npos) << *reason;
    EXPECT_NE(reason->find("box obstacle 1"), std::string::npos) << *reason;
}

TEST(ScenarioFeasibility, ThePaperScenariosAreFeasible)
{
    for (const char *stem : {"ex1", "ex2", "ex3", "ex4", "ex5", "ex6", "ex8", "ex9"})
    {
        const auto reason = findInfeasibility(loadScenario(test::scenarioFile(stem)));
        EXPECT_FALSE(reason) << stem << ": " << *reason;
    }
}
