#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <ompl/util/Console.h>

#include "../control/TestPlans.h"
#include "ompl_pushr/sim/TrialRunner.h"

using namespace ompl_pushr;
using namespace ompl_pushr::test;

namespace
{
    Environment openWorkspace()
    {
        Environment environment;
        environment.bounds = {-3.0, -3.0, 6.0, 6.0};
        return environment;
    }

    /** The block touching the middle of the bumper of a car at \e car (rear axle 0.43 m behind its centre). */
    Pose2 blockAhead(const Pose2 &car)
    {
        return CarGeometry{}.blockOnBumper(car, 0.1);
    }

    /** The planner's default push steering: the default physics' stable limit minus the 0.02 rad margin. */
    constexpr double kPlannedPushSteering = 0.15;

    /** A block pushed by a car along \e plan: it starts on the bumper and its goal is on the bumper at the end. */
    Block pushedBlock(const Trajectory &plan)
    {
        Block block;
        block.start = blockAhead(plan.front().pose);
        block.goal = blockAhead(plan.back().pose);
        return block;
    }
}  // namespace

class TrialRunnerTest : public ::testing::Test
{
protected:
    void SetUp() override { ompl::msg::setLogLevel(ompl::msg::LOG_WARN); }
};

TEST_F(TrialRunnerTest, StraightPushDeliversTheBlock)
{
    const Trajectory plan = makePlan({0.0, 0.0, 0.0}, repeat(forward(0.0, Phase::Push), 10));
    const TrialRunner runner({plan}, {pushedBlock(plan)}, openWorkspace());
    const TrialMetrics metrics = runner.run();
    EXPECT_TRUE(metrics.success);
    EXPECT_FALSE(metrics.collision);
    EXPECT_FALSE(metrics.timeout);
    ASSERT_EQ(metrics.blockErrors.size(), 1u);
    EXPECT_LT(metrics.blockErrors[0], 0.03);
    // Still on the bumper, square to it.
    const Pose2 onBumper = blockAhead(metrics.finalCarPoses[0]);
    EXPECT_LT(distanceXY(metrics.finalBlockPoses[0], onBumper), 2e-3);
    EXPECT_NEAR(metrics.finalBlockPoses[0].yaw, metrics.finalCarPoses[0].yaw, 1e-3);
    EXPECT_EQ(metrics.unresolvedContacts, 0u);
}

TEST_F(TrialRunnerTest, BlockPushedAlongATurnTighterThanStableIsLost)
{
    // A "push" planned with the free profile's turns (0.314 rad, beyond the 0.17 rad stable limit of the
    // default physics) and tracked with the free library: the block slides off and misses its goal,
    // which is where a block rigidly attached to the bumper would have ended.
    const Trajectory plan = makePlan({0.0, 0.0, 0.0}, repeat(forward(), 2) + repeat(forward(0.314), 8));
    const TrialRunner runner({plan}, {pushedBlock(plan)}, openWorkspace());
    const TrialMetrics metrics = runner.run();
    EXPECT_FALSE(metrics.success);
    EXPECT_TRUE(std::isnan(metrics.makespan));
    EXPECT_GT(metrics.blockErrors[0], 0.2);
    // The car itself tracked its plan: only the block was lost.
    EXPECT_LT(distanceXY(metrics.finalCarPoses[0], plan.back().pose), 0.05);

    // The same turns at the planned push steering keep it.
    const Trajectory gentle = makePlan(
        {0.0, 0.0, 0.0}, repeat(forward(0.0, Phase::Push), 2) + repeat(forward(kPlannedPushSteering, Phase::Push), 8));
    const TrialMetrics kept = TrialRunner({gentle}, {pushedBlock(gentle)}, openWorkspace()).run();
    EXPECT_TRUE(kept.success);
    EXPECT_LT(kept.blockErrors[0], 0.03);
}

