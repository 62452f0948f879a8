#include <cmath>

#include <gtest/gtest.h>
#include <ompl/base/PlannerData.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include "MultiRobotTestProblems.h"
#include "ompl_pushr/multirobot/CLCBS.h"
#include "ompl_pushr/multirobot/MultiRobotGoal.h"
#include "ompl_pushr/multirobot/MultiRobotMotionValidator.h"
#include "ompl_pushr/multirobot/MultiRobotSetup.h"
#include "ompl_pushr/multirobot/MultiRobotStateSpace.h"
#include "ompl_pushr/multirobot/MultiRobotValidityChecker.h"
#include "ompl_pushr/multirobot/PrioritizedPlanner.h"

using namespace ompl_pushr;
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    class MultiRobotOmplTest : public ::testing::Test
    {
    protected:
        void SetUp() override { ompl::msg::setLogLevel(ompl::msg::LOG_WARN); }
    };

    MultiRobotProblem swap()
    {
        return test::mushrArena({{1.0, 3.0, 0.0}, {3.0, 3.0, -M_PI}}, {{3.0, 3.0, 0.0}, {1.0, 3.0, -M_PI}});
    }

    /** Checks every edge of a joint path by its own dense sampling of each robot's steering curve
        (space interpolation every 1 cm of the longest robot curve) with footprint tests written here. */
    bool denselyValid(const MultiRobotProblem &problem, const MultiRobotSetup &setup, const og::PathGeometric &path)
    {
        const auto &space = *setup.getStateSpace()->as<MultiRobotStateSpace>();
        ob::State *probe = setup.getSpaceInformation()->allocState();
        bool valid = true;
        for (std::size_t e = 0; valid && e + 1 < path.getStateCount(); ++e)
        {
            double longest = 0.0;
            for (std::size_t i = 0; i < problem.robots.size(); ++i)
                longest = std::max(longest, space.getSubspace(i)->distance(
                                                path.getState(e)->as<ob::CompoundState>()->components[i],
                                                path.getState(e + 1)->as<ob::CompoundState>()->components[i]));
            const int samples = std::max(1, static_cast<int>(std::ceil(longest / 0.01)));
            for (int k = 0; valid && k <= samples; ++k)
            {
                space.interpolate(path.getState(e), path.getState(e + 1), static_cast<double>(k) / samples, probe);
                const std::vector<Pose2> poses = space.getPoses(probe);
                for (std::size_t i = 0; valid && i < poses.size(); ++i)
                {
                    valid = !footprintCollides(problem.robots[i].footprint, poses[i], problem.environment);
                    for (std::size_t j = i + 1; valid && j < poses.size(); ++j)
                        valid = !footprintsOverlap(problem.robots[i].footprint, poses[i], problem.robots[j].footprint,
                                                   poses[j]);
                }
            }
        }
        setup.getSpaceInformation()->freeState(probe);
        return valid;
    }
}  // namespace

TEST_F(MultiRobotOmplTest, JointSpaceHoldsOneCarSpacePerRobot)
{
    MultiRobotProblem problem = swap();
    problem.robots[1].allowReverse = true;
    problem.robots[1].maxSteering = 0.2;
    MultiRobotStateSpace space(problem);
    ASSERT_EQ(space.getRobotCount(), 2u);
    EXPECT_EQ(space.getSubspaceCount(), 2u);
    EXPECT_FALSE(space.getRobotSpace(0).isReverseAllowed());
    EXPECT_TRUE(space.getRobotSpace(1).isReverseAllowed());
    EXPECT_NEAR(space.getRobotSpace(1).getTurningRadius(), kMushrWheelbase / std::tan(0.2), 1e-12);
    ob::State *state = space.allocState();
    space.setPoses(state, {{1.0, 2.0, M_PI}, {3.0, 4.0, 0.5}});
    EXPECT_DOUBLE_EQ(space.getPose(state, 1).x, 3.0);
    EXPECT_DOUBLE_EQ(space.getPose(state, 0).yaw, -M_PI);  // +pi is stored as -pi (OMPL asserts [-pi, pi))
    space.freeState(state);
}

