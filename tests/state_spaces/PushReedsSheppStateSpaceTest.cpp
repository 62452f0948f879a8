#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/base/spaces/ReedsSheppStateSpace.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>

#include "ompl_pushr/state_spaces/PushReedsSheppStateSpace.h"

namespace ob = ompl::base;
using ompl_pushr::CurveSegment;
using ompl_pushr::Pose2;
using ompl_pushr::PushReedsSheppStateSpace;
using Mode = PushReedsSheppStateSpace::Mode;

namespace
{
    constexpr double kPoseTolerance = 1e-7;

    class PushSpaceTest : public ::testing::Test
    {
    protected:
        void SetUp() override
        {
            ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
            space_ = std::make_shared<PushReedsSheppStateSpace>();
            ob::RealVectorBounds bounds(2);
            bounds.setLow(0, 0.0);
            bounds.setHigh(0, 4.0);
            bounds.setLow(1, 0.0);
            bounds.setHigh(1, 6.0);
            space_->setBounds(bounds);
            space_->setup();
        }

        ob::ScopedState<> state(const Pose2 &pose) const
        {
            ob::ScopedState<> s(space_);
            PushReedsSheppStateSpace::setPose(s.get(), pose);
            return s;
        }

        Pose2 randomPose()
        {
            std::uniform_real_distribution<double> x(0.0, 4.0), y(0.0, 6.0), yaw(-M_PI, M_PI);
            return {x(rng_), y(rng_), yaw(rng_)};
        }

        ompl_pushr::PushReedsSheppStateSpacePtr space_;
        std::mt19937 rng_{20240611};
    };

    void expectPoseNear(const Pose2 &actual, const Pose2 &expected, double tolerance)
    {
        EXPECT_NEAR(actual.x, expected.x, tolerance);
        EXPECT_NEAR(actual.y, expected.y, tolerance);
        EXPECT_NEAR(std::remainder(actual.yaw - expected.yaw, 2.0 * M_PI), 0.0, tolerance);
    }

    bool hasReverseSegment(const std::vector<CurveSegment> &segments)
    {
        for (const CurveSegment &segment : segments)
            if (segment.length < 0.0)
                return true;
        return false;
    }
}  // namespace

TEST_F(PushSpaceTest, DefaultRadiiAreThePapersMushrValues)
{
    EXPECT_EQ(space_->getMode(), Mode::Free);
    EXPECT_NEAR(space_->getTurningRadius(Mode::Free), 0.29 / std::tan(0.314), 1e-12);
    EXPECT_NEAR(space_->getTurningRadius(Mode::Free), 0.8930, 1e-4);
    EXPECT_NEAR(space_->getTurningRadius(Mode::Pushing), 1.6894, 1e-4);
    EXPECT_DOUBLE_EQ(space_->getTurningRadius(), space_->getTurningRadius(Mode::Free));
    EXPECT_TRUE(space_->isReverseAllowed());
    space_->setMode(Mode::Pushing);
    EXPECT_DOUBLE_EQ(space_->getTurningRadius(), space_->getTurningRadius(Mode::Pushing));
    EXPECT_FALSE(space_->isReverseAllowed());
}

TEST_F(PushSpaceTest, RejectsImpossibleCarParameters)
{
    PushReedsSheppStateSpace::Parameters parameters;
    parameters.wheelbase = 0.0;
    EXPECT_THROW(PushReedsSheppStateSpace{parameters}, ompl::Exception);
    parameters = {};
    parameters.pushSteeringLimit = 0.0;
    EXPECT_THROW(PushReedsSheppStateSpace{parameters}, ompl::Exception);
    parameters = {};
    parameters.freeSteeringLimit = M_PI / 2.0;
    EXPECT_THROW(PushReedsSheppStateSpace{parameters}, ompl::Exception);
    parameters = {};
    parameters.freeSteeringLimit = std::nan("");
    EXPECT_THROW(PushReedsSheppStateSpace{parameters}, ompl::Exception);
}

TEST_F(PushSpaceTest, FreeModeIsOmplReedsSheppWithTheFreeRadius)
{
    auto reference = std::make_shared<ob::ReedsSheppStateSpace>(space_->getTurningRadius(Mode::Free));
    bool sawReverse = false;
    for (int i = 0; i < 500; ++i)
    {
        const auto a = state(randomPose()), b = state(randomPose());
        EXPECT_NEAR(space_->distance(a.get(), b.get()), reference->distance(a.get(), b.get()), 1e-12);
        sawReverse = sawReverse || hasReverseSegment(space_->curveSegments(a.get(), b.get()));
    }
    EXPECT_TRUE(sawReverse) << "random pairs should need reverse gear sometimes";
}

