#include <chrono>
#include <cmath>
#include <map>
#include <optional>
#include <queue>
#include <tuple>

#include <gtest/gtest.h>
#include <ompl/util/Console.h>

#include "MultiRobotTestProblems.h"
#include "ompl_pushr/multirobot/CLCBSSearch.h"
#include "ompl_pushr/multirobot/PrioritizedSearch.h"
#include "support/DubinsAbortPairs.h"

using namespace ompl_pushr;

namespace
{
    class CLCBSSearchTest : public ::testing::Test
    {
    protected:
        void SetUp() override { ompl::msg::setLogLevel(ompl::msg::LOG_WARN); }
    };

    /* ---------------------------------------------------------------------------------------------
       Single-robot optimality against an exhaustive search over the same primitives, written here
       from scratch: poses by the circle-centre construction, collisions by dense sampling. */

    struct Primitive
    {
        int turn;  // +1 left, 0 straight, -1 right
        int gear;  // +1 forward, -1 reverse
    };

    Pose2 drive(const Pose2 &from, const Primitive &primitive, double radius, double length)
    {
        if (primitive.turn == 0)
            return {from.x + primitive.gear * length * std::cos(from.yaw),
                    from.y + primitive.gear * length * std::sin(from.yaw), from.yaw};
        // Rotation about the turning centre, which sits `radius` to the side of the turn.
        const double signedRadius = radius / primitive.turn;
        const double yaw = from.yaw + primitive.turn * primitive.gear * length / radius;
        return {from.x + signedRadius * (std::sin(yaw) - std::sin(from.yaw)),
                from.y - signedRadius * (std::cos(yaw) - std::cos(from.yaw)), normalizeAngle(yaw)};
    }

    std::vector<Primitive> primitivesOf(const RobotModel &robot)
    {
        std::vector<Primitive> primitives{{0, 1}, {1, 1}, {-1, 1}};
        if (robot.allowReverse)
            primitives.insert(primitives.end(), {{0, -1}, {1, -1}, {-1, -1}});
        return primitives;
    }

    bool primitiveCollides(const MultiRobotProblem &problem, const Pose2 &from, const Primitive &primitive)
    {
        const RobotModel &robot = problem.robots[0];
        const double radius = robot.minTurningRadius();
        const double step = problem.stepLength();
        constexpr int kSamples = 50;
        for (int k = 1; k <= kSamples; ++k)
        {
            const Pose2 pose = drive(from, primitive, radius, step * k / kSamples);
            if (footprintCollides(robot.footprint, pose, problem.environment))
                return true;
        }
        return false;
    }

    /** Cheapest cost of a primitive sequence from the start to the goal (CL-CBS's costs with the
        hard-turning and direction-change penalties at 1, so the cost of a step does not depend on the
        one before): A* with the straight-line distance, a consistent lower bound since every step
        costs at least the distance it drives. */
    double cheapestPrimitiveSequence(const MultiRobotProblem &problem, const CLCBSParameters &parameters)
    {
        const RobotModel &robot = problem.robots[0];
        const double step = problem.stepLength();
        const auto key = [](const Pose2 &pose)
        {
            return std::make_tuple(std::llround(pose.x * 1e6), std::llround(pose.y * 1e6),
                                   std::llround(normalizeAngle(pose.yaw) * 1e6));
        };
        const Pose2 &goal = problem.goals[0];
        struct Entry
        {
            double f, cost;
            Pose2 pose;
        };
        auto later = [](const Entry &a, const Entry &b) { return a.f > b.f; };
        std::priority_queue<Entry, std::vector<Entry>, decltype(later)> open(later);
        std::map<std::tuple<long long, long long, long long>, double> best;
        open.push({distanceXY(problem.starts[0], goal), 0.0, problem.starts[0]});
        best[key(problem.starts[0])] = 0.0;
        while (!open.empty())
        {
            const Entry entry = open.top();
            open.pop();
            const double cost = entry.cost;
            const Pose2 pose = entry.pose;
            if (cost > best[key(pose)])
                continue;
            if (distanceXY(pose, goal) <= 1e-6 && std::abs(angleDifference(pose.yaw, goal.yaw)) <= 1e-6)
                return cost;
            for (const Primitive &primitive : primitivesOf(robot))
            {
                if (primitiveCollides(problem, pose, primitive))
                    continue;
                const Pose2 next = drive(pose, primitive, robot.minTurningRadius(), step);
                const double nextCost = cost + step * (primitive.turn != 0 ? parameters.penaltyTurning : 1.0) *
                                                   (primitive.gear < 0 ? parameters.penaltyReversing : 1.0);
                auto [slot, inserted] = best.try_emplace(key(next), nextCost);
                if (inserted || nextCost < slot->second - 1e-12)
                {
                    slot->second = nextCost;
                    open.push({nextCost + distanceXY(next, goal), nextCost, next});
                }
            }
        }
        return INFINITY;
    }