TEST_F(MultiRobotOmplTest, ValidityCheckerAndGoalSeeEveryRobot)
{
    MultiRobotSetup setup(swap());
    const auto &space = *setup.getStateSpace()->as<MultiRobotStateSpace>();
    ob::ScopedState<> state(setup.getSpaceInformation());
    space.setPoses(state.get(), {{1.0, 3.0, 0.0}, {3.0, 3.0, 0.0}});
    EXPECT_TRUE(setup.getStateValidityChecker()->isValid(state.get()));
    space.setPoses(state.get(), {{1.0, 3.0, 0.0}, {1.3, 3.1, 0.0}});  // robots overlap
    EXPECT_FALSE(setup.getStateValidityChecker()->isValid(state.get()));
    EXPECT_LT(setup.getStateValidityChecker()->clearance(state.get()), 0.0);

    const auto *goal = setup.getGoal()->as<MultiRobotGoal>();
    goal->sampleGoal(state.get());
    EXPECT_TRUE(goal->isSatisfied(state.get()));
    space.setPose(state.get(), 1, {1.0, 3.1, -M_PI});
    EXPECT_FALSE(goal->isSatisfied(state.get()));
    EXPECT_NEAR(goal->distanceGoal(state.get()), 0.1 - swap().goalPositionTolerance, 1e-9);
}

TEST_F(MultiRobotOmplTest, MotionValidatorFollowsEachRobotsCurve)
{
    MultiRobotProblem problem = swap();
    problem.environment.circleObstacles.push_back({2.0, 1.0, 0.1});
    MultiRobotSetup setup(problem);
    setup.setup();
    const auto &space = *setup.getStateSpace()->as<MultiRobotStateSpace>();
    ob::ScopedState<> a(setup.getSpaceInformation()), b(setup.getSpaceInformation());
    // Robot 0 drives straight through the obstacle; robot 1 stays clear.
    space.setPoses(a.get(), {{1.0, 1.0, 0.0}, {1.0, 5.0, 0.0}});
    space.setPoses(b.get(), {{3.0, 1.0, 0.0}, {3.0, 5.0, 0.0}});
    EXPECT_FALSE(setup.getSpaceInformation()->checkMotion(a.get(), b.get()));
    space.setPoses(a.get(), {{1.0, 2.0, 0.0}, {1.0, 5.0, 0.0}});
    space.setPoses(b.get(), {{3.0, 2.0, 0.0}, {3.0, 5.0, 0.0}});
    EXPECT_TRUE(setup.getSpaceInformation()->checkMotion(a.get(), b.get()));
    // Swapping places along one line: the robots meet half-way.
    space.setPoses(a.get(), {{1.0, 2.0, 0.0}, {3.0, 2.0, -M_PI}});
    space.setPoses(b.get(), {{3.0, 2.0, 0.0}, {1.0, 2.0, -M_PI}});
    std::pair<ob::State *, double> lastValid{setup.getSpaceInformation()->allocState(), 0.0};
    EXPECT_FALSE(setup.getSpaceInformation()->getMotionValidator()->checkMotion(a.get(), b.get(), lastValid));
    EXPECT_GT(lastValid.second, 0.1);
    EXPECT_LT(lastValid.second, 0.5);
    setup.getSpaceInformation()->freeState(lastValid.first);
}

TEST_F(MultiRobotOmplTest, CLCBSSolvesThroughSimpleSetup)
{
    const MultiRobotProblem problem = swap();
    MultiRobotSetup setup(problem);
    auto planner = std::make_shared<CLCBS>(setup.getSpaceInformation());
    setup.setPlanner(planner);
    ASSERT_EQ(setup.solve(30.0), ob::PlannerStatus::EXACT_SOLUTION);
    const og::PathGeometric &path = setup.getSolutionPath();
    const MultiRobotSolution &solution = planner->getSolution();
    ASSERT_TRUE(solution.solved());
    // Waypoint k = every robot at time k * step.
    ASSERT_EQ(path.getStateCount(), solution.trajectories[0].size());
    EXPECT_NEAR((path.getStateCount() - 1) * problem.stepDuration, solution.makespan, 1e-9);
    const auto &space = *setup.getStateSpace()->as<MultiRobotStateSpace>();
    for (std::size_t k = 0; k < path.getStateCount(); ++k)
        for (std::size_t i = 0; i < 2; ++i)
            EXPECT_NEAR(space.getPose(path.getState(k), i).x, solution.trajectories[i][k].pose.x, 1e-12);
    EXPECT_TRUE(setup.getGoal()->isSatisfied(path.getState(path.getStateCount() - 1)));
    EXPECT_TRUE(path.check());
    EXPECT_TRUE(denselyValid(problem, setup, path));
    const PlanValidationReport report = validatePlan(problem, solution.trajectories);
    EXPECT_TRUE(report.valid) << test::describe(report);

    ob::PlannerData data(setup.getSpaceInformation());
    planner->getPlannerData(data);
    EXPECT_EQ(data.properties.at("conflicts INTEGER"), std::to_string(solution.conflicts));
    EXPECT_GT(std::stoul(data.properties.at("low level expansions INTEGER")), 0u);
    EXPECT_NEAR(std::stod(data.properties.at("makespan REAL")), solution.makespan, 1e-6);
    EXPECT_NEAR(std::stod(data.properties.at("flowtime REAL")), solution.flowtime, 1e-6);
    EXPECT_TRUE(data.properties.count("high level expansions INTEGER"));
    EXPECT_EQ(data.numVertices(), path.getStateCount());
}

