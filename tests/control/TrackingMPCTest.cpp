#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <vector>

#include <ompl/util/Console.h>

#include "TestPlans.h"
#include "ompl_pushr/control/TrackingMPC.h"
#include "ompl_pushr/validity/Collision2D.h"

using namespace ompl_pushr;
using namespace ompl_pushr::test;

namespace
{
    constexpr double kControlPeriod = 0.05;  // 20 Hz
    /** The planner's default push steering: the default physics' stable limit 0.17 rad minus its 0.02 rad margin. */
    constexpr double kPlannedPushSteering = 0.15;

    /** A workspace large enough that the bounds never matter. */
    Environment openWorkspace()
    {
        Environment environment;
        environment.bounds = {-20.0, -20.0, 20.0, 20.0};
        return environment;
    }

    struct LoopResult
    {
        std::vector<Pose2> poses;
        std::vector<double> times;
        std::vector<CarControl> controls;
        double maxCrossTrack{0.0};
        double finalError{0.0};
        double finishTime{-1.0};
    };

    /** Closes the loop around the MPC with the exact kinematic car at 20 Hz; \e others gives the other
        robots' states at a time. */
    LoopResult runLoop(TrackingMPC &mpc, const Trajectory &plan, const Pose2 &start, double duration,
                       const std::function<std::vector<OtherRobotState>(double)> &others = {},
                       const std::function<void(double)> &afterEachCall = {})
    {
        mpc.setPlan(plan);
        std::vector<Pose2> planSamples;
        for (const auto &sample : mpc.getReferencePath().samples())
            planSamples.push_back({sample.x, sample.y, sample.yaw});
        LoopResult result;
        Pose2 pose = start;
        const auto steps = static_cast<int>(std::lround(duration / kControlPeriod));
        for (int k = 0; k < steps; ++k)
        {
            const double time = k * kControlPeriod;
            const CarControl control =
                mpc.computeControl(pose, time, others ? others(time) : std::vector<OtherRobotState>{});
            if (afterEachCall)
                afterEachCall(time);
            if (mpc.isFinished() && result.finishTime < 0.0)
                result.finishTime = time;
            pose = integrateControl(pose, control, kControlPeriod, kMushrWheelbase);
            result.poses.push_back(pose);
            result.times.push_back(time + kControlPeriod);
            result.controls.push_back(control);
            result.maxCrossTrack = std::max(result.maxCrossTrack, distanceToPolyline(planSamples, pose.x, pose.y));
        }
        result.finalError = distanceXY(pose, plan.back().pose);
        return result;
    }
}  // namespace

class TrackingMPCTest : public ::testing::Test
{
protected:
    void SetUp() override { ompl::msg::setLogLevel(ompl::msg::LOG_WARN); }
};

TEST_F(TrackingMPCTest, TracksAStraightPlanOnSchedule)
{
    TrackingMPC mpc({}, openWorkspace());
    const Trajectory plan = makePlan({0.0, 0.0, 0.3}, repeat(forward(), 20));  // 4 m in 10 s
    const LoopResult result = runLoop(mpc, plan, plan.front().pose, 14.0);
    EXPECT_LT(result.maxCrossTrack, 0.005);
    EXPECT_LT(result.finalError, 0.03);
    ASSERT_GT(result.finishTime, 0.0);
    EXPECT_NEAR(result.finishTime, plan.back().time, 0.6);
    EXPECT_EQ(mpc.getStatus().state, TrackingState::Finished);
}

TEST_F(TrackingMPCTest, TracksACurvedPlanWithSmallCrossTrackError)
{
    for (CrossTrackModel model : {CrossTrackModel::Path, CrossTrackModel::ReferenceLine})
    {
        MPCParameters parameters;
        parameters.crossTrackModel = model;
        TrackingMPC mpc(parameters, openWorkspace());
        // An S-bend at the free profile's tightest turn (0.314 rad, R = 0.893 m).
        const Trajectory plan =
            makePlan({0.0, 0.0, 0.0}, repeat(forward(), 3) + repeat(forward(0.314), 7) + repeat(forward(), 2) +
                                          repeat(forward(-0.314), 7) + repeat(forward(), 3));
        const LoopResult result = runLoop(mpc, plan, plan.front().pose, plan.back().time + 4.0);
        SCOPED_TRACE(toString(model));
        EXPECT_LT(result.maxCrossTrack, model == CrossTrackModel::Path ? 0.03 : 0.08);
        EXPECT_LT(result.finalError, 0.03);
        EXPECT_TRUE(mpc.isFinished());
    }
}