    /** A 6 x 6 m world of one small car with radius 1 m and 0.5 m steps (0.5 rad per arc step), the
        goal reached from the start by \e sequence. */
    MultiRobotProblem tinyProblem(bool allowReverse, const std::vector<Primitive> &sequence,
                                  std::vector<Circle> obstacles = {})
    {
        MultiRobotProblem problem;
        problem.environment.bounds = {0.0, 0.0, 6.0, 6.0};
        problem.environment.boundsMargin = 0.0;
        problem.environment.circleObstacles = std::move(obstacles);
        RobotModel robot;
        robot.wheelbase = 1.0;
        robot.maxSteering = M_PI / 4.0;  // radius 1 m
        robot.allowReverse = allowReverse;
        robot.footprint = {0.3, 0.1, 0.15};
        problem.robots = {robot};
        problem.speed = 0.5;
        problem.stepDuration = 1.0;
        problem.goalPositionTolerance = 1e-6;
        problem.goalYawTolerance = 1e-6;
        const Pose2 start{1.5, 3.0, 0.0};
        Pose2 goal = start;
        for (const Primitive &primitive : sequence)
            goal = drive(goal, primitive, robot.minTurningRadius(), problem.stepLength());
        problem.starts = {start};
        problem.goals = {goal};
        return problem;
    }

    /** Exact search settings: weight 1, no analytic shot, closed-set cells far below the lattice
        spacing, Reeds-Shepp / Dubins term everywhere, near-exact sweeps. */
    CLCBSParameters exactParameters()
    {
        CLCBSParameters parameters;
        parameters.heuristicWeight = 1.0;
        parameters.penaltyTurning = 1.5;
        parameters.penaltyReversing = 2.0;
        parameters.penaltyHardTurning = 1.0;
        parameters.penaltyDirectionChange = 1.0;
        parameters.analyticExpansionFactor = 0.0;
        parameters.closedSetXYResolution = 1e-5;
        parameters.closedSetYawResolution = 1e-5;
        parameters.steeringHeuristicRange = INFINITY;
        parameters.sweepTolerance = 1e-4;
        return parameters;
    }

    void expectOptimal(const MultiRobotProblem &problem)
    {
        const CLCBSParameters parameters = exactParameters();
        const double optimum = cheapestPrimitiveSequence(problem, parameters);
        ASSERT_TRUE(std::isfinite(optimum));
        MultiRobotSolution solution = CLCBSSearch(problem, parameters).solve(30.0);
        ASSERT_EQ(solution.status, PlanningStatus::Solved) << solution.message;
        EXPECT_NEAR(solution.cost, optimum, 1e-9);
        const PlanValidationReport report = validatePlan(problem, solution.trajectories);
        EXPECT_TRUE(report.valid) << test::describe(report);
    }
}  // namespace

TEST_F(CLCBSSearchTest, SingleRobotMatchesExhaustiveSearchInFreeSpace)
{
    expectOptimal(tinyProblem(true, {{1, 1}, {1, 1}, {1, 1}, {0, 1}, {0, 1}}));
}

TEST_F(CLCBSSearchTest, SingleRobotMatchesExhaustiveSearchAroundAnObstacle)
{
    // Straight ahead, but a disc sits on the straight line.
    expectOptimal(tinyProblem(true, {{0, 1}, {0, 1}, {0, 1}, {0, 1}, {0, 1}}, {{2.75, 3.0, 0.25}}));
}

TEST_F(CLCBSSearchTest, SingleRobotMatchesExhaustiveSearchBackingUp)
{
    // A step back and a turn: cheaper in reverse (x2) than looping round forwards.
    expectOptimal(tinyProblem(true, {{0, -1}, {1, -1}}));
}

TEST_F(CLCBSSearchTest, ForwardOnlyRobotMatchesExhaustiveSearch)
{
    expectOptimal(tinyProblem(false, {{1, 1}, {1, 1}, {1, 1}, {0, 1}, {-1, 1}}));
}