TEST_F(PushSpaceTest, ForwardOnlyModeIsDubinsAndNeverReverses)
{
    space_->setMode(Mode::Pushing);
    const double rho = space_->getTurningRadius(Mode::Pushing);
    auto dubins = std::make_shared<ob::DubinsStateSpace>(rho);
    auto reedsShepp = std::make_shared<ob::ReedsSheppStateSpace>(rho);
    bool sawLonger = false;
    for (int i = 0; i < 500; ++i)
    {
        const auto a = state(randomPose()), b = state(randomPose());
        const double distance = space_->distance(a.get(), b.get());
        EXPECT_NEAR(distance, dubins->distance(a.get(), b.get()), 1e-12);
        EXPECT_GE(distance, reedsShepp->distance(a.get(), b.get()) - 1e-9);
        sawLonger = sawLonger || distance > reedsShepp->distance(a.get(), b.get()) + 1e-3;
        EXPECT_FALSE(hasReverseSegment(space_->curveSegments(a.get(), b.get())));
    }
    EXPECT_TRUE(sawLonger) << "forbidding reverse should lengthen some curves";
}

TEST_F(PushSpaceTest, ReverseCanBeAllowedWhilePushingAndForbiddenWhenFree)
{
    PushReedsSheppStateSpace::Parameters parameters;
    parameters.freeReverseAllowed = false;
    parameters.pushReverseAllowed = true;
    PushReedsSheppStateSpace space(parameters, Mode::Pushing);
    EXPECT_TRUE(space.isReverseAllowed());
    EXPECT_TRUE(space.isMetricSpace());
    space.setMode(Mode::Free);
    EXPECT_FALSE(space.isReverseAllowed());
    EXPECT_FALSE(space.isMetricSpace());
}

TEST_F(PushSpaceTest, MetricAndSymmetryFlagsFollowTheMode)
{
    EXPECT_TRUE(space_->isMetricSpace());
    EXPECT_TRUE(space_->hasSymmetricDistance());
    EXPECT_TRUE(space_->hasSymmetricInterpolate());
    space_->setMode(Mode::Pushing);
    EXPECT_FALSE(space_->isMetricSpace());
    EXPECT_FALSE(space_->hasSymmetricDistance());
    EXPECT_FALSE(space_->hasSymmetricInterpolate());
}

TEST_F(PushSpaceTest, DistanceIsSymmetricOnlyWithReverse)
{
    for (int i = 0; i < 300; ++i)
    {
        const auto a = state(randomPose()), b = state(randomPose());
        EXPECT_NEAR(space_->distance(a.get(), b.get()), space_->distance(b.get(), a.get()), 1e-9);
    }
    // Forward-only: 0.3 m straight ahead is 0.3 m; back again needs a loop of the push radius.
    space_->setMode(Mode::Pushing);
    const auto a = state({1.0, 1.0, 0.0}), b = state({1.3, 1.0, 0.0});
    EXPECT_NEAR(space_->distance(a.get(), b.get()), 0.3, 1e-9);
    EXPECT_GT(space_->distance(b.get(), a.get()), 2.0 * M_PI * space_->getTurningRadius() - 0.3);
}

TEST_F(PushSpaceTest, EveryCurveEndsAtItsGoalInBothModes)
{
    for (Mode mode : {Mode::Free, Mode::Pushing})
    {
        space_->setMode(mode);
        ob::ScopedState<> end(space_);
        for (int i = 0; i < 2000; ++i)
        {
            const Pose2 from = randomPose(), to = randomPose();
            const auto a = state(from), b = state(to);
            const auto segments = space_->curveSegments(a.get(), b.get());
            const double length = ompl_pushr::curveLength(segments);
            ASSERT_NEAR(length, space_->distance(a.get(), b.get()), 1e-9);
            space_->stateAlongCurve(a.get(), segments, length, end.get());
            expectPoseNear(PushReedsSheppStateSpace::poseOf(end.get()), to, 1e-6);
        }
    }
}

TEST_F(PushSpaceTest, InterpolateReturnsTheEndPointsExactly)
{
    for (Mode mode : {Mode::Free, Mode::Pushing})
    {
        space_->setMode(mode);
        ob::ScopedState<> s(space_);
        for (int i = 0; i < 100; ++i)
        {
            const auto a = state(randomPose()), b = state(randomPose());
            space_->interpolate(a.get(), b.get(), 0.0, s.get());
            EXPECT_TRUE(space_->equalStates(s.get(), a.get()));
            space_->interpolate(a.get(), b.get(), 1.0, s.get());
            EXPECT_TRUE(space_->equalStates(s.get(), b.get()));
        }
    }
}