TEST_F(TrackingMPCTest, ConvergesFromAPerturbedStart)
{
    TrackingMPC mpc({}, openWorkspace());
    const Trajectory plan =
        makePlan({0.0, 0.0, 0.0}, repeat(forward(), 4) + repeat(forward(0.314), 6) + repeat(forward(), 6));
    const Pose2 start{0.05, -0.05, 0.05};
    const LoopResult result = runLoop(mpc, plan, start, plan.back().time + 4.0);
    // Once the first metre is behind it, the robot is back on the plan.
    std::vector<Pose2> samples;
    for (const auto &sample : mpc.getReferencePath().samples())
        samples.push_back({sample.x, sample.y, sample.yaw});
    double lateCrossTrack = 0.0;
    for (std::size_t k = 0; k < result.poses.size(); ++k)
        if (result.times[k] > 3.0)
            lateCrossTrack =
                std::max(lateCrossTrack, distanceToPolyline(samples, result.poses[k].x, result.poses[k].y));
    EXPECT_LT(lateCrossTrack, 0.03);
    EXPECT_LT(result.finalError, 0.03);
}

TEST_F(TrackingMPCTest, WaitsWhenAheadOfSchedule)
{
    TrackingMPC mpc({}, openWorkspace());
    // 1 m, a 3 s wait, 1 m more.
    const Trajectory plan = makePlan({0.0, 0.0, 0.0}, repeat(forward(), 5) + repeat(wait(), 6) + repeat(forward(), 5));
    const Pose2 waitPoint = plan[5].pose;
    const LoopResult result = runLoop(mpc, plan, plan.front().pose, plan.back().time + 3.0);
    double farthestFromWaitPoint = 0.0;
    double maxAdvance = -1.0;
    for (std::size_t k = 0; k < result.poses.size(); ++k)
        if (result.times[k] > 2.8 && result.times[k] < 5.2)
        {
            farthestFromWaitPoint = std::max(farthestFromWaitPoint, distanceXY(result.poses[k], waitPoint));
            maxAdvance = std::max(maxAdvance, result.poses[k].x - waitPoint.x);
        }
    // It waits at the wait point, not short of it and not beyond.
    EXPECT_LT(farthestFromWaitPoint, 0.12);
    EXPECT_LT(maxAdvance, 0.06);
    EXPECT_LT(result.finalError, 0.03);
    EXPECT_NEAR(result.finishTime, plan.back().time, 0.6);

    // A robot that starts early on a plan that begins with a wait holds still.
    const Trajectory late = makePlan({0.0, 0.0, 0.0}, repeat(wait(), 6) + repeat(forward(), 5));
    const LoopResult held = runLoop(mpc, late, late.front().pose, 6.0);
    for (std::size_t k = 0; k < held.poses.size(); ++k)
        if (held.times[k] < 2.0)
            EXPECT_LT(distanceXY(held.poses[k], late.front().pose), 0.03) << "t = " << held.times[k];
}

TEST_F(TrackingMPCTest, DrivesReverseSegmentsWithNegativeSpeed)
{
    TrackingMPC mpc({}, openWorkspace());
    const Trajectory plan = makePlan({0.0, 0.0, 0.0}, repeat(forward(), 5) + repeat(reverse(0.314), 6));
    const LoopResult result = runLoop(mpc, plan, plan.front().pose, plan.back().time + 4.0);
    bool reversed = false;
    for (std::size_t k = 0; k < result.controls.size(); ++k)
    {
        if (result.times[k] < 1.5)
            EXPECT_GE(result.controls[k].speed, 0.0);
        reversed = reversed || result.controls[k].speed < 0.0;
    }
    EXPECT_TRUE(reversed);
    EXPECT_LT(result.maxCrossTrack, 0.05);
    EXPECT_LT(result.finalError, 0.03);
    EXPECT_TRUE(mpc.isFinished());
}

TEST_F(TrackingMPCTest, StopsForGoodOnceFinished)
{
    TrackingMPC mpc({}, openWorkspace());
    const Trajectory plan = makePlan({0.0, 0.0, 0.0}, repeat(forward(), 3));
    const LoopResult result = runLoop(mpc, plan, plan.front().pose, 5.0);
    ASSERT_TRUE(mpc.isFinished());
    for (std::size_t k = 0; k < result.controls.size(); ++k)
        if (result.times[k] > result.finishTime + kControlPeriod)
        {
            EXPECT_EQ(result.controls[k].speed, 0.0);
            EXPECT_EQ(result.controls[k].steering, 0.0);
        }
    // The status still reports how far from the plan's end the robot stopped.
    EXPECT_LT(mpc.getStatus().offPlanDistance, 0.03);
}