// Pose pairs on which OMPL 1.5.2's Dubins solver aborts the process (an assertion after it snaps an arc of
// almost 2 pi to 0; tests/state_spaces/DubinsCurveTest.cpp): a forward-only car whose heuristic and
// analytic shot meet such a pair at the start must plan the nearly straight path, not abort.
TEST_F(CLCBSSearchTest, ForwardOnlyShotOnANearlyStraightPairDoesNotAbort)
{
    const auto &pairs = ompl_pushr::test::dubinsAbortPairs();
    for (const auto &pair : pairs)
    {
        MultiRobotProblem problem = tinyProblem(false, {});
        problem.environment.bounds = {std::min(pair[0].x, pair[1].x) - 5.0, std::min(pair[0].y, pair[1].y) - 5.0,
                                      std::max(pair[0].x, pair[1].x) + 5.0, std::max(pair[0].y, pair[1].y) + 5.0};
        problem.starts = {pair[0]};
        problem.goals = {pair[1]};
        const double gap = std::hypot(pair[1].x - pair[0].x, pair[1].y - pair[0].y);
        CLCBSParameters parameters;
        // The steering term everywhere and the shot from the start itself.
        parameters.steeringHeuristicRange = INFINITY;
        parameters.analyticExpansionFactor = 2.0 * gap / problem.robots[0].footprint.length();
        const MultiRobotSolution solution = CLCBSSearch(problem, parameters).solve(30.0);
        ASSERT_EQ(solution.status, PlanningStatus::Solved) << solution.message;
        EXPECT_TRUE(validatePlan(problem, solution.trajectories).valid);
        // The shot is the nearly straight Dubins curve: barely longer than the gap.
        EXPECT_NEAR(solution.cost, gap, 1e-3 * gap);
        const Pose2 &end = solution.trajectories[0].back().pose;
        EXPECT_NEAR(end.x, pair[1].x, 1e-6);
        EXPECT_NEAR(end.y, pair[1].y, 1e-6);
    }
}

TEST_F(CLCBSSearchTest, HeadOnSwapOfTwoCarsIsSolvedAndValid)
{
    MultiRobotProblem problem =
        test::mushrArena({{1.0, 3.0, 0.0}, {3.0, 3.0, -M_PI}}, {{3.0, 3.0, 0.0}, {1.0, 3.0, -M_PI}});
    MultiRobotSolution solution = CLCBSSearch(problem).solve(30.0);
    ASSERT_EQ(solution.status, PlanningStatus::Solved) << solution.message;
    EXPECT_GE(solution.conflicts, 1u);  // the straight paths collide head-on
    const PlanValidationReport report = validatePlan(problem, solution.trajectories);
    EXPECT_TRUE(report.valid) << test::describe(report);
    EXPECT_EQ(test::overlapsAtInstants(problem, solution.trajectories), 0u);
    // One point per step, common clock, everyone parked at the end.
    ASSERT_EQ(solution.trajectories.size(), 2u);
    EXPECT_EQ(solution.trajectories[0].size(), solution.trajectories[1].size());
    EXPECT_NEAR(solution.trajectories[0].back().time, solution.makespan, 1e-9);
    EXPECT_EQ(solution.trajectories[1].back().direction, Direction::Stopped);
}

TEST_F(CLCBSSearchTest, CrossingsOfThreeAndFourCarsAreSolvedAndValid)
{
    for (const int robots : {3, 4})
    {
        MultiRobotProblem problem = test::crossing(robots, 1.5);
        MultiRobotSolution solution = CLCBSSearch(problem).solve(60.0);
        ASSERT_EQ(solution.status, PlanningStatus::Solved) << robots << " robots: " << solution.message;
        const PlanValidationReport report = validatePlan(problem, solution.trajectories);
        EXPECT_TRUE(report.valid) << robots << " robots: " << test::describe(report);
        EXPECT_EQ(test::overlapsAtInstants(problem, solution.trajectories), 0u);
        EXPECT_GT(solution.flowtime, 0.0);
        EXPECT_LE(solution.makespan * robots, solution.flowtime * robots);
    }
}

TEST_F(CLCBSSearchTest, InstantOnlyConflictsStillGiveOverlapFreeInstants)
{
    MultiRobotProblem problem = test::crossing(3, 1.5);
    CLCBSParameters parameters;
    parameters.checkBetweenSteps = false;
    MultiRobotSolution solution = CLCBSSearch(problem, parameters).solve(60.0);
    ASSERT_EQ(solution.status, PlanningStatus::Solved) << solution.message;
    EXPECT_EQ(test::overlapsAtInstants(problem, solution.trajectories), 0u);
}

