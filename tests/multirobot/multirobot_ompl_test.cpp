#include <atomic>
#include <cmath>
#include <memory>

#include <gtest/gtest.h>
#include <ompl/base/PlannerData.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/datastructures/NearestNeighborsSqrtApprox.h>
#include <ompl/tools/config/SelfConfig.h>
#include <ompl/util/Console.h>

#include "MultiRobotTestProblems.h"
#include "ompl_pushr/multirobot/CLCBS.h"
#include "ompl_pushr/multirobot/MultiRobotGoal.h"
#include "ompl_pushr/multirobot/MultiRobotMotionValidator.h"
#include "ompl_pushr/multirobot/MultiRobotSetup.h"
#include "ompl_pushr/multirobot/MultiRobotStateSpace.h"
#include "ompl_pushr/multirobot/MultiRobotValidityChecker.h"
#include "ompl_pushr/multirobot/PlannerRegistry.h"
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
    EXPECT_TRUE(test::denselyValid(problem, setup, path));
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
                             "memory_limit_mb", "shortcut", "robot0_max_steering", "robot1_max_steering"})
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
    EXPECT_TRUE(test::denselyValid(problem, setup, path));
    EXPECT_TRUE(setup.getGoal()->isSatisfied(path.getState(path.getStateCount() - 1)));
}

TEST_F(MultiRobotOmplTest, JointSpaceFlagsComeFromItsRobots)
{
    MultiRobotProblem forward = swap();
    MultiRobotProblem reversible = swap();
    for (RobotModel &robot : reversible.robots)
        robot.allowReverse = true;
    MultiRobotProblem mixed = reversible;
    mixed.robots[1].allowReverse = false;
    for (const auto &[problem, reverses] : {std::pair{forward, false}, {reversible, true}, {mixed, false}})
    {
        MultiRobotSetup setup(problem);
        setup.setup();
        const ob::StateSpacePtr &space = setup.getStateSpace();
        EXPECT_EQ(space->isMetricSpace(), reverses);
        EXPECT_EQ(space->hasSymmetricDistance(), reverses);
        EXPECT_EQ(space->hasSymmetricInterpolate(), reverses);
        EXPECT_NO_THROW(space->sanityChecks());
        // OMPL picks its nearest-neighbour structure from the flags: GNAT never returns on Dubins distances.
        auto planner = std::make_shared<og::RRTConnect>(setup.getSpaceInformation());
        std::unique_ptr<ompl::NearestNeighbors<int>> nn(
            ompl::tools::SelfConfig::getDefaultNearestNeighbors<int>(planner.get()));
        EXPECT_EQ(dynamic_cast<ompl::NearestNeighborsSqrtApprox<int> *>(nn.get()) != nullptr, !reverses);
        EXPECT_TRUE(space->hasDefaultProjection());
        EXPECT_EQ(space->getDefaultProjection()->getDimension(), 2 * problem.robots.size());
    }
}

TEST_F(MultiRobotOmplTest, ReplacedGoalIsAnUnrecognizedGoalType)
{
    MultiRobotSetup setup(swap());
    const auto &space = *setup.getStateSpace()->as<MultiRobotStateSpace>();
    ob::ScopedState<> start(setup.getSpaceInformation()), goal(setup.getSpaceInformation());
    space.setPoses(start.get(), swap().starts);
    space.setPoses(goal.get(), swap().goals);
    setup.setStartAndGoalStates(start, goal);
    for (const char *name : {"CLCBS", "Prioritized"})
    {
        setup.setPlanner(allocatePlanner(name, setup.getSpaceInformation()));
        ob::PlannerStatus status;
        EXPECT_NO_THROW(status = setup.solve(5.0)) << name;
        EXPECT_EQ(status, ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE) << name;
    }
}

namespace
{
    /** A user's checker that adds a rule the environment does not know: nobody may cross x in [1.9, 2.1]. */
    class NoMiddleBand : public MultiRobotValidityChecker
    {
    public:
        using MultiRobotValidityChecker::MultiRobotValidityChecker;
        bool isValid(const ob::State *state) const override
        {
            ++calls;
            const auto &space = *si_->getStateSpace()->as<MultiRobotStateSpace>();
            for (const Pose2 &pose : space.getPoses(state))
                if (pose.x > 1.9 && pose.x < 2.1)
                    return false;
            return MultiRobotValidityChecker::isValid(state);
        }
        mutable std::atomic<unsigned> calls{0};
    };
}  // namespace