TEST_F(TrackingMPCTest, CollisionTermChangesTheChoice)
{
    const Trajectory plan = makePlan({0.0, 0.0, 0.0}, repeat(forward(), 10));
    // Another robot 0.9 m ahead, driving straight at us.
    const std::vector<OtherRobotState> others{{{0.9, 0.05, M_PI}, 0.4}};

    MPCParameters blind;
    blind.disableInterRobotAvoidance();
    TrackingMPC ignoring(blind, openWorkspace());
    ignoring.setPlan(plan);
    const CarControl straightOn = ignoring.computeControl(plan.front().pose, 0.0, others);
    EXPECT_EQ(ignoring.getStatus().rollout, ControlLibrary::straightIndex());
    EXPECT_DOUBLE_EQ(straightOn.speed, 0.4);

    TrackingMPC caring({}, openWorkspace());
    caring.setPlan(plan);
    const CarControl evading = caring.computeControl(plan.front().pose, 0.0, others);
    EXPECT_NE(caring.getStatus().rollout, ControlLibrary::straightIndex());
    EXPECT_TRUE(evading.speed == 0.0 || evading.steering != 0.0);

    // In closed loop, with the other robot crossing our path just where the plan puts us at t = 3 s, the
    // term makes us give way instead of running into it.
    auto minimumDistance = [&](const MPCParameters &parameters)
    {
        TrackingMPC mpc(parameters, openWorkspace());
        auto otherAt = [](double time) { return Pose2{1.2, -1.2 + 0.4 * time, M_PI / 2}; };
        const Trajectory crossing = makePlan({0.0, 0.0, 0.0}, repeat(forward(), 15));
        const LoopResult result = runLoop(mpc, crossing, crossing.front().pose, 12.0,
                                          [&](double time) {
                                              return std::vector<OtherRobotState>{{otherAt(time), 0.4}};
                                          });
        EXPECT_TRUE(mpc.isFinished());
        double closest = INFINITY;
        for (std::size_t k = 0; k < result.poses.size(); ++k)
            closest = std::min(closest, distanceXY(result.poses[k], otherAt(result.times[k])));
        return closest;
    };
    const double blindDistance = minimumDistance(blind);
    const double caringDistance = minimumDistance(MPCParameters{});
    EXPECT_LT(blindDistance, 0.1);
    EXPECT_GT(caringDistance, 0.45);
}

TEST_F(TrackingMPCTest, ACarOffItsPlanInATightPassageStillDrivesThrough)
{
    // Walls 0.19 m either side of a straight plan: the plan keeps the padded footprint (half width 0.175 m)
    // clear, a car starting 3 cm to the side does not, but its body (0.135 m) has room. Held to the padding,
    // every rollout was infeasible and the car stood there for good.
    Environment passage = openWorkspace();
    for (const double side : {-1.0, 1.0})
        passage.boxObstacles.push_back({2.0, side * (0.19 + 0.1), 0.0, 3.0, 0.1});
    const Trajectory plan = makePlan({0.0, 0.0, 0.0}, repeat(forward(), 15));
    ASSERT_LT(Footprint::planning().halfWidth, 0.19);
    TrackingMPC mpc({}, passage);
    const LoopResult result = runLoop(mpc, plan, {0.0, 0.03, 0.0}, plan.back().time + 5.0);
    EXPECT_GE(result.finishTime, 0.0);
    EXPECT_LT(result.finalError, 0.03);
    for (const Pose2 &pose : result.poses)
        for (const OrientedBox &wall : passage.boxObstacles)
            EXPECT_FALSE(overlaps(Footprint::body().at(pose), wall));
}

