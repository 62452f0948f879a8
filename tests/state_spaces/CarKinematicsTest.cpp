#include <cmath>

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/util/Console.h>

#include "ompl_pushr/state_spaces/CarKinematics.h"
#include "ompl_pushr/state_spaces/PushReedsSheppStateSpace.h"

using ompl_pushr::CarControl;
using ompl_pushr::integrateControl;
using ompl_pushr::Pose2;

namespace
{
    constexpr double kWheelbase = 0.29;

    void expectPoseNear(const Pose2 &actual, const Pose2 &expected, double tolerance)
    {
        EXPECT_NEAR(actual.x, expected.x, tolerance);
        EXPECT_NEAR(actual.y, expected.y, tolerance);
        EXPECT_NEAR(std::remainder(actual.yaw - expected.yaw, 2.0 * M_PI), 0.0, tolerance);
    }
}  // namespace

TEST(CarKinematics, TurningRadiusAndSteeringAreInverse)
{
    EXPECT_NEAR(ompl_pushr::turningRadius(kWheelbase, 0.17), 1.6894, 1e-4);
    EXPECT_NEAR(ompl_pushr::turningRadius(kWheelbase, -0.17), 1.6894, 1e-4);
    EXPECT_TRUE(std::isinf(ompl_pushr::turningRadius(kWheelbase, 0.0)));
    EXPECT_NEAR(ompl_pushr::steeringForRadius(kWheelbase, ompl_pushr::turningRadius(kWheelbase, 0.314)), 0.314, 1e-12);
}

TEST(CarKinematics, StraightDrivesAlongTheHeading)
{
    const Pose2 end = integrateControl({1.0, 2.0, M_PI / 6.0}, {0.4, 0.0}, 2.5, kWheelbase);
    expectPoseNear(end, {1.0 + std::cos(M_PI / 6.0), 2.0 + std::sin(M_PI / 6.0), M_PI / 6.0}, 1e-12);
}

TEST(CarKinematics, FullCircleReturnsToTheStart)
{
    const double steering = 0.314;
    const double radius = ompl_pushr::turningRadius(kWheelbase, steering);
    const double speed = 0.4;
    const Pose2 start{0.5, -1.0, 2.0};
    for (double sign : {1.0, -1.0})
    {
        const Pose2 end = integrateControl(start, {speed, sign * steering}, 2.0 * M_PI * radius / speed, kWheelbase);
        expectPoseNear(end, start, 1e-9);
    }
}

TEST(CarKinematics, ArcEndsWhereTheCircleSays)
{
    // Left turn from the origin facing +x: centre (0, R); after angle w the axle is at (R sin w, R (1 - cos w)).
    const double steering = 0.2;
    const double radius = kWheelbase / std::tan(steering);
    for (double angle : {0.3, 1.0, 2.5, 4.0})
    {
        const Pose2 left = integrateControl({0.0, 0.0, 0.0}, {0.4, steering}, angle * radius / 0.4, kWheelbase);
        expectPoseNear(left, {radius * std::sin(angle), radius * (1.0 - std::cos(angle)), angle}, 1e-9);
        const Pose2 right = integrateControl({0.0, 0.0, 0.0}, {0.4, -steering}, angle * radius / 0.4, kWheelbase);
        expectPoseNear(right, {radius * std::sin(angle), -radius * (1.0 - std::cos(angle)), -angle}, 1e-9);
        EXPECT_GE(left.yaw, -M_PI);
        EXPECT_LT(left.yaw, M_PI);
    }
}

TEST(CarKinematics, ReverseRetracesTheForwardArc)
{
    const Pose2 start{1.0, 1.0, 0.4};
    const CarControl forward{0.4, 0.25};
    const Pose2 there = integrateControl(start, forward, 3.0, kWheelbase);
    const Pose2 back = integrateControl(there, {-forward.speed, forward.steering}, 3.0, kWheelbase);
    expectPoseNear(back, start, 1e-12);
    // Reversing with left steering turns the heading clockwise.
    EXPECT_LT(integrateControl(start, {-0.4, 0.25}, 1.0, kWheelbase).yaw, start.yaw);
}

TEST(CarKinematics, TinySteeringIsContinuousWithStraight)
{
    const Pose2 start{0.0, 0.0, 0.7};
    const Pose2 straight = integrateControl(start, {0.4, 0.0}, 10.0, kWheelbase);
    for (double steering : {1e-15, 1e-12, 1e-9, 1e-7, 1e-5})
    {
        const Pose2 curved = integrateControl(start, {0.4, steering}, 10.0, kWheelbase);
        // Lateral deviation of an arc of length s and curvature k is about k s^2 / 2.
        const double curvature = std::tan(steering) / kWheelbase;
        const double lateral =
            (curved.x - straight.x) * -std::sin(start.yaw) + (curved.y - straight.y) * std::cos(start.yaw);
        EXPECT_NEAR(lateral, 0.5 * curvature * 16.0, 1e-12 + 1e-6 * 0.5 * curvature * 16.0) << steering;
        EXPECT_NEAR(curved.yaw - straight.yaw, curvature * 4.0, 1e-15);
    }
}

TEST(CarKinematics, ZeroDurationStaysPut)
{
    expectPoseNear(integrateControl({1.0, 2.0, 3.0}, {0.4, 0.3}, 0.0, kWheelbase), {1.0, 2.0, 3.0}, 0.0);
}

TEST(CarKinematics, SingleArcDubinsCurveMatchesMaximumSteering)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    auto space = std::make_shared<ompl_pushr::PushReedsSheppStateSpace>();
    space->setMode(ompl_pushr::PushReedsSheppStateSpace::Mode::Pushing);
    const double steering = space->getParameters().pushSteeringLimit;
    const double length = 2.0;
    const Pose2 start{1.0, 1.0, 0.3};
    for (double sign : {1.0, -1.0})
    {
        const Pose2 end = integrateControl(start, {0.4, sign * steering}, length / 0.4, kWheelbase);
        ompl::base::ScopedState<> a(space), b(space);
        ompl_pushr::PushReedsSheppStateSpace::setPose(a.get(), start);
        ompl_pushr::PushReedsSheppStateSpace::setPose(b.get(), end);
        const auto segments = space->curveSegments(a.get(), b.get());
        ASSERT_EQ(segments.size(), 1u);
        EXPECT_EQ(segments[0].kind,
                  sign > 0.0 ? ompl_pushr::CurveSegment::Kind::Left : ompl_pushr::CurveSegment::Kind::Right);
        EXPECT_NEAR(segments[0].length, length, 1e-9);
        EXPECT_NEAR(space->distance(a.get(), b.get()), length, 1e-9);
        // Halfway along the curve is halfway along the control.
        ompl::base::ScopedState<> mid(space);
        space->interpolate(a.get(), b.get(), 0.5, mid.get());
        expectPoseNear(ompl_pushr::PushReedsSheppStateSpace::poseOf(mid.get()),
                       integrateControl(start, {0.4, sign * steering}, 0.5 * length / 0.4, kWheelbase), 1e-9);
    }
}