TEST_F(TrialRunnerTest, CarCarOverlapEndsTheTrialAsACollision)
{
    // Head-on along one line; the MPCs' proximity term alone cannot resolve it with both plans insisting.
    MPCParameters blind;
    blind.disableInterRobotAvoidance();
    TrialOptions options;
    options.mpc = blind;
    const Trajectory east = makePlan({0.0, 0.0, 0.0}, repeat(forward(), 15));
    const Trajectory west = makePlan({3.0, 0.0, M_PI}, repeat(forward(), 15));
    const TrialRunner runner({east, west}, {}, openWorkspace(), options);
    const TrialMetrics metrics = runner.run();
    EXPECT_TRUE(metrics.collision);
    EXPECT_FALSE(metrics.success);
    EXPECT_FALSE(metrics.timeout);
    EXPECT_EQ(metrics.firstCollision.carA, 0);
    EXPECT_EQ(metrics.firstCollision.carB, 1);
    // The bodies (bumpers 0.38 m ahead of the rear axles) touch when the axles are 0.76 m apart: at
    // t = (3 - 0.76) / 0.8 s.
    EXPECT_NEAR(metrics.firstCollision.time, 2.24 / 0.8, 0.06);
    EXPECT_NEAR(metrics.duration, metrics.firstCollision.time, 0.06);
    EXPECT_NEAR(metrics.minDistance, 0.76, 0.03);
}

TEST_F(TrialRunnerTest, MetricsMatchAHandComputedTwoRobotScenario)
{
    // Robot 0 pushes its block 2 m east from t = 0. Robot 1, 1 m to the north, waits 2 s and then pushes its
    // block 2 m west. By hand:
    // - a block enters its 0.1 m goal region after 1.9 m of pushing at 0.4 m/s, i.e. 4.75 s after it
    //   starts: block 0 at 4.75 s, block 1 at 2 + 4.75 = 6.75 s, so the makespan is 6.75 s;
    // - the robots' x coordinates are 0.4 t and 2 - 0.4 (t - 2), equal at t = 3.5 s, when they are 1 m
    //   apart (before and after they are farther): the minimum distance is 1.0 m.
    const Trajectory east = makePlan({0.0, 0.0, 0.0}, repeat(forward(0.0, Phase::Push), 10));
    const Trajectory west = makePlan({2.0, 1.0, M_PI}, repeat(wait(), 4) + repeat(forward(0.0, Phase::Push), 10));
    const TrialRunner runner({east, west}, {pushedBlock(east), pushedBlock(west)}, openWorkspace());
    const TrialMetrics metrics = runner.run();
    ASSERT_TRUE(metrics.success);
    EXPECT_NEAR(metrics.blockArrivalTimes[0], 4.75, 0.03);
    EXPECT_NEAR(metrics.blockArrivalTimes[1], 6.75, 0.03);
    EXPECT_NEAR(metrics.makespan, 6.75, 0.03);
    EXPECT_NEAR(metrics.minDistance, 1.0, 0.005);
    EXPECT_LT(metrics.blockErrors[0], 0.03);
    EXPECT_LT(metrics.blockErrors[1], 0.03);
    EXPECT_FALSE(metrics.collision);
    EXPECT_FALSE(metrics.timeout);
    EXPECT_LT(metrics.duration, 8.5);
}

TEST_F(TrialRunnerTest, KeepsTrackingWithPerturbedStartsAndActuationError)
{
    // A curved approach (S-bend at the free limit), and a curved push (at the push limit) carrying a block.
    const Trajectory approach =
        makePlan({0.0, 0.0, 0.0}, repeat(forward(), 2) + repeat(forward(0.314), 6) + repeat(forward(), 2) +
                                      repeat(forward(-0.314), 6) + repeat(forward(), 3));
    const Trajectory push =
        makePlan({0.0, 0.0, 0.0},
                 repeat(forward(0.0, Phase::Push), 2) + repeat(forward(kPlannedPushSteering, Phase::Push), 6) +
                     repeat(forward(-kPlannedPushSteering, Phase::Push), 6) + repeat(forward(0.0, Phase::Push), 3));
    TrialOptions options;
    ActuationError error;
    error.speedGain = 0.9;
    error.steeringOffset = 0.02;
    error.commandDelay = 1;
    options.actuation = {error};
    const TrialRunner approachRunner({approach}, {}, openWorkspace(), options);
    for (double dx : {-0.05, 0.05})
        for (double dy : {-0.05, 0.05})
            for (double dyaw : {-0.05, 0.05})
            {
                SCOPED_TRACE("start perturbed by " + std::to_string(dx) + ", " + std::to_string(dy) + ", " +
                             std::to_string(dyaw));
                const std::vector<Pose2> start{{dx, dy, dyaw}};
                const TrialMetrics free = approachRunner.run(start, 1);
                EXPECT_FALSE(free.timeout);
                EXPECT_LT(distanceXY(free.finalCarPoses[0], approach.back().pose), 0.1);
                EXPECT_LT(free.maxOffPlanDistance[0], 0.12);

                // The block starts on the perturbed car's bumper, its goal is the plan's.
                Block block = pushedBlock(push);
                block.start = blockAhead(start[0]);
                const TrialMetrics pushed = TrialRunner({push}, {block}, openWorkspace(), options).run(start, 1);
                EXPECT_TRUE(pushed.success);
                EXPECT_LT(pushed.blockErrors[0], 0.1);
            }
}