TEST_F(TrackingMPCTest, ChangesGearBeforeACuspAWallPutsOutOfReach)
{
    // Forward 1 m towards a wall, then back. At the cusp (y = 5.7) the bumper would be 8 cm into the wall at
    // y = 6: out of the body's reach by more than the gear-switch tolerance. A car standing 10 cm before it, where
    // every forward rollout meets the wall, changes gear there instead of standing before the wall for good.
    Environment walled;
    walled.bounds = {0.0, 0.0, 4.0, 6.0};
    walled.boundsMargin = 0.0;
    const Trajectory plan =
        makePlan({2.0, 4.7, M_PI / 2}, repeat(forward(), 5) + repeat(reverse(0.0, Phase::Approach), 5));
    const Pose2 beforeTheCusp{2.0, 5.6, M_PI / 2};
    ASSERT_TRUE(insideBounds(Footprint::body().at(beforeTheCusp), walled.bounds, 0.0));
    ASSERT_FALSE(insideBounds(Footprint::body().at(plan[5].pose), walled.bounds, 0.0));
    MPCParameters parameters;
    TrackingMPC mpc(parameters, walled);
    const LoopResult result = runLoop(mpc, plan, beforeTheCusp, plan.back().time + 5.0);
    EXPECT_GE(result.finishTime, 0.0);
    EXPECT_LT(result.finalError, 0.05);
    for (const Pose2 &pose : result.poses)
        EXPECT_TRUE(insideBounds(Footprint::body().at(pose), walled.bounds, 0.0));

    parameters.blockedCuspTolerance = 0.0;
    TrackingMPC stubborn(parameters, walled);
    EXPECT_LT(runLoop(stubborn, plan, beforeTheCusp, plan.back().time + 5.0).finishTime, 0.0);
}

TEST_F(TrackingMPCTest, NeverChoosesARolloutThatLeavesTheWorkspace)
{
    Environment walled;
    walled.bounds = {0.0, 0.0, 4.0, 6.0};
    walled.boundsMargin = 0.0;
    MPCParameters parameters;
    TrackingMPC mpc(parameters, walled);
    // The plan runs straight through the top wall; the footprint may not follow it.
    const Trajectory plan = makePlan({2.0, 4.6, M_PI / 2}, repeat(forward(), 12));
    unsigned callsWithInfeasibleRollouts = 0;
    bool straightWasInfeasible = false;
    const LoopResult result = runLoop(
        mpc, plan, plan.front().pose, 8.0, {},
        [&](double)
        {
            const auto &feasible = mpc.lastFeasibleSteps();
            if (mpc.isFinished() || feasible.empty())
                return;
            const std::size_t chosen = mpc.getStatus().rollout;
            EXPECT_TRUE(mpc.getStatus().feasible);
            EXPECT_EQ(feasible[chosen], parameters.horizonSteps);
            for (unsigned j = 0; j < parameters.horizonSteps; ++j)
                EXPECT_TRUE(
                    insideBounds(parameters.footprint(false).at(mpc.lastRolloutPose(chosen, j)), walled.bounds, 0.0));
            if (std::any_of(feasible.begin(), feasible.end(), [&](unsigned n) { return n < parameters.horizonSteps; }))
                ++callsWithInfeasibleRollouts;
            straightWasInfeasible =
                straightWasInfeasible || feasible[ControlLibrary::straightIndex()] < parameters.horizonSteps;
        });
    EXPECT_GT(callsWithInfeasibleRollouts, 10u);
    EXPECT_TRUE(straightWasInfeasible);
    for (const Pose2 &pose : result.poses)
        EXPECT_TRUE(insideBounds(parameters.footprint(false).at(pose), walled.bounds, 0.0));
}

TEST_F(TrackingMPCTest, UsesThePushLibraryWhilePushing)
{
    TrackingMPC mpc({}, openWorkspace());
    // A push along the plans' tightest arc, starting a little outside it.
    const Trajectory plan = makePlan({0.0, 0.0, 0.0}, repeat(forward(kPlannedPushSteering, Phase::Push), 12));
    double largestSteering = 0.0;
    const LoopResult result = runLoop(mpc, plan, {0.0, -0.03, 0.0}, plan.back().time + 3.0, {},
                                      [&](double)
                                      {
                                          if (!mpc.isFinished())
                                              EXPECT_TRUE(mpc.getStatus().pushing);
                                      });
    for (const CarControl &control : result.controls)
        largestSteering = std::max(largestSteering, std::fabs(control.steering));
    // The stable-pushing limit of the default physics (0.17 rad), below the servo's range of 0.38.
    EXPECT_DOUBLE_EQ(largestSteering, MPCParameters{}.pushSteering());
    EXPECT_NEAR(MPCParameters{}.pushSteering(), 0.17, 1e-12);
    EXPECT_LT(result.finalError, 0.03);

    // The approach keeps its full steering until the push is pushSteeringLead (0.15 m) away: the bumper meets
    // the block only where the push begins. Steps of 0.2 m: point 3 is 0.2 m before the push, point 4 begins it.
    const Trajectory approachThenPush =
        makePlan({0.0, 0.0, 0.0}, repeat(forward(0.3), 4) + repeat(forward(0.0, Phase::Push), 6));
    mpc.setPlan(approachThenPush);
    mpc.computeControl(approachThenPush.front().pose, 0.0, {});
    EXPECT_FALSE(mpc.getStatus().pushing);
    mpc.computeControl(approachThenPush[3].pose, approachThenPush[3].time, {});
    EXPECT_FALSE(mpc.getStatus().pushing);
    mpc.computeControl(approachThenPush[4].pose, approachThenPush[4].time, {});
    EXPECT_TRUE(mpc.getStatus().pushing);
}

