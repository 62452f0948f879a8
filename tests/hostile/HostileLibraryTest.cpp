// The library side of the resource policy: saturating time limits, strict option parsing, grid sizes
// known before allocation, huge suboptimality bounds, streamed Monte-Carlo studies, blocks already on
// their goals, and the plan validator's robot-pair sweep against all pairs.
#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>
#include <ompl/util/Console.h>

#include "StrictOptions.h"
#include "ompl_pushr/assignment/GridMap.h"
#include "ompl_pushr/assignment/ScenarioAssignment.h"
#include "ompl_pushr/io/ScenarioLoader.h"
#include "ompl_pushr/pipeline/MonteCarloTrials.h"
#include "ompl_pushr/pipeline/PendingBlocks.h"
#include "ompl_pushr/pipeline/PushrPlanner.h"
#include "ompl_pushr/plan/PlanValidator.h"
#include "ompl_pushr/plan/TimeLimit.h"
#include "ompl_pushr/validity/Collision2D.h"
#include "support/TestData.h"

using namespace ompl_pushr;

TEST(TimeLimits, HugeLimitsMeanNoLimitAndNonPositiveOnesHaveExpired)
{
    EXPECT_FALSE(timeLimitCondition(1e10)());  // OMPL's own condition would wrap and fire at once
    EXPECT_FALSE(timeLimitCondition(std::numeric_limits<double>::infinity())());
    EXPECT_FALSE(timeLimitCondition(kUnlimitedSeconds)());
    EXPECT_FALSE(timeLimitCondition(60.0)());
    EXPECT_TRUE(timeLimitCondition(0.0)());
    EXPECT_TRUE(timeLimitCondition(-1.0)());
    EXPECT_TRUE(timeLimitCondition(std::nan(""))());
}

TEST(StrictOptions, NumbersAreParsedWholeAndNeverWrap)
{
    using cli::parseNumber;
    EXPECT_EQ(parseNumber<unsigned>("12"), 12u);
    EXPECT_EQ(parseNumber<unsigned>("+12"), 12u);
    EXPECT_FALSE(parseNumber<unsigned>("-1"));
    EXPECT_FALSE(parseNumber<unsigned>("12abc"));
    EXPECT_FALSE(parseNumber<unsigned>("1.5"));
    EXPECT_FALSE(parseNumber<unsigned>("99999999999"));
    EXPECT_FALSE(parseNumber<unsigned>(""));
    EXPECT_EQ(parseNumber<int>("-3"), -3);
    EXPECT_EQ(parseNumber<double>("1e10"), 1e10);
    EXPECT_TRUE(std::isinf(*parseNumber<double>("inf")));
    EXPECT_TRUE(std::isnan(*parseNumber<double>("nan")));
    EXPECT_FALSE(parseNumber<double>("1e400"));
    EXPECT_FALSE(parseNumber<double>("0x10"));
}

TEST(StrictOptions, RangesRejectNanInfinityAndTheirOutside)
{
    const auto seconds = cli::Range<double>::seconds(kUnlimitedSeconds);
    EXPECT_TRUE(seconds.contains(0.5));
    EXPECT_TRUE(seconds.contains(1e10));
    EXPECT_TRUE(seconds.contains(std::numeric_limits<double>::infinity()));
    EXPECT_FALSE(seconds.contains(0.0));
    EXPECT_FALSE(seconds.contains(std::nan("")));
    const auto w = cli::Range<double>::atLeast(1.0);
    EXPECT_TRUE(w.contains(1e300));
    EXPECT_FALSE(w.contains(std::numeric_limits<double>::infinity()));
    EXPECT_FALSE(w.contains(0.999));
    const auto trials = cli::Range<std::size_t>::between(1, 1000000);
    EXPECT_FALSE(trials.contains(0));
    EXPECT_FALSE(trials.contains(1000001));
    EXPECT_EQ(trials.describe(), "a whole number from 1 to 1000000");
    EXPECT_EQ(w.describe(), "a finite number >= 1");
}

