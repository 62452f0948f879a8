#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <fcl/geometry/shape/box.h>
#include <fcl/math/motion/screw_motion.h>
#include <fcl/narrowphase/continuous_collision.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/ReedsSheppStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>

#include "ompl_pushr/state_spaces/PushReedsSheppStateSpace.h"
#include "ompl_pushr/validity/Collision2D.h"
#include "ompl_pushr/validity/CurveMotionValidator.h"
#include "ompl_pushr/validity/FootprintValidityChecker.h"

namespace ob = ompl::base;
using namespace ompl_pushr;

namespace
{
    /** A workspace large enough that the bounds never matter here. */
    Environment openEnvironment()
    {
        Environment environment;
        environment.bounds = {-20.0, -20.0, 20.0, 20.0};
        return environment;
    }

    void setPose(ob::State *state, const Pose2 &pose)
    {
        auto *se2 = state->as<ob::SE2StateSpace::StateType>();
        se2->setXY(pose.x, pose.y);
        se2->setYaw(normalizeAngle(pose.yaw));
    }

    Pose2 poseOf(const ob::State *state)
    {
        return FootprintValidityChecker::poseOf(state);
    }

    /** Everything valid, but remembers each checked pose in order. */
    class RecordingChecker : public ob::StateValidityChecker
    {
    public:
        using ob::StateValidityChecker::StateValidityChecker;
        bool isValid(const ob::State *state) const override
        {
            poses.push_back(poseOf(state));
            return true;
        }
        mutable std::vector<Pose2> poses;
    };

    struct Motion
    {
        ob::SpaceInformationPtr si;
        ob::State *from;
        ob::State *to;

        Motion(const ob::StateSpacePtr &space, const Pose2 &a, const Pose2 &b)
            : si(std::make_shared<ob::SpaceInformation>(space))
        {
            from = si->allocState();
            to = si->allocState();
            setPose(from, a);
            setPose(to, b);
        }
        ~Motion()
        {
            si->freeState(from);
            si->freeState(to);
        }
    };

    /** Largest displacement of a footprint corner between consecutive poses. */
    double largestCornerStep(const Footprint &footprint, const std::vector<Pose2> &poses)
    {
        double largest = 0.0;
        for (std::size_t i = 1; i < poses.size(); ++i)
        {
            for (double along : {-footprint.back, footprint.front})
                for (double across : {-footprint.halfWidth, footprint.halfWidth})
                {
                    const Pose2 &a = poses[i - 1], &b = poses[i];
                    const double ax = a.x + along * std::cos(a.yaw) - across * std::sin(a.yaw);
                    const double ay = a.y + along * std::sin(a.yaw) + across * std::cos(a.yaw);
                    const double bx = b.x + along * std::cos(b.yaw) - across * std::sin(b.yaw);
                    const double by = b.y + along * std::sin(b.yaw) + across * std::cos(b.yaw);
                    largest = std::max(largest, std::hypot(bx - ax, by - ay));
                }
        }
        return largest;
    }

    fcl::Transform3d planarTransform(double x, double y, double yaw)
    {
        fcl::Transform3d transform = fcl::Transform3d::Identity();
        transform.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
        transform.translation() = fcl::Vector3d(x, y, 0.0);
        return transform;
    }

    fcl::Transform3d transformOf(const Footprint &footprint, const Pose2 &pose)
    {
        const OrientedBox box = footprint.at(pose);
        return planarTransform(box.centerX, box.centerY, box.yaw);
    }

    /** OMPL.app's continuous check: one FCL screw motion between the two end poses. */
    bool screwMotionHits(const Footprint &footprint, const Pose2 &from, const Pose2 &to, const OrientedBox &obstacle)
    {
        const OrientedBox car = footprint.at(from);
        fcl::Boxd carBox(2.0 * car.halfLength, 2.0 * car.halfWidth, 1.0);
        fcl::Boxd obstacleBox(2.0 * obstacle.halfLength, 2.0 * obstacle.halfWidth, 1.0);
        const fcl::Transform3d obstaclePose = planarTransform(obstacle.centerX, obstacle.centerY, obstacle.yaw);
        fcl::ContinuousCollisionRequestd request(50, 1e-4, fcl::CCDM_SCREW, fcl::GST_LIBCCD,
                                                 fcl::CCDC_CONSERVATIVE_ADVANCEMENT);
        fcl::ContinuousCollisionResultd result;
        fcl::continuousCollide(&carBox, transformOf(footprint, from), transformOf(footprint, to), &obstacleBox,
                               obstaclePose, obstaclePose, request, result);
        return result.is_collide;
    }

