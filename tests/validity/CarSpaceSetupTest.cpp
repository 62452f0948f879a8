#include <gtest/gtest.h>

#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "ompl_pushr/state_spaces/PushReedsSheppStateSpace.h"
#include "ompl_pushr/validity/CarSpaceSetup.h"
#include "ompl_pushr/validity/FclCollisionBackend.h"
#include "ompl_pushr/validity/FootprintValidityChecker.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using namespace ompl_pushr;

namespace
{
    /** The 4 x 6 m workspace with ex1's two blocks and a wall across the middle that leaves a 1 m gap on
        the right. */
    Environment corridorEnvironment()
    {
        Environment environment;
        environment.boxObstacles.push_back({1.0, 4.0, 0.0, 0.05, 0.05});
        environment.boxObstacles.push_back({3.0, 4.0, 0.0, 0.05, 0.05});
        environment.boxObstacles.push_back({1.5, 2.5, 0.0, 1.5, 0.1});
        return environment;
    }

    void setPose(ob::State *state, const Pose2 &pose)
    {
        auto *se2 = state->as<ob::SE2StateSpace::StateType>();
        se2->setXY(pose.x, pose.y);
        se2->setYaw(normalizeAngle(pose.yaw));
    }
}  // namespace

TEST(CarSpaceSetup, StockPlannerFindsAPathThatADenseIndependentCheckAccepts)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    ompl::RNG::setSeed(42);
    auto space = std::make_shared<PushReedsSheppStateSpace>();
    ob::RealVectorBounds bounds(2);
    bounds.setLow(0, 0.0);
    bounds.setHigh(0, 4.0);
    bounds.setLow(1, 0.0);
    bounds.setHigh(1, 6.0);
    space->setBounds(bounds);

    og::SimpleSetup setup(space);
    const Environment environment = corridorEnvironment();
    const Footprint footprint = Footprint::mushrCar();
    configureCarSpaceInformation(setup.getSpaceInformation(), environment, footprint);
    setup.setPlanner(std::make_shared<og::RRTConnect>(setup.getSpaceInformation()));

    ob::ScopedState<> start(space), goal(space);
    setPose(start.get(), {0.5, 0.5, 0.0});
    setPose(goal.get(), {1.0, 5.3, M_PI / 2});
    setup.setStartAndGoalStates(start, goal);
    setup.setup();

    // SpaceInformation::setup() kept our validator (it would otherwise pick ReedsSheppMotionValidator).
    const ob::SpaceInformationPtr &si = setup.getSpaceInformation();
    ASSERT_NE(dynamic_cast<const CurveMotionValidator *>(si->getMotionValidator().get()), nullptr);
    ASSERT_NE(dynamic_cast<const FootprintValidityChecker *>(si->getStateValidityChecker().get()), nullptr);

    ASSERT_EQ(setup.solve(20.0), ob::PlannerStatus::EXACT_SOLUTION);
    setup.simplifySolution();
    const og::PathGeometric &path = setup.getSolutionPath();
    ASSERT_GE(path.getStateCount(), 2u);

    // Re-check densely with the other backend, along the space's own interpolation: 2 mm steps of the axle.
    const FclCollisionBackend reference(environment);
    ob::State *sample = si->allocState();
    std::size_t checked = 0;
    for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
    {
        const ob::State *a = path.getState(i);
        const ob::State *b = path.getState(i + 1);
        const auto steps = static_cast<unsigned int>(std::ceil(space->distance(a, b) / 0.002)) + 1;
        for (unsigned int k = 0; k <= steps; ++k, ++checked)
        {
            space->interpolate(a, b, static_cast<double>(k) / steps, sample);
            const Pose2 pose = FootprintValidityChecker::poseOf(sample);
            ASSERT_FALSE(reference.collides(footprint, pose))
                << "segment " << i << " at " << pose.x << ", " << pose.y << ", " << pose.yaw;
        }
    }
    si->freeState(sample);
    // The wall forces a detour through the gap at x > 3: the path is far longer than the 4.8 m straight
    // distance between the end points.
    EXPECT_GT(path.length(), 6.0);
    EXPECT_GT(checked, 3000u);
    const Pose2 end = FootprintValidityChecker::poseOf(path.getState(path.getStateCount() - 1));
    EXPECT_NEAR(end.x, 1.0, 1e-6);
    EXPECT_NEAR(end.y, 5.3, 1e-6);
}