TEST_F(TrialRunnerTest, IsDeterministicForASeed)
{
    const Trajectory plan = makePlan({0.0, 0.0, 0.0}, repeat(forward(0.2), 10));
    TrialOptions options;
    ActuationError noisy;
    noisy.speedNoise = 0.05;
    noisy.steeringNoise = 0.05;
    options.actuation = {noisy};
    const TrialRunner runner({plan}, {}, openWorkspace(), options);
    const TrialMetrics a = runner.run(runner.planStarts(), 7);
    const TrialMetrics b = runner.run(runner.planStarts(), 7);
    const TrialMetrics c = runner.run(runner.planStarts(), 8);
    EXPECT_EQ(a.finalCarPoses[0].x, b.finalCarPoses[0].x);
    EXPECT_EQ(a.finalCarPoses[0].y, b.finalCarPoses[0].y);
    EXPECT_EQ(a.duration, b.duration);
    EXPECT_NE(a.finalCarPoses[0].x, c.finalCarPoses[0].x);

    const auto p = perturbStarts({{1.0, 1.0, 0.0}, {2.0, 2.0, 1.0}}, 0.05, 0.05, 3);
    const auto q = perturbStarts({{1.0, 1.0, 0.0}, {2.0, 2.0, 1.0}}, 0.05, 0.05, 3);
    ASSERT_EQ(p.size(), 2u);
    EXPECT_EQ(p[1].x, q[1].x);
    EXPECT_LE(std::hypot(p[0].x - 1.0, p[0].y - 1.0), 0.05);
    EXPECT_LE(std::fabs(p[1].yaw - 1.0), 0.05);
    EXPECT_GT(std::hypot(p[0].x - 1.0, p[0].y - 1.0), 0.0);
}

TEST_F(TrialRunnerTest, RecordsATraceWhenAsked)
{
    const Trajectory plan = makePlan({0.0, 0.0, 0.0}, repeat(forward(0.0, Phase::Push), 4));
    TrialOptions options;
    options.recordTrace = true;
    const TrialMetrics metrics = TrialRunner({plan}, {pushedBlock(plan)}, openWorkspace(), options).run();
    ASSERT_GT(metrics.trace.times.size(), 30u);
    EXPECT_EQ(metrics.trace.times.front(), 0.0);
    EXPECT_EQ(metrics.trace.carPoses.size(), metrics.trace.times.size());
    EXPECT_EQ(metrics.trace.blockPoses.front().size(), 1u);
    EXPECT_NEAR(metrics.trace.carPoses.back()[0].x, metrics.finalCarPoses[0].x, 1e-12);
    // Off by default.
    EXPECT_TRUE(TrialRunner({plan}, {pushedBlock(plan)}, openWorkspace()).run().trace.times.empty());
}

TEST_F(TrialRunnerTest, RejectsUnusableInput)
{
    const Trajectory plan = makePlan({0.0, 0.0, 0.0}, repeat(forward(), 2));
    EXPECT_THROW(TrialRunner({}, {}, openWorkspace()), std::invalid_argument);
    EXPECT_THROW(TrialRunner({Trajectory{}}, {}, openWorkspace()), std::invalid_argument);
    TrialOptions twoErrors;
    twoErrors.actuation.resize(2);
    EXPECT_THROW(TrialRunner({plan}, {}, openWorkspace(), twoErrors), std::invalid_argument);
    const TrialRunner runner({plan}, {}, openWorkspace());
    EXPECT_THROW(runner.run({}, 0), std::invalid_argument);
}