    class CurveMotionValidatorTest : public ::testing::Test
    {
    protected:
        void SetUp() override { ompl::msg::setLogLevel(ompl::msg::LOG_WARN); }
    };
}  // namespace

TEST_F(CurveMotionValidatorTest, CatchesAnObstacleOnAnArcLongerThanPiThatAScrewCheckMisses)
{
    // Pushing mode forbids reverse: the shortest curve from the origin to the pose three quarters of the
    // way round the left turning circle is that 1.5 pi arc itself (the 0.5 pi reverse arc is not allowed).
    auto space = std::make_shared<PushReedsSheppStateSpace>(PushReedsSheppStateSpace::Parameters{},
                                                            PushReedsSheppStateSpace::Mode::Pushing);
    const double rho = space->getTurningRadius();
    const Pose2 start{0.0, 0.0, 0.0};
    const Pose2 goal{-rho, rho, 1.5 * M_PI};
    // A block on the true arc, half way round (the axle passes through it).
    const double half = 0.75 * M_PI;
    const OrientedBox block{rho * std::sin(half), rho * (1.0 - std::cos(half)), 0.0, 0.05, 0.05};
    Environment environment = openEnvironment();
    environment.boxObstacles.push_back(block);
    const Footprint footprint = Footprint::mushrCarrying();

    Motion motion(space, start, goal);
    const std::vector<CurveSegment> curve = space->curveSegments(motion.from, motion.to);
    double turned = 0.0;
    for (const CurveSegment &segment : curve)
    {
        EXPECT_EQ(segment.kind, CurveSegment::Kind::Left);
        EXPECT_GT(segment.length, 0.0);
        turned += segment.length / rho;
    }
    ASSERT_NEAR(turned, 1.5 * M_PI, 1e-9);

    auto checker = std::make_shared<FootprintValidityChecker>(motion.si, environment, footprint);
    motion.si->setStateValidityChecker(checker);
    auto validator = std::make_shared<CurveMotionValidator>(motion.si, 0.05, footprint.boundingRadiusAboutAxle());
    motion.si->setMotionValidator(validator);

    // Endpoint-only and screw checks pass...
    ASSERT_TRUE(checker->isValid(start));
    ASSERT_TRUE(checker->isValid(Pose2{goal.x, goal.y, normalizeAngle(goal.yaw)}));
    EXPECT_FALSE(screwMotionHits(footprint, start, goal, block));
    // ...though the screw check is able to see a block on the path it follows (the short way round,
    // clockwise about the same centre).
    const double screwHalf = -0.25 * M_PI;
    EXPECT_TRUE(screwMotionHits(footprint, start, goal,
                                {rho * std::sin(screwHalf), rho * (1.0 - std::cos(screwHalf)), 0.0, 0.05, 0.05}));
    // ...the curve validator does not miss it.
    EXPECT_FALSE(validator->checkMotion(motion.from, motion.to));
    std::pair<ob::State *, double> lastValid{motion.si->allocState(), -1.0};
    EXPECT_FALSE(validator->checkMotion(motion.from, motion.to, lastValid));
    // The car reaches the block with its carried-block bumper about 0.5 m before the axle does.
    EXPECT_GT(lastValid.second, 0.3);
    EXPECT_LT(lastValid.second, 0.5);
    motion.si->freeState(lastValid.first);

    // The stock Dubins space with the same radius is followed along the same arc.
    auto dubins = std::make_shared<ob::DubinsStateSpace>(rho);
    Motion stock(dubins, start, goal);
    stock.si->setStateValidityChecker(std::make_shared<FootprintValidityChecker>(stock.si, environment, footprint));
    CurveMotionValidator stockValidator(stock.si, 0.05, footprint.boundingRadiusAboutAxle());
    EXPECT_FALSE(stockValidator.checkMotion(stock.from, stock.to));
}