TEST_F(CLCBSSearchTest, MixedTeamKeepsEachRobotsLimits)
{
    // Robot 0 pushes (a tighter steering limit, a longer footprint, no reverse) up the arena while
    // robot 1, which may reverse, comes down the same way.
    MultiRobotProblem problem =
        test::mushrArena({{1.0, 0.8, M_PI / 2}, {1.3, 5.2, -M_PI / 2}}, {{1.3, 5.2, M_PI / 2}, {1.0, 0.8, -M_PI / 2}});
    problem.robots[0].maxSteering = kPaperPushSteeringLimit;
    problem.robots[0].footprint = Footprint::mushrCarrying();
    problem.robots[1].allowReverse = true;
    MultiRobotSolution solution = CLCBSSearch(problem).solve(60.0);
    ASSERT_EQ(solution.status, PlanningStatus::Solved) << solution.message;
    for (const TrajectoryPoint &point : solution.trajectories[0])
        EXPECT_NE(point.direction, Direction::Reverse);
    const PlanValidationReport report = validatePlan(problem, solution.trajectories);
    EXPECT_TRUE(report.valid) << test::describe(report);
}

TEST_F(CLCBSSearchTest, InfeasibleProblemsAreReportedNotSearched)
{
    const auto expectInfeasible = [](const MultiRobotProblem &problem, InfeasibilityReason reason)
    {
        CLCBSSearch search(problem);
        // A generous limit: a search that does not detect the infeasibility would time out instead.
        MultiRobotSolution solution = search.solve(20.0);
        EXPECT_EQ(solution.status, PlanningStatus::Infeasible) << solution.message;
        EXPECT_EQ(search.infeasibilityReason(), reason) << solution.message;
        EXPECT_FALSE(solution.message.empty());
    };
    const MultiRobotProblem base =
        test::mushrArena({{1.0, 1.0, 0.0}, {1.0, 5.0, 0.0}}, {{3.0, 1.0, 0.0}, {3.0, 5.0, 0.0}});

    MultiRobotProblem startInCollision = base;
    startInCollision.environment.circleObstacles.push_back({1.1, 1.0, 0.1});
    expectInfeasible(startInCollision, InfeasibilityReason::InvalidStart);

    MultiRobotProblem overlappingGoals = base;
    overlappingGoals.goals[1] = {3.1, 1.1, 0.2};
    expectInfeasible(overlappingGoals, InfeasibilityReason::InvalidGoal);

    MultiRobotProblem goalOutside = base;
    goalOutside.goals[0] = {5.0, 1.0, 0.0};
    expectInfeasible(goalOutside, InfeasibilityReason::InvalidGoal);

    MultiRobotProblem overlappingStarts = base;
    overlappingStarts.starts[1] = {1.2, 1.1, 0.0};
    expectInfeasible(overlappingStarts, InfeasibilityReason::InvalidStart);

    // A wall of boxes across the arena separates robot 0 from its goal.
    MultiRobotProblem walledOff = base;
    walledOff.environment.boxObstacles.push_back({2.0, 3.0, 0.0, 0.2, 3.5});
    expectInfeasible(walledOff, InfeasibilityReason::Unreachable);
}

// A search that gives up proves nothing: a robot whose search alone stops at its node limit is
// reported as a timeout (unknown), never as infeasible.
TEST_F(CLCBSSearchTest, GivingUpIsNotInfeasible)
{
    const MultiRobotProblem problem = test::crossing(2, 1.5);
    CLCBSParameters parameters;
    parameters.lowLevelNodeLimit = 3;
    CLCBSSearch search(problem, parameters);
    const MultiRobotSolution solution = search.solve(20.0);
    EXPECT_EQ(solution.status, PlanningStatus::Timeout) << solution.message;
    EXPECT_EQ(search.infeasibilityReason(), InfeasibilityReason::None);
    EXPECT_NE(solution.message.find("node limit"), std::string::npos) << solution.message;
    EXPECT_NE(solution.message.find("unknown"), std::string::npos) << solution.message;
}