TEST_F(PushSpaceTest, InterpolatedStatesFollowTheCurveByArcLength)
{
    for (Mode mode : {Mode::Free, Mode::Pushing})
    {
        space_->setMode(mode);
        const double rho = space_->getTurningRadius();
        ob::ScopedState<> viaInterpolate(space_), viaCurve(space_), previous(space_);
        for (int i = 0; i < 100; ++i)
        {
            const auto a = state(randomPose()), b = state(randomPose());
            const auto segments = space_->curveSegments(a.get(), b.get());
            const double length = ompl_pushr::curveLength(segments);
            constexpr int kSteps = 200;
            const double step = length / kSteps;
            previous = a;
            for (int k = 1; k < kSteps; ++k)
            {
                const double t = static_cast<double>(k) / kSteps;
                space_->interpolate(a.get(), b.get(), t, viaInterpolate.get());
                space_->stateAlongCurve(a.get(), segments, t * length, viaCurve.get());
                const Pose2 p = PushReedsSheppStateSpace::poseOf(viaInterpolate.get());
                expectPoseNear(p, PushReedsSheppStateSpace::poseOf(viaCurve.get()), 1e-12);
                ASSERT_GE(p.yaw, -M_PI);
                ASSERT_LT(p.yaw, M_PI);
                // A car drives it: the pose moves at most one step and turns at most step / rho.
                const Pose2 q = PushReedsSheppStateSpace::poseOf(previous.get());
                EXPECT_LE(std::hypot(p.x - q.x, p.y - q.y), step + 1e-9);
                EXPECT_LE(std::fabs(ompl_pushr::angleDifference(p.yaw, q.yaw)), step / rho + 1e-9);
                if (mode == Mode::Pushing)  // forward only: every step goes along the heading
                    EXPECT_GT((p.x - q.x) * std::cos(q.yaw) + (p.y - q.y) * std::sin(q.yaw), -1e-12);
                previous = viaInterpolate;
            }
        }
    }
}

TEST_F(PushSpaceTest, CachingInterpolateFollowsDubinsWhenReverseIsForbidden)
{
    // OMPL's ReedsSheppMotionValidator calls the caching overload; it must check the curve the car
    // drives, not the Reeds-Shepp curve.
    space_->setMode(Mode::Pushing);
    const auto a = state({1.0, 1.0, 0.0}), b = state({1.0, 1.4, 0.0});  // parallel park: RS reverses
    const auto segments = space_->curveSegments(a.get(), b.get());
    ob::ScopedState<> cached(space_), direct(space_);
    bool firstTime = true;
    ob::ReedsSheppStateSpace::ReedsSheppPath path;
    for (double t : {0.1, 0.35, 0.6, 0.95})
    {
        space_->interpolate(a.get(), b.get(), t, firstTime, path, cached.get());
        space_->stateAlongCurve(a.get(), segments, t * ompl_pushr::curveLength(segments), direct.get());
        expectPoseNear(PushReedsSheppStateSpace::poseOf(cached.get()), PushReedsSheppStateSpace::poseOf(direct.get()),
                       1e-12);
    }
    EXPECT_NEAR(path.length() * space_->getTurningRadius(), space_->distance(a.get(), b.get()), 1e-12);
}

TEST_F(PushSpaceTest, ValidSegmentCountCoversParallelParking)
{
    // 0.3 m sideways: the Reeds-Shepp curve is metres long, but the SE(2) count OMPL 1.5.2 inherits
    // only sees 0.3 m and no net rotation.
    const auto a = state({2.0, 3.0, 0.0}), b = state({2.0, 3.3, 0.0});
    const double length = space_->distance(a.get(), b.get());
    const double longest = space_->getLongestValidSegmentLength();
    ASSERT_GT(length, 1.0);
    const unsigned int count = space_->validSegmentCount(a.get(), b.get());
    EXPECT_GE(count, length / longest);
    EXPECT_LE(count, length / longest + 1.0);
    const unsigned int inherited = space_->ob::CompoundStateSpace::validSegmentCount(a.get(), b.get());
    EXPECT_LT(inherited, length / longest) << "OMPL 1.5.2's inherited count under-samples this curve";
    EXPECT_EQ(space_->validSegmentCount(a.get(), a.get()), 1u);
}