TEST_F(CurveMotionValidatorTest, CatchesAThinWallBetweenCoarseSamples)
{
    auto space = std::make_shared<PushReedsSheppStateSpace>();
    Environment environment = openEnvironment();
    // 2 mm thick, across a 2 m straight drive. The car's body covers the wall only while the axle is
    // between 1.249 and 1.751 m, which falls between samples 1 m apart.
    environment.boxObstacles.push_back({1.65, 3.0, 0.0, 0.001, 0.5});
    Motion motion(space, {0.0, 3.0, 0.0}, {2.0, 3.0, 0.0});
    motion.si->setStateValidityChecker(
        std::make_shared<FootprintValidityChecker>(motion.si, environment, Footprint::mushrCar()));

    const CurveMotionValidator coarse(motion.si, 1.0);
    EXPECT_EQ(coarse.checkedStateCount(motion.from, motion.to), 2u);
    EXPECT_TRUE(coarse.checkMotion(motion.from, motion.to));

    const CurveMotionValidator fine(motion.si, 0.05, Footprint::mushrCar().boundingRadiusAboutAxle());
    EXPECT_EQ(fine.checkedStateCount(motion.from, motion.to), 40u);
    EXPECT_FALSE(fine.checkMotion(motion.from, motion.to));
    std::pair<ob::State *, double> lastValid{nullptr, -1.0};
    EXPECT_FALSE(fine.checkMotion(motion.from, motion.to, lastValid));
    // Last valid sample: axle at 1.20 m, the next one (1.25 m) puts the bumper on the wall.
    EXPECT_NEAR(lastValid.second, 1.20 / 2.0, 1e-9);
}

TEST_F(CurveMotionValidatorTest, NoFootprintCornerMovesMoreThanTheGapOnATightArc)
{
    auto space = std::make_shared<PushReedsSheppStateSpace>();
    const double rho = space->getTurningRadius();
    const Footprint footprint = Footprint::mushrCarrying();
    // One radian of a left turn (a single arc), then the same with a reverse parallel-parking curve.
    const std::vector<std::pair<Pose2, Pose2>> motions{
        {{0.0, 0.0, 0.0}, {rho * std::sin(1.0), rho * (1.0 - std::cos(1.0)), 1.0}}, {{0.0, 0.0, 0.0}, {0.0, 0.4, 0.0}}};
    for (const auto &[a, b] : motions)
    {
        Motion motion(space, a, b);
        auto recorder = std::make_shared<RecordingChecker>(motion.si);
        motion.si->setStateValidityChecker(recorder);
        const double maxGap = 0.05;

        const CurveMotionValidator cornerAware(motion.si, maxGap, footprint.boundingRadiusAboutAxle());
        std::pair<ob::State *, double> lastValid{nullptr, -1.0};
        ASSERT_TRUE(cornerAware.checkMotion(motion.from, motion.to, lastValid));
        EXPECT_EQ(lastValid.second, -1.0);  // untouched on success
        std::vector<Pose2> poses{a};
        poses.insert(poses.end(), recorder->poses.begin(), recorder->poses.end());
        ASSERT_EQ(recorder->poses.size(), cornerAware.checkedStateCount(motion.from, motion.to));
        EXPECT_LE(largestCornerStep(footprint, poses), maxGap + 1e-12);
        // The last checked state is the goal itself.
        EXPECT_NEAR(recorder->poses.back().x, b.x, 1e-12);
        EXPECT_NEAR(recorder->poses.back().y, b.y, 1e-12);
        // Every checked state lies on the space's own curve.
        const auto segments = space->curveSegments(motion.from, motion.to);
        ob::State *onCurve = motion.si->allocState();
        for (const Pose2 &pose : recorder->poses)
        {
            bool matched = false;
            for (int k = 0; k <= 4000 && !matched; ++k)
            {
                space->stateAlongCurve(motion.from, segments, curveLength(segments) * k / 4000.0, onCurve);
                const Pose2 expected = poseOf(onCurve);
                matched = distanceXY(expected, pose) < 2e-3 && std::abs(angleDifference(expected.yaw, pose.yaw)) < 2e-3;
            }
            EXPECT_TRUE(matched) << pose.x << " " << pose.y << " " << pose.yaw;
        }
        motion.si->freeState(onCurve);

        // Spacing the axle alone by the gap lets the corners swing farther than the gap.
        recorder->poses.clear();
        const CurveMotionValidator axleOnly(motion.si, maxGap, 0.0);
        ASSERT_TRUE(axleOnly.checkMotion(motion.from, motion.to, lastValid));
        std::vector<Pose2> axlePoses{a};
        axlePoses.insert(axlePoses.end(), recorder->poses.begin(), recorder->poses.end());
        EXPECT_GT(largestCornerStep(footprint, axlePoses), 1.1 * maxGap);
    }
}