TEST_F(MultiRobotOmplTest, UserValidityCheckersAreHonouredOrRefused)
{
    // A plain function checker: CLCBS cannot search with it, and says so at setup().
    MultiRobotSetup lambda(swap());
    lambda.setStateValidityChecker([](const ob::State *) { return true; });
    lambda.setPlanner(std::make_shared<CLCBS>(lambda.getSpaceInformation()));
    try
    {
        lambda.setup();
        ADD_FAILURE() << "setup() accepted a checker CLCBS cannot use";
    }
    catch (const ompl::Exception &error)
    {
        EXPECT_NE(std::string(error.what()).find("MultiRobotValidityChecker"), std::string::npos) << error.what();
    }

    // A derived checker is honoured: the swap crosses the forbidden band, so the plan is rejected, not returned.
    MultiRobotSetup banded(swap());
    auto checker = std::make_shared<NoMiddleBand>(banded.getSpaceInformation(), swap().environment);
    banded.setStateValidityChecker(checker);
    auto planner = std::make_shared<CLCBS>(banded.getSpaceInformation());
    banded.setPlanner(planner);
    EXPECT_EQ(banded.solve(10.0), ob::PlannerStatus::ABORT);
    EXPECT_FALSE(banded.haveSolutionPath());
    EXPECT_GT(checker->calls.load(), 0u);
    ob::PlannerData data(banded.getSpaceInformation());
    planner->getPlannerData(data);
    EXPECT_EQ(data.properties.at("checker rejected BOOLEAN"), "1");
    EXPECT_EQ(data.properties.at("infeasible BOOLEAN"), "0");
    EXPECT_EQ(data.properties.count("makespan REAL"), 0u) << "no metrics without a plan";

    // ... and a plan that keeps its rules is returned.
    MultiRobotProblem clear = swap();
    clear.starts = {{0.8, 2.0, M_PI / 2}, {3.2, 2.0, M_PI / 2}};
    clear.goals = {{0.8, 4.0, M_PI / 2}, {3.2, 4.0, M_PI / 2}};
    MultiRobotSetup kept(clear);
    kept.setStateValidityChecker(std::make_shared<NoMiddleBand>(kept.getSpaceInformation(), clear.environment));
    kept.setPlanner(std::make_shared<CLCBS>(kept.getSpaceInformation()));
    EXPECT_EQ(kept.solve(10.0), ob::PlannerStatus::EXACT_SOLUTION);
}

TEST_F(MultiRobotOmplTest, InfeasibleAndTimeoutAreTellApartInPlannerData)
{
    MultiRobotProblem blockedGoal = swap();
    blockedGoal.environment.circleObstacles.push_back({3.0, 3.0, 0.05});
    MultiRobotSetup infeasible(blockedGoal);
    auto clcbs = std::make_shared<CLCBS>(infeasible.getSpaceInformation());
    infeasible.setPlanner(clcbs);
    EXPECT_EQ(infeasible.solve(10.0), ob::PlannerStatus::INVALID_GOAL);
    ob::PlannerData data(infeasible.getSpaceInformation());
    clcbs->getPlannerData(data);
    EXPECT_EQ(data.properties.at("infeasible BOOLEAN"), "1");
    EXPECT_EQ(data.properties.count("makespan REAL"), 0u);
    EXPECT_FALSE(clcbs->getSpecs().provingSolutionNonExistence);

    MultiRobotSetup crowded(test::congestedCrossing());
    auto busy = std::make_shared<CLCBS>(crowded.getSpaceInformation());
    crowded.setPlanner(busy);
    EXPECT_EQ(crowded.solve(0.3), ob::PlannerStatus::TIMEOUT);
    ob::PlannerData timedOut(crowded.getSpaceInformation());
    busy->getPlannerData(timedOut);
    EXPECT_EQ(timedOut.properties.at("infeasible BOOLEAN"), "0");
    EXPECT_EQ(timedOut.properties.count("flowtime REAL"), 0u);
}

TEST_F(MultiRobotOmplTest, RegistryAllocatesEveryNameItLists)
{
    MultiRobotSetup joint(swap());
    auto single = std::make_shared<ob::SpaceInformation>(std::make_shared<PushReedsSheppStateSpace>());
    ASSERT_GE(plannerNames().size(), 30u);
    for (const PlannerInfo &info : registeredPlanners())
    {
        const ob::PlannerPtr planner = allocatePlanner(info.name, joint.getSpaceInformation());
        ASSERT_TRUE(planner) << info.name;
        EXPECT_EQ(planner->getSpaceInformation(), joint.getSpaceInformation());
        EXPECT_EQ(canonicalPlannerName(info.name), info.name);
        if (info.multiRobot)
            EXPECT_THROW(allocatePlanner(info.name, single), ompl::Exception) << info.name;
        else
            EXPECT_TRUE(allocatePlanner(info.name, single)) << info.name;
    }
    EXPECT_EQ(canonicalPlannerName("geometric::RRTConnect"), "RRTConnect");
    EXPECT_EQ(canonicalPlannerName("geometric_rrtstar"), "RRTstar");
    EXPECT_EQ(canonicalPlannerName("pp"), "Prioritized");
    EXPECT_EQ(canonicalPlannerName("clcbs"), "CLCBS");
    EXPECT_EQ(canonicalPlannerName("NoSuchPlanner"), "");
    try
    {
        allocatePlanner("NoSuchPlanner", single);
        ADD_FAILURE() << "an unknown name was allocated";
    }
    catch (const ompl::Exception &error)
    {
        EXPECT_NE(std::string(error.what()).find("RRTConnect"), std::string::npos) << "lists the known names";
    }
    const ob::PlannerPtr batched = allocatePlanner("CLCBS", joint.getSpaceInformation(), {{"batch_size", "1"}});
    EXPECT_EQ(batched->as<CLCBS>()->getBatchSize(), 1u);
    EXPECT_THROW(allocatePlanner("CLCBS", joint.getSpaceInformation(), {{"no_such_parameter", "1"}}), ompl::Exception);
}