TEST_F(PushSpaceTest, PlusPiYawIsNormalisedAndUsable)
{
    ob::ScopedState<> goal(space_);
    goal[0] = 3.0;
    goal[1] = 5.0;
    goal[2] = M_PI;
    goal.enforceBounds();
    EXPECT_DOUBLE_EQ(goal[2], -M_PI);
    PushReedsSheppStateSpace::setPose(goal.get(), {3.0, 5.0, M_PI});
    EXPECT_DOUBLE_EQ(goal[2], -M_PI);
    const auto start = state({1.0, 1.0, 0.0});
    for (Mode mode : {Mode::Free, Mode::Pushing})
    {
        space_->setMode(mode);
        EXPECT_GT(space_->distance(start.get(), goal.get()), 0.0);
        ob::ScopedState<> mid(space_);
        space_->interpolate(start.get(), goal.get(), 0.5, mid.get());
        EXPECT_GE(mid[2], -M_PI);
        EXPECT_LT(mid[2], M_PI);
    }
}

TEST_F(PushSpaceTest, IdenticalPosesGiveAnEmptyCurve)
{
    for (Mode mode : {Mode::Free, Mode::Pushing})
    {
        space_->setMode(mode);
        const auto a = state({1.5, 2.5, 0.7});
        EXPECT_NEAR(space_->distance(a.get(), a.get()), 0.0, 1e-12);
        EXPECT_TRUE(space_->curveSegments(a.get(), a.get()).empty());
        ob::ScopedState<> s(space_);
        space_->interpolate(a.get(), a.get(), 0.5, s.get());
        expectPoseNear(PushReedsSheppStateSpace::poseOf(s.get()), PushReedsSheppStateSpace::poseOf(a.get()), 1e-12);
    }
}

TEST_F(PushSpaceTest, NearIdenticalPosesGiveShortOrLoopingCurves)
{
    const Pose2 base{1.5, 2.5, 0.7};
    const Pose2 ahead = ompl_pushr::offsetAlongHeading(base, 1e-9);
    const Pose2 behind = ompl_pushr::offsetAlongHeading(base, -1e-9);
    const Pose2 beside{base.x - 1e-9 * std::sin(base.yaw), base.y + 1e-9 * std::cos(base.yaw), base.yaw};
    const Pose2 turned{base.x, base.y, base.yaw + 1e-9};
    ob::ScopedState<> end(space_);
    for (Mode mode : {Mode::Free, Mode::Pushing})
    {
        space_->setMode(mode);
        const double rho = space_->getTurningRadius();
        for (const Pose2 &goal : {ahead, behind, beside, turned})
        {
            const auto a = state(base), b = state(goal);
            const double distance = space_->distance(a.get(), b.get());
            ASSERT_TRUE(std::isfinite(distance));
            const auto segments = space_->curveSegments(a.get(), b.get());
            space_->stateAlongCurve(a.get(), segments, ompl_pushr::curveLength(segments), end.get());
            expectPoseNear(PushReedsSheppStateSpace::poseOf(end.get()), goal, 1e-6);
        }
        EXPECT_NEAR(space_->distance(state(base).get(), state(ahead).get()), 1e-9, 1e-12);
        if (mode == Mode::Free)
        {
            EXPECT_NEAR(space_->distance(state(base).get(), state(behind).get()), 1e-9, 1e-12);
            EXPECT_LT(space_->distance(state(base).get(), state(beside).get()), 0.01);
        }
        else
        {
            // OMPL's Dubins solver treats poses closer than 1e-6 rho as one (a straight of that length);
            // a millimetre behind, forward only, takes one full loop.
            EXPECT_LT(space_->distance(state(base).get(), state(behind).get()), 1e-6 * rho);
            const Pose2 millimetreBehind = ompl_pushr::offsetAlongHeading(base, -1e-3);
            EXPECT_NEAR(space_->distance(state(base).get(), state(millimetreBehind).get()), 2.0 * M_PI * rho, 0.01);
        }
    }
}