// The swept checks are exact up to the 0.2 mm the search keeps from obstacles (twice the plan
// validator's contact tolerance): a car that starts 1 mm beside an obstacle and drives past it takes the
// straight path; 0.1 mm of clearance or 1 mm of overlap forces a detour that keeps clear of it.
TEST_F(CLCBSSearchTest, OneMillimetreDecidesBetweenTheStraightPathAndADetour)
{
    for (const double clearance : {1e-3, 1e-4, -1e-3})
    {
        MultiRobotProblem problem = test::mushrArena({{1.0, 3.0, 0.0}}, {{3.0, 3.0, 0.0}});
        const Footprint &car = problem.robots[0].footprint;
        const double radius = 0.05;
        // Beside the car's left side at the start, and one beside its path halfway.
        problem.environment.circleObstacles = {{1.1, 3.0 + car.halfWidth + radius + 1e-3, radius},
                                               {2.0, 3.0 + car.halfWidth + radius + clearance, radius}};
        const MultiRobotSolution solution = CLCBSSearch(problem).solve(30.0);
        ASSERT_EQ(solution.status, PlanningStatus::Solved) << clearance << ": " << solution.message;
        EXPECT_TRUE(validatePlan(problem, solution.trajectories).valid) << clearance;
        if (clearance > 5e-4)
            EXPECT_NEAR(solution.cost, 2.0, 1e-9);  // ten straight steps of 0.2 m
        else
            EXPECT_GT(solution.cost, 2.0 + 1e-6);
        // Dense sampling of every motion: the footprint never touches either disc.
        double least = INFINITY;
        const Trajectory &trajectory = solution.trajectories[0];
        for (std::size_t k = 0; k + 1 < trajectory.size(); ++k)
        {
            const std::optional<ArcMotion> motion = reconstructArc(trajectory[k].pose, trajectory[k + 1].pose,
                                                                   trajectory[k].direction != Direction::Reverse, 1e-9);
            ASSERT_TRUE(motion.has_value());
            for (int sample = 0; sample <= 200; ++sample)
                for (const Circle &disc : problem.environment.circleObstacles)
                    least = std::min(
                        least, signedDistance(car.at(poseAlongArc(trajectory[k].pose, *motion, sample / 200.0)), disc));
        }
        EXPECT_GT(least, 2e-4 - 1e-9) << clearance;
        EXPECT_LE(least, 1e-3 + 1e-9) << clearance;  // it does pass the start's disc at 1 mm
    }
}

// A start clear of an obstacle but inside the search's 0.2 mm margin cannot be planned from, and is not
// proven infeasible either: the answer is "not planned" (a timeout status) naming the obstacle.
TEST_F(CLCBSSearchTest, StartInsideTheClearanceMarginIsNotPlannedNorInfeasible)
{
    MultiRobotProblem problem = test::mushrArena({{1.0, 3.0, 0.0}}, {{3.0, 3.0, 0.0}});
    const double radius = 0.05;
    problem.environment.circleObstacles = {{1.1, 3.0 + problem.robots[0].footprint.halfWidth + radius + 1e-4, radius}};
    CLCBSSearch search(problem);
    const MultiRobotSolution solution = search.solve(30.0);
    EXPECT_EQ(solution.status, PlanningStatus::Timeout) << solution.message;
    EXPECT_EQ(search.infeasibilityReason(), InfeasibilityReason::None);
    EXPECT_NE(solution.message.find("robot 0: start"), std::string::npos) << solution.message;
    EXPECT_NE(solution.message.find("within 0.2 mm of an obstacle"), std::string::npos) << solution.message;
    EXPECT_NE(solution.message.find("obstacle 0, the disc at (1.100, "), std::string::npos) << solution.message;
}

TEST_F(CLCBSSearchTest, TimeLimitIsHonoured)
{
    const MultiRobotProblem problem = test::congestedCrossing();
    for (const double limit : {0.5, 1.5})
    {
        const auto begin = std::chrono::steady_clock::now();
        MultiRobotSolution solution = CLCBSSearch(problem).solve(limit);
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
        EXPECT_EQ(solution.status, PlanningStatus::Timeout) << solution.message;
        EXPECT_LE(elapsed, 1.1 * limit + 0.1);
    }
}