TEST_F(TrackingMPCTest, MeetsTheBlockSquarelyAfterAShortFinalStraight)
{
    // A 0.4 m arc at 0.3 rad, 0.1 m of straight, then the push: with the push steering in force 0.6 m ahead
    // (the look-ahead) the car could not finish the arc and met its block 0.17 rad askew, losing it.
    const Trajectory plan =
        makePlan({0.0, 0.0, 0.0},
                 repeat(forward(0.3), 4) + repeat(forward(0.0), 1) + repeat(forward(0.0, Phase::Push), 6), 0.25);
    std::size_t pushStart = 0;
    while (plan[pushStart].phase != Phase::Push)
        ++pushStart;
    const Pose2 contact = plan[pushStart].pose;
    TrackingMPC mpc({}, openWorkspace());
    const LoopResult result = runLoop(mpc, plan, plan.front().pose, plan.back().time + 3.0);
    // The pose where the car passes the push's start line.
    double headingError = std::numeric_limits<double>::infinity();
    for (const Pose2 &pose : result.poses)
        if ((pose.x - contact.x) * std::cos(contact.yaw) + (pose.y - contact.y) * std::sin(contact.yaw) >= 0.0)
        {
            headingError = std::fabs(angleDifference(pose.yaw, contact.yaw));
            break;
        }
    EXPECT_LT(headingError, 0.03);
    EXPECT_LT(result.finalError, 0.03);
}

TEST_F(TrackingMPCTest, SteeringAuthorityBeyondThePlanLetsAPushArcBeReachedFromInside)
{
    // On an arc planned at the plans' push steering, a robot that starts inside it overshoots to the outside
    // and cannot come back without steering beyond the plan's curvature: why the planner pushes below the
    // stable limit the MPC may use. The default's 0.02 rad of authority fixes it.
    const Trajectory plan = makePlan({0.0, 0.0, 0.0}, repeat(forward(kPlannedPushSteering, Phase::Push), 12));
    auto finalError = [&](double pushLimit)
    {
        MPCParameters parameters;
        parameters.pushSteeringLimit = pushLimit;
        TrackingMPC mpc(parameters, openWorkspace());
        return runLoop(mpc, plan, {0.0, 0.06, 0.0}, plan.back().time + 3.0).finalError;
    };
    EXPECT_GT(finalError(kPlannedPushSteering), 0.08);
    EXPECT_LT(finalError(MPCParameters{}.pushSteeringLimit), 0.03);
}

TEST_F(TrackingMPCTest, RejectsBadPlansAndParameters)
{
    TrackingMPC mpc({}, openWorkspace());
    EXPECT_THROW(mpc.setPlan({}), std::invalid_argument);
    Trajectory backwardsInTime = makePlan({0.0, 0.0, 0.0}, repeat(forward(), 3));
    backwardsInTime[2].time = backwardsInTime[1].time;
    EXPECT_THROW(mpc.setPlan(backwardsInTime), std::invalid_argument);
    Trajectory notFinite = makePlan({0.0, 0.0, 0.0}, repeat(forward(), 3));
    notFinite[1].pose.x = NAN;
    EXPECT_THROW(mpc.setPlan(notFinite), std::invalid_argument);

    EXPECT_EQ(mpc.computeControl({}, 0.0, {}).speed, 0.0);
    EXPECT_EQ(mpc.getStatus().state, TrackingState::NoPlan);

    MPCParameters even;
    even.steeringLevels = 8;
    EXPECT_THROW(TrackingMPC bad(even), std::invalid_argument);
    MPCParameters nan;
    nan.crossTrackWeight = NAN;
    EXPECT_THROW(TrackingMPC bad(nan), std::invalid_argument);
}