TEST(GridSize, KnownBeforeTheGridIsMade)
{
    for (const double cellSize : {0.5, 0.3, 1.0 / 3.0, 0.25})
    {
        const WorkspaceBounds bounds{-1.0, 0.0, 4.0, 6.0};
        EXPECT_EQ(GridMap::coveringCellCount(bounds, cellSize),
                  static_cast<double>(GridMap::covering(bounds, cellSize).cellCount()))
            << cellSize;
    }
    // Astronomically many cells are counted, not allocated.
    EXPECT_GT(GridMap::coveringCellCount({0.0, 0.0, 1e5, 1e5}, 1e-9), 1e27);
    EXPECT_THROW(GridMap::covering({0.0, 0.0, 1e5, 1e5}, 1e-9), std::invalid_argument);
    EXPECT_NE(gridLimitProblem({0.0, 0.0, 4.0, 6.0}, 1e-4, 2, 2).find("more than the limit of 2097152"),
              std::string::npos);
    EXPECT_EQ(gridLimitProblem({0.0, 0.0, 4.0, 6.0}, 0.5, 2, 2), "");
}

TEST(HugeSuboptimality, EcbsTaAdmitsEverythingInsteadOfOverflowing)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const Scenario scenario = loadScenario(test::scenarioFile("ex3"));
    for (const double w : {1e9, 1e300})
    {
        AssignmentOptions options;
        options.suboptimality = w;
        const ScenarioAssignment result = assignScenario(scenario, options, timeLimitCondition(10.0));
        EXPECT_EQ(result.status, PlanningStatus::Solved) << w << ": " << result.message;
        EXPECT_LT(result.runtime, 10.0);
    }
}

TEST(MonteCarloStudy, WithoutKeptResultsTheFiguresAreTheSame)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const Scenario scenario = loadScenario(test::scenarioFile("ex4"));
    const Plan plan = PushrPlanner().plan(scenario);
    ASSERT_TRUE(plan.solved()) << plan.message;
    MonteCarloOptions options;
    options.trials = 3;
    options.jobs = 2;
    options.traceTrial = 1;
    const MonteCarloSummary kept = runTrials(plan, scenario, options);
    options.keepResults = false;
    const MonteCarloSummary streamed = runTrials(plan, scenario, options);
    EXPECT_EQ(kept.results.size(), 3u);
    EXPECT_TRUE(streamed.results.empty());
    ASSERT_TRUE(streamed.traced.has_value());
    EXPECT_EQ(streamed.traced->index, 1u);
    EXPECT_FALSE(streamed.traced->metrics.trace.times.empty());
    EXPECT_EQ(streamed.successes, kept.successes);
    EXPECT_EQ(streamed.makespanMean, kept.makespanMean);
    EXPECT_EQ(streamed.makespanStd, kept.makespanStd);
    EXPECT_EQ(streamed.minDistanceMean, kept.minDistanceMean);
    EXPECT_EQ(streamed.worstBlockError, kept.worstBlockError);
}

TEST(PendingBlocks, BlocksOnTheirGoalsAreObstaclesAndKeepTheirIndices)
{
    Scenario scenario = loadScenario(test::scenarioFile("ex1"));  // format A: a given assignment
    ASSERT_GE(scenario.blockCount(), 2u);
    scenario.blocks[0].start = scenario.blocks[0].goal;
    const PendingScenario pending = pendingBlocks(scenario);
    EXPECT_EQ(pending.delivered, std::vector<int>{0});
    EXPECT_EQ(pending.scenario.blockCount(), scenario.blockCount() - 1);
    EXPECT_EQ(pending.originalBlock.front(), 1);
    EXPECT_EQ(pending.scenario.boxObstacles.size(), scenario.boxObstacles.size() + 1);
    for (const auto &blocks : *pending.scenario.givenAssignment)
        for (const int block : blocks)
            EXPECT_LT(block, static_cast<int>(pending.scenario.blockCount()));

    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    for (const bool given : {false, true})
    {
        PushrPlannerParameters parameters;
        parameters.useGivenAssignment = given;
        const Plan plan = PushrPlanner(parameters).plan(scenario);
        ASSERT_TRUE(plan.solved() && plan.valid) << plan.message;
        for (const auto &blocks : plan.blocksOfRobot)
            for (const int block : blocks)
                EXPECT_NE(block, 0) << "the delivered block was planned for";
        // The delivered block stood in every segment's way.
        for (const PlanSegment &segment : plan.segments)
        {
            bool present = false;
            for (const OrientedBox &box : segment.problem.environment.boxObstacles)
                present = present || (std::abs(box.centerX - scenario.blocks[0].goal.x) < 1e-9 &&
                                      std::abs(box.centerY - scenario.blocks[0].goal.y) < 1e-9);
            EXPECT_TRUE(present);
        }
    }
}

