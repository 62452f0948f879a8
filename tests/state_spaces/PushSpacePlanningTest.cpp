#include <cmath>
#include <functional>
#include <memory>
#include <string>

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "ompl_pushr/state_spaces/PushReedsSheppStateSpace.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using ompl_pushr::Pose2;
using ompl_pushr::PushReedsSheppStateSpace;
using Mode = PushReedsSheppStateSpace::Mode;

namespace
{
    // A 10 x 10 m room with a disc in the middle; the car's reference point must stay 0.3 m clear of it.
    constexpr double kRoom = 10.0;
    constexpr double kDiscX = 5.0, kDiscY = 5.0, kDiscRadius = 1.5, kClearance = 0.3;

    bool poseIsFree(const Pose2 &pose)
    {
        return pose.x >= 0.0 && pose.x <= kRoom && pose.y >= 0.0 && pose.y <= kRoom &&
               std::hypot(pose.x - kDiscX, pose.y - kDiscY) > kDiscRadius + kClearance;
    }

    struct PlanningCase
    {
        Mode mode;
        std::string planner;
    };

    class PushSpacePlanning : public ::testing::TestWithParam<PlanningCase>
    {
    };

    og::SimpleSetup makeSetup(Mode mode)
    {
        auto space = std::make_shared<PushReedsSheppStateSpace>(PushReedsSheppStateSpace::Parameters{}, mode);
        ob::RealVectorBounds bounds(2);
        bounds.setLow(0.0);
        bounds.setHigh(kRoom);
        space->setBounds(bounds);
        og::SimpleSetup setup(space);
        setup.setStateValidityChecker([](const ob::State *state)
                                      { return poseIsFree(PushReedsSheppStateSpace::poseOf(state)); });
        setup.getSpaceInformation()->setStateValidityCheckingResolution(0.002);
        ob::ScopedState<> start(space), goal(space);
        PushReedsSheppStateSpace::setPose(start.get(), {1.0, 5.0, 0.0});
        goal[0] = 9.0;
        goal[1] = 5.0;
        // Free: turn around, and +pi on purpose (OMPL 1.5.2 asserts yaws in [-pi, pi); enforceBounds must
        // make it -pi first). Pushing: push the block past the disc.
        goal[2] = mode == Mode::Free ? M_PI : 0.0;
        goal.enforceBounds();
        setup.setStartAndGoalStates(start, goal, 0.05);
        return setup;
    }
}  // namespace

TEST_P(PushSpacePlanning, StockPlannerFindsADrivableCollisionFreePath)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const PlanningCase planningCase = GetParam();
    og::SimpleSetup setup = makeSetup(planningCase.mode);
    const auto &si = setup.getSpaceInformation();
    if (planningCase.planner == "RRTConnect")
        setup.setPlanner(std::make_shared<og::RRTConnect>(si));
    else
        setup.setPlanner(std::make_shared<og::RRTstar>(si));
    setup.setup();
    ASSERT_FALSE(si->checkMotion(setup.getProblemDefinition()->getStartState(0),
                                 setup.getProblemDefinition()->getGoal()->as<ob::GoalState>()->getState()));
    // Deterministic: a fixed seed, and an iteration budget rather than a time limit decides the result (the
    // termination condition is evaluated once per planner iteration; 60 s only guards against a hang).
    ompl::RNG::setSeed(42);
    const unsigned budget = planningCase.planner == "RRTConnect" ? 20000u : 1000u;
    unsigned evaluations = 0;
    const ob::PlannerTerminationCondition iterations([&evaluations, budget] { return ++evaluations > budget; });
    const ob::PlannerStatus status =
        setup.solve(ob::plannerOrTerminationCondition(iterations, ob::timedPlannerTerminationCondition(60.0)));
    ASSERT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION);

    const og::PathGeometric &path = setup.getSolutionPath();
    ASSERT_GE(path.getStateCount(), 3u) << "the direct curve runs through the disc";
    EXPECT_TRUE(path.check());
    const auto &space = si->getStateSpace();
    const auto *pushSpace = space->as<PushReedsSheppStateSpace>();
    const Pose2 first = PushReedsSheppStateSpace::poseOf(path.getState(0));
    EXPECT_NEAR(first.x, 1.0, 1e-12);
    EXPECT_NEAR(first.y, 5.0, 1e-12);
    const Pose2 last = PushReedsSheppStateSpace::poseOf(path.getState(path.getStateCount() - 1));
    EXPECT_LE(std::hypot(last.x - 9.0, last.y - 5.0), 0.05);

    // Independent of OMPL's motion validator: walk every edge along its curve every 2 cm.
    ob::ScopedState<> probe(space);
    for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
    {
        const auto segments = pushSpace->curveSegments(path.getState(i), path.getState(i + 1));
        const double length = ompl_pushr::curveLength(segments);
        for (double s = 0.0; s <= length; s += 0.02)
        {
            pushSpace->stateAlongCurve(path.getState(i), segments, s, probe.get());
            ASSERT_TRUE(poseIsFree(PushReedsSheppStateSpace::poseOf(probe.get())))
                << "edge " << i << " at " << s << " m of " << length;
        }
        if (planningCase.mode == Mode::Pushing)
            for (const auto &segment : segments)
                EXPECT_GE(segment.length, 0.0) << "a pushing car never reverses";
    }
}

INSTANTIATE_TEST_SUITE_P(BothModes, PushSpacePlanning,
                         ::testing::Values(PlanningCase{Mode::Free, "RRTConnect"}, PlanningCase{Mode::Free, "RRTstar"},
                                           PlanningCase{Mode::Pushing, "RRTConnect"},
                                           PlanningCase{Mode::Pushing, "RRTstar"}),
                         [](const ::testing::TestParamInfo<PlanningCase> &info) {
                             return std::string(info.param.mode == Mode::Free ? "Free" : "Pushing") +
                                    info.param.planner;
                         });