TEST_F(CLCBSSearchTest, SameInputGivesTheSamePlan)
{
    MultiRobotProblem problem = test::crossing(4, 1.5);
    MultiRobotSolution first = CLCBSSearch(problem).solve(60.0);
    MultiRobotSolution second = CLCBSSearch(problem).solve(60.0);
    ASSERT_EQ(first.status, PlanningStatus::Solved) << first.message;
    ASSERT_EQ(second.status, PlanningStatus::Solved);
    EXPECT_EQ(first.cost, second.cost);
    EXPECT_EQ(first.highLevelExpansions, second.highLevelExpansions);
    EXPECT_EQ(first.lowLevelExpansions, second.lowLevelExpansions);
    ASSERT_EQ(first.trajectories.size(), second.trajectories.size());
    for (std::size_t i = 0; i < first.trajectories.size(); ++i)
    {
        ASSERT_EQ(first.trajectories[i].size(), second.trajectories[i].size());
        for (std::size_t k = 0; k < first.trajectories[i].size(); ++k)
        {
            EXPECT_EQ(first.trajectories[i][k].pose.x, second.trajectories[i][k].pose.x);
            EXPECT_EQ(first.trajectories[i][k].pose.y, second.trajectories[i][k].pose.y);
            EXPECT_EQ(first.trajectories[i][k].pose.yaw, second.trajectories[i][k].pose.yaw);
        }
    }
}

TEST_F(CLCBSSearchTest, BatchModeKeepsLaterBatchesClearOfParkedRobots)
{
    // The original's batch mode left 34 of 137 benchmark plans with car-car overlaps between batches.
    for (const char *instance : {"map50by50/agents20/empty/map_50by50_obst0_agents20_ex0.yaml",
                                 "map100by100/agents30/obstacle/map_100by100_obst50_agents30_ex3.yaml"})
    {
        const MultiRobotProblem problem = test::clcbsBenchmark(instance);
        CLCBSParameters parameters = CLCBSParameters::originalBenchmark();
        parameters.batchSize = 5;
        MultiRobotSolution solution = CLCBSSearch(problem, parameters).solve(60.0);
        ASSERT_EQ(solution.status, PlanningStatus::Solved) << instance << ": " << solution.message;
        const PlanValidationReport report = validatePlan(problem, solution.trajectories);
        EXPECT_TRUE(report.valid) << instance << ": " << test::describe(report);
        EXPECT_EQ(test::overlapsAtInstants(problem, solution.trajectories), 0u);
    }
}

TEST_F(CLCBSSearchTest, BatchModePlansARobotStartingOnAGoalFirst)
{
    // Robot 1 starts where robot 0 parks: in batches of one, robot 1 has to go first.
    MultiRobotProblem problem =
        test::mushrArena({{1.0, 2.0, M_PI / 2}, {3.0, 4.0, 0.0}}, {{3.0, 4.0, 0.0}, {1.0, 2.0, M_PI / 2}});
    problem.starts[1] = {3.0, 4.05, -M_PI / 2};
    problem.goals[1] = {2.5, 1.0, -M_PI / 2};
    CLCBSParameters parameters;
    parameters.batchSize = 1;
    MultiRobotSolution solution = CLCBSSearch(problem, parameters).solve(60.0);
    ASSERT_EQ(solution.status, PlanningStatus::Solved) << solution.message;
    const PlanValidationReport report = validatePlan(problem, solution.trajectories);
    EXPECT_TRUE(report.valid) << test::describe(report);
}

TEST_F(CLCBSSearchTest, PrioritizedSearchSolvesACrossing)
{
    MultiRobotProblem problem = test::crossing(3, 1.5);
    PrioritizedSearch search(problem);
    MultiRobotSolution solution = search.solve(60.0);
    ASSERT_EQ(solution.status, PlanningStatus::Solved) << solution.message;
    EXPECT_EQ(solution.highLevelExpansions, 0u);  // no conflict resolution at all
    const PlanValidationReport report = validatePlan(problem, solution.trajectories);
    EXPECT_TRUE(report.valid) << test::describe(report);
}

TEST_F(CLCBSSearchTest, MalformedProblemsThrow)
{
    EXPECT_THROW(CLCBSSearch(MultiRobotProblem{}), ompl::Exception);
    MultiRobotProblem problem = test::crossing(2, 1.5);
    problem.goals.pop_back();
    EXPECT_THROW(CLCBSSearch{problem}, ompl::Exception);
    problem = test::crossing(2, 1.5);
    problem.starts[0].x = NAN;
    EXPECT_THROW(CLCBSSearch{problem}, ompl::Exception);
    CLCBSParameters parameters;
    parameters.penaltyTurning = 0.0;
    EXPECT_THROW(CLCBSSearch(test::crossing(2, 1.5), parameters), ompl::Exception);
}