TEST_F(CurveMotionValidatorTest, LastValidContract)
{
    auto space = std::make_shared<PushReedsSheppStateSpace>();
    Environment environment = openEnvironment();
    environment.boxObstacles.push_back({2.01, 3.0, 0.0, 0.05, 0.05});  // near face at x = 1.96
    Motion motion(space, {0.5, 3.0, 0.0}, {2.5, 3.0, 0.0});
    auto checker = std::make_shared<FootprintValidityChecker>(motion.si, environment, Footprint::mushrCar());
    motion.si->setStateValidityChecker(checker);
    const CurveMotionValidator validator(motion.si, 0.05);

    std::pair<ob::State *, double> lastValid{motion.si->allocState(), -1.0};
    EXPECT_FALSE(validator.checkMotion(motion.from, motion.to, lastValid));
    // The bumper reaches the block when the axle has driven 1.06 m of the 2 m: the last valid sample is
    // less than one gap before that.
    EXPECT_GE(lastValid.second, (1.06 - 0.05) / 2.0);
    EXPECT_LT(lastValid.second, 1.06 / 2.0);
    EXPECT_TRUE(checker->isValid(lastValid.first));
    ob::State *interpolated = motion.si->allocState();
    space->interpolate(motion.from, motion.to, lastValid.second, interpolated);
    EXPECT_LT(motion.si->distance(interpolated, lastValid.first), 1e-9);
    // One gap further is in collision.
    space->interpolate(motion.from, motion.to, lastValid.second + 0.05 / 2.0, interpolated);
    EXPECT_FALSE(checker->isValid(interpolated));

    // Blocked right at the start: the last valid state is the start itself, at 0.
    Motion blocked(space, {1.54, 3.0, 0.0}, {2.5, 3.0, 0.0});
    blocked.si->setStateValidityChecker(checker);
    const CurveMotionValidator blockedValidator(blocked.si, 0.05);
    EXPECT_FALSE(blockedValidator.checkMotion(blocked.from, blocked.to, lastValid));
    EXPECT_EQ(lastValid.second, 0.0);
    EXPECT_LT(blocked.si->distance(lastValid.first, blocked.from), 1e-12);

    // On success both members are left untouched.
    Motion clear(space, {0.5, 1.0, 0.0}, {2.5, 1.0, 0.0});
    clear.si->setStateValidityChecker(checker);
    const CurveMotionValidator clearValidator(clear.si, 0.05);
    setPose(lastValid.first, {9.0, 9.0, 0.5});
    lastValid.second = -7.0;
    EXPECT_TRUE(clearValidator.checkMotion(clear.from, clear.to, lastValid));
    EXPECT_EQ(lastValid.second, -7.0);
    EXPECT_EQ(poseOf(lastValid.first).x, 9.0);
    // A null state pointer is allowed.
    std::pair<ob::State *, double> onlyTime{nullptr, -1.0};
    EXPECT_FALSE(validator.checkMotion(motion.from, motion.to, onlyTime));
    EXPECT_GE(onlyTime.second, 0.0);

    // Counters: two failures and one success on `validator`, plus the plain overload.
    EXPECT_TRUE(clearValidator.checkMotion(clear.from, clear.to));
    EXPECT_EQ(clearValidator.getValidMotionCount(), 2u);
    EXPECT_EQ(clearValidator.getInvalidMotionCount(), 0u);
    EXPECT_FALSE(validator.checkMotion(motion.from, motion.to));
    EXPECT_EQ(validator.getInvalidMotionCount(), 3u);
    EXPECT_EQ(validator.getValidMotionCount(), 0u);

    motion.si->freeState(lastValid.first);
    motion.si->freeState(interpolated);
}

TEST_F(CurveMotionValidatorTest, InvalidGoalFailsBothOverloads)
{
    auto space = std::make_shared<PushReedsSheppStateSpace>();
    Environment environment = openEnvironment();
    environment.circleObstacles.push_back({3.0, 0.0, 0.1});
    Motion motion(space, {0.0, 0.0, 0.0}, {3.0, 0.0, 0.0});
    motion.si->setStateValidityChecker(
        std::make_shared<FootprintValidityChecker>(motion.si, environment, Footprint::mushrCar()));
    const CurveMotionValidator validator(motion.si, 0.05);
    EXPECT_FALSE(validator.checkMotion(motion.from, motion.to));
    std::pair<ob::State *, double> lastValid{nullptr, -1.0};
    EXPECT_FALSE(validator.checkMotion(motion.from, motion.to, lastValid));
    EXPECT_GE(lastValid.second, 0.0);
    EXPECT_LT(lastValid.second, 1.0);
}