TEST_F(PushSpaceTest, RadiusOtherThanOneScalesTheCurves)
{
    // wheelbase 1, steering atan(1/2.5): rho = 2.5.
    PushReedsSheppStateSpace::Parameters parameters;
    parameters.wheelbase = 1.0;
    parameters.freeSteeringLimit = std::atan(1.0 / 2.5);
    parameters.pushSteeringLimit = std::atan(1.0 / 2.5);
    auto space = std::make_shared<PushReedsSheppStateSpace>(parameters);
    const double rho = 2.5;
    ASSERT_NEAR(space->getTurningRadius(), rho, 1e-12);
    auto unit = std::make_shared<ob::ReedsSheppStateSpace>(1.0);
    auto unitDubins = std::make_shared<ob::DubinsStateSpace>(1.0);
    ob::ScopedState<> a(space), b(space), end(space), ua(unit), ub(unit);
    // A quarter turn left is one arc of length pi rho / 2 in both modes.
    PushReedsSheppStateSpace::setPose(a.get(), {0.0, 0.0, 0.0});
    PushReedsSheppStateSpace::setPose(b.get(), {rho, rho, M_PI / 2.0});
    for (Mode mode : {Mode::Free, Mode::Pushing})
    {
        space->setMode(mode);
        double leftArc = 0.0, other = 0.0;
        for (const CurveSegment &segment : space->curveSegments(a.get(), b.get()))
            (segment.kind == CurveSegment::Kind::Left ? leftArc : other) += segment.length;
        EXPECT_NEAR(leftArc, M_PI * rho / 2.0, 1e-9);
        EXPECT_NEAR(other, 0.0, 1e-9);
    }
    // Scale invariance: rho times the unit-radius distance between poses scaled by 1 / rho.
    for (int i = 0; i < 200; ++i)
    {
        const Pose2 p = randomPose(), q = randomPose();
        PushReedsSheppStateSpace::setPose(a.get(), p);
        PushReedsSheppStateSpace::setPose(b.get(), q);
        PushReedsSheppStateSpace::setPose(ua.get(), {p.x / rho, p.y / rho, p.yaw});
        PushReedsSheppStateSpace::setPose(ub.get(), {q.x / rho, q.y / rho, q.yaw});
        space->setMode(Mode::Free);
        EXPECT_NEAR(space->distance(a.get(), b.get()), rho * unit->distance(ua.get(), ub.get()), 1e-9);
        space->setMode(Mode::Pushing);
        EXPECT_NEAR(space->distance(a.get(), b.get()), rho * unitDubins->distance(ua.get(), ub.get()), 1e-9);
        const auto segments = space->curveSegments(a.get(), b.get());
        space->stateAlongCurve(a.get(), segments, ompl_pushr::curveLength(segments), end.get());
        expectPoseNear(PushReedsSheppStateSpace::poseOf(end.get()), q, 1e-6);
    }
}

TEST_F(PushSpaceTest, MaximumExtentBoundsEveryCurve)
{
    const double se2Extent = space_->ob::SE2StateSpace::getMaximumExtent();
    for (Mode mode : {Mode::Free, Mode::Pushing})
    {
        space_->setMode(mode);
        const double extent = space_->getMaximumExtent();
        EXPECT_GT(extent, se2Extent);
        double longest = 0.0;
        for (int i = 0; i < 3000; ++i)
            longest = std::max(longest, space_->distance(state(randomPose()).get(), state(randomPose()).get()));
        EXPECT_LE(longest, extent);
        if (mode == Mode::Pushing)
            EXPECT_GT(longest, se2Extent) << "the SE(2) extent would not bound these curves";
    }
}

TEST_F(PushSpaceTest, OmplSanityChecksPassInBothModes)
{
    for (Mode mode : {Mode::Free, Mode::Pushing})
    {
        space_->setMode(mode);
        EXPECT_NO_THROW(space_->sanityChecks());
    }
}

TEST_F(PushSpaceTest, HasTheSe2DefaultProjection)
{
    ASSERT_TRUE(space_->hasDefaultProjection());
    const auto projection = space_->getDefaultProjection();
    EXPECT_EQ(projection->getDimension(), 2u);
    const auto s = state({1.25, 4.5, 0.3});
    Eigen::VectorXd value(2);
    projection->project(s.get(), value);
    EXPECT_DOUBLE_EQ(value[0], 1.25);
    EXPECT_DOUBLE_EQ(value[1], 4.5);
}

TEST_F(PushSpaceTest, ModeSwitchAfterSetupRescalesTheResolution)
{
    const double fraction = space_->getLongestValidSegmentFraction();
    EXPECT_NEAR(space_->getLongestValidSegmentLength(), fraction * space_->getMaximumExtent(), 1e-12);
    const double freeLength = space_->getLongestValidSegmentLength();
    space_->setMode(Mode::Pushing);
    EXPECT_NEAR(space_->getLongestValidSegmentLength(), fraction * space_->getMaximumExtent(), 1e-12);
    EXPECT_GT(space_->getLongestValidSegmentLength(), freeLength);
}