TEST_F(MultiRobotOmplTest, EveryTunableIsADeclaredParameter)
{
    MultiRobotSetup setup(swap());
    CLCBS planner(setup.getSpaceInformation());
    for (const char *name : {"heuristic_weight", "penalty_turning", "penalty_hard_turning", "penalty_reversing",
                             "penalty_direction_change", "constraint_steps", "footprint_inflation", "batch_size",
                             "check_between_steps", "analytic_expansion_factor", "low_level_node_limit",
                             "memory_limit_mb", "robot0_max_steering", "robot1_max_steering"})
        EXPECT_TRUE(planner.params().hasParam(name)) << name;
    EXPECT_TRUE(planner.params().setParam("batch_size", "3"));
    EXPECT_EQ(planner.getBatchSize(), 3u);
    EXPECT_TRUE(planner.params().setParam("robot1_max_steering", "0.2"));
    EXPECT_DOUBLE_EQ(planner.getRobotMaxSteering(1), 0.2);
    EXPECT_TRUE(planner.params().setParam("check_between_steps", "0"));
    EXPECT_FALSE(planner.getCheckBetweenSteps());
    EXPECT_THROW(CLCBS(std::make_shared<ob::SpaceInformation>(std::make_shared<PushReedsSheppStateSpace>())),
                 ompl::Exception);
}

TEST_F(MultiRobotOmplTest, PlannerStatusesNameTheProblem)
{
    MultiRobotProblem overlappingGoals = swap();
    overlappingGoals.goals[1] = {3.2, 3.1, 0.0};
    MultiRobotSetup goals(overlappingGoals);
    goals.setPlanner(std::make_shared<CLCBS>(goals.getSpaceInformation()));
    EXPECT_EQ(goals.solve(10.0), ob::PlannerStatus::INVALID_GOAL);

    MultiRobotProblem blockedStart = swap();
    blockedStart.environment.circleObstacles.push_back({1.2, 3.0, 0.05});
    MultiRobotSetup starts(blockedStart);
    starts.setPlanner(std::make_shared<PrioritizedPlanner>(starts.getSpaceInformation()));
    EXPECT_EQ(starts.solve(10.0), ob::PlannerStatus::INVALID_START);

    MultiRobotSetup crowded(test::congestedCrossing());
    crowded.setPlanner(std::make_shared<CLCBS>(crowded.getSpaceInformation()));
    EXPECT_EQ(crowded.solve(0.3), ob::PlannerStatus::TIMEOUT);
}

TEST_F(MultiRobotOmplTest, StockPlannerIsACentralisedBaseline)
{
    // RRTConnect on the joint space of two cars: the joint validity checker and motion validator make
    // its plan collision-free, robots included.
    const MultiRobotProblem problem =
        test::mushrArena({{1.0, 1.0, M_PI / 2}, {3.0, 1.0, M_PI / 2}}, {{3.0, 5.0, M_PI / 2}, {1.0, 5.0, M_PI / 2}});
    MultiRobotSetup setup(problem);
    setup.setPlanner(std::make_shared<og::RRTConnect>(setup.getSpaceInformation()));
    ompl::RNG::setSeed(7);
    ASSERT_EQ(setup.solve(20.0), ob::PlannerStatus::EXACT_SOLUTION);
    const og::PathGeometric &path = setup.getSolutionPath();
    EXPECT_TRUE(path.check());
    EXPECT_TRUE(denselyValid(problem, setup, path));
    EXPECT_TRUE(setup.getGoal()->isSatisfied(path.getState(path.getStateCount() - 1)));
}