TEST_F(CurveMotionValidatorTest, StockSpacesAreSampledAlongTheirOwnCurves)
{
    const double radius = 0.437;
    // Reeds-Shepp, radius 1: a 2 m straight needs 40 states, a quarter turn (pi/2 m) with the corner swing
    // factor 1 + 0.437 needs ceil(pi/2 * 1.437 / 0.05) = 46.
    {
        Motion straight(std::make_shared<ob::ReedsSheppStateSpace>(1.0), {0.0, 0.0, 0.0}, {2.0, 0.0, 0.0});
        straight.si->setStateValidityChecker(std::make_shared<RecordingChecker>(straight.si));
        EXPECT_EQ(CurveMotionValidator(straight.si, 0.05, radius).checkedStateCount(straight.from, straight.to), 40u);
        Motion turn(std::make_shared<ob::ReedsSheppStateSpace>(1.0), {0.0, 0.0, 0.0}, {1.0, 1.0, M_PI / 2});
        EXPECT_EQ(CurveMotionValidator(turn.si, 0.05, radius).checkedStateCount(turn.from, turn.to), 46u);
    }
    // Dubins and plain SE(2): every checked state lies on the space's interpolation, evenly spaced.
    for (int family = 0; family < 3; ++family)
    {
        ob::StateSpacePtr space;
        if (family == 0)
            space = std::make_shared<ob::DubinsStateSpace>(0.8);
        else if (family == 1)
            space = std::make_shared<ob::DubinsStateSpace>(0.8, true);
        else
            space = std::make_shared<ob::SE2StateSpace>();
        Motion motion(space, {0.0, 0.0, 0.0}, {-0.5, 1.0, -2.5});
        auto recorder = std::make_shared<RecordingChecker>(motion.si);
        motion.si->setStateValidityChecker(recorder);
        const CurveMotionValidator validator(motion.si, 0.05, radius);
        std::pair<ob::State *, double> lastValid{nullptr, -1.0};
        ASSERT_TRUE(validator.checkMotion(motion.from, motion.to, lastValid));
        const std::size_t n = recorder->poses.size();
        ASSERT_EQ(n, validator.checkedStateCount(motion.from, motion.to));
        ob::State *expected = motion.si->allocState();
        for (std::size_t k = 1; k <= n; ++k)
        {
            space->interpolate(motion.from, motion.to, static_cast<double>(k) / n, expected);
            EXPECT_LT(distanceXY(poseOf(expected), recorder->poses[k - 1]), 1e-9) << family << " " << k;
        }
        motion.si->freeState(expected);
        if (family == 2)
        {
            // SE(2) interpolation: 1.118 m of travel plus 2.5 rad of turn at 0.437 m.
            EXPECT_EQ(n, static_cast<std::size_t>(std::ceil((std::hypot(0.5, 1.0) + radius * 2.5) / 0.05)));
        }
        else
        {
            // Dubins: the whole curve at the arc spacing.
            const double length = motion.si->distance(motion.from, motion.to);
            EXPECT_EQ(n, static_cast<std::size_t>(std::ceil(length * (1.0 + radius / 0.8) / 0.05 - 1e-9)));
        }
    }
}

TEST_F(CurveMotionValidatorTest, RejectsBadArguments)
{
    auto vector = std::make_shared<ob::SpaceInformation>(std::make_shared<ob::RealVectorStateSpace>(2));
    EXPECT_THROW(CurveMotionValidator(vector, 0.05), ompl::Exception);
    auto se2 = std::make_shared<ob::SpaceInformation>(std::make_shared<ob::SE2StateSpace>());
    EXPECT_THROW(CurveMotionValidator(se2, 0.0), ompl::Exception);
    EXPECT_THROW(CurveMotionValidator(se2, std::nan("")), ompl::Exception);
    EXPECT_THROW(CurveMotionValidator(se2, 0.05, -1.0), ompl::Exception);
    CurveMotionValidator validator(se2);
    EXPECT_DOUBLE_EQ(validator.getMaxGap(), CurveMotionValidator::kDefaultMaxGap);
    validator.setMaxGap(0.1);
    EXPECT_DOUBLE_EQ(validator.getMaxGap(), 0.1);
}
