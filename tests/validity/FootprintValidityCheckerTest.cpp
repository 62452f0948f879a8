#include <gtest/gtest.h>

#include <random>

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/ReedsSheppStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>

#include "ompl_pushr/state_spaces/PushReedsSheppStateSpace.h"
#include "ompl_pushr/validity/Collision2D.h"
#include "ompl_pushr/validity/FootprintValidityChecker.h"

namespace ob = ompl::base;
using namespace ompl_pushr;

namespace
{
    Environment blocksEnvironment()
    {
        Environment environment;
        environment.boxObstacles.push_back({1.0, 3.55 + 0.45, 0.0, 0.05, 0.05});
        environment.boxObstacles.push_back({3.0, 2.0, 0.4, 0.2, 0.1});
        environment.circleObstacles.push_back({2.0, 5.0, 0.1});
        return environment;
    }

    void setPose(ob::State *state, const Pose2 &pose)
    {
        auto *se2 = state->as<ob::SE2StateSpace::StateType>();
        se2->setXY(pose.x, pose.y);
        se2->setYaw(normalizeAngle(pose.yaw));
    }

    class FootprintValidityCheckerSpaces : public ::testing::TestWithParam<int>
    {
    protected:
        void SetUp() override { ompl::msg::setLogLevel(ompl::msg::LOG_WARN); }

        ob::StateSpacePtr makeSpace() const
        {
            switch (GetParam())
            {
                case 0:
                    return std::make_shared<ob::SE2StateSpace>();
                case 1:
                    return std::make_shared<ob::ReedsSheppStateSpace>(0.9);
                case 2:
                    return std::make_shared<ob::DubinsStateSpace>(0.9);
                default:
                    return std::make_shared<PushReedsSheppStateSpace>();
            }
        }
    };
}  // namespace

TEST_P(FootprintValidityCheckerSpaces, AgreesWithTheGeometryOnEverySE2Space)
{
    auto si = std::make_shared<ob::SpaceInformation>(makeSpace());
    const Environment environment = blocksEnvironment();
    const Footprint footprint = Footprint::mushrCarrying();
    for (CollisionBackendType type : {CollisionBackendType::Sat2D, CollisionBackendType::Fcl})
    {
        const FootprintValidityChecker checker(si, environment, footprint, type);
        EXPECT_EQ(checker.getBackend()->getType(), type);
        EXPECT_EQ(checker.getSpecs().clearanceComputationType, ob::StateValidityCheckerSpecs::EXACT);
        std::mt19937 rng(3);
        std::uniform_real_distribution<double> x(-0.5, 4.5), y(-0.5, 6.5), yaw(-M_PI, M_PI);
        ob::State *state = si->allocState();
        int invalid = 0;
        for (int i = 0; i < 3000; ++i)
        {
            const Pose2 pose{x(rng), y(rng), yaw(rng)};
            setPose(state, pose);
            const bool expected = !footprintCollides(footprint, pose, environment);
            ASSERT_EQ(checker.isValid(state), expected) << i;
            ASSERT_EQ(checker.isValid(pose), expected) << i;
            ASSERT_NEAR(checker.clearance(state), footprintClearance(footprint, pose, environment), 2e-6) << i;
            double distance = 0.0;
            ASSERT_EQ(checker.isValid(state, distance), expected);
            ASSERT_NEAR(distance, checker.clearance(pose), 1e-15);
            invalid += !expected;
        }
        EXPECT_GT(invalid, 300);
        EXPECT_LT(invalid, 2700);
        si->freeState(state);
    }
}

INSTANTIATE_TEST_SUITE_P(SE2Spaces, FootprintValidityCheckerSpaces, ::testing::Values(0, 1, 2, 3));

TEST(FootprintValidityChecker, RejectsNonSE2Spaces)
{
    auto si = std::make_shared<ob::SpaceInformation>(std::make_shared<ob::RealVectorStateSpace>(3));
    EXPECT_THROW(FootprintValidityChecker(si, Environment{}, Footprint::mushrCar()), ompl::Exception);
    auto se2 = std::make_shared<ob::SpaceInformation>(std::make_shared<ob::SE2StateSpace>());
    EXPECT_THROW(FootprintValidityChecker(se2, CollisionBackendPtr{}, Footprint::mushrCar()), ompl::Exception);
}

TEST(FootprintValidityChecker, CheckersShareABackendWithDifferentFootprints)
{
    auto si = std::make_shared<ob::SpaceInformation>(std::make_shared<PushReedsSheppStateSpace>());
    Environment environment;
    environment.boxObstacles.push_back({2.0, 3.0, 0.0, 0.05, 0.05});
    const CollisionBackendPtr backend = makeCollisionBackend(CollisionBackendType::Sat2D, environment);
    const FootprintValidityChecker free(si, backend, Footprint::mushrCar());
    const FootprintValidityChecker carrying(si, backend, Footprint::mushrCarrying());
    // The block's near face is at x = 1.95: the padded free footprint (0.40 m) stops 2 cm short of it, the
    // carrying footprint (0.53 m: bumper 0.38 + standoff 0.03 + block 0.1 + padding 0.02) is 11 cm into it.
    const Pose2 pose{1.53, 3.0, 0.0};
    EXPECT_TRUE(free.isValid(pose));
    EXPECT_FALSE(carrying.isValid(pose));
    EXPECT_NEAR(free.clearance(pose), 0.02, 1e-12);
    EXPECT_NEAR(carrying.clearance(pose), -0.11, 1e-12);
    EXPECT_EQ(free.getBackend(), carrying.getBackend());
}

TEST(FootprintValidityChecker, DrivesSpaceInformationIsValid)
{
    auto space = std::make_shared<PushReedsSheppStateSpace>();
    ob::RealVectorBounds bounds(2);
    bounds.setLow(0.0);
    bounds.setHigh(6.0);
    space->setBounds(bounds);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker(
        std::make_shared<FootprintValidityChecker>(si, blocksEnvironment(), Footprint::mushrCar()));
    si->setup();
    ob::State *state = si->allocState();
    setPose(state, {1.0, 4.0, 0.0});  // on the first block
    EXPECT_FALSE(si->isValid(state));
    setPose(state, {1.0, 1.0, 0.0});
    EXPECT_TRUE(si->isValid(state));
    si->freeState(state);
}
