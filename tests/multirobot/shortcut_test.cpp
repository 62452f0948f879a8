// MultiRobotShortcutter: hand-made plans with an obvious detour get shorter, a shortcut through another car
// is refused, and real CL-CBS / prioritized plans stay valid with no car arriving later.
#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "MultiRobotTestProblems.h"
#include "ompl_pushr/multirobot/CLCBS.h"
#include "ompl_pushr/multirobot/CLCBSSearch.h"
#include "ompl_pushr/multirobot/MultiRobotGoal.h"
#include "ompl_pushr/multirobot/MultiRobotSetup.h"
#include "ompl_pushr/multirobot/MultiRobotShortcutter.h"
#include "ompl_pushr/multirobot/PrioritizedSearch.h"
#include "ompl_pushr/plan/PlanValidator.h"

using namespace ompl_pushr;

namespace
{
    /** The original CL-CBS car (turning radius 3 m, 2.118 m and 1 s per step, 2 m ahead, 1 m behind,
        1 m either side) in an empty 60 x 30 m map. */
    MultiRobotProblem openMap(bool allowReverse)
    {
        MultiRobotProblem problem;
        problem.environment.bounds = {0.0, 0.0, 60.0, 30.0};
        problem.environment.boundsPolicy = BoundsPolicy::ReferencePointOnly;
        RobotModel car;
        car.wheelbase = 2.0;
        car.maxSteering = std::atan(2.0 / 3.0);
        car.allowReverse = allowReverse;
        car.footprint = {2.0, 1.0, 1.0};
        problem.robots = {car};
        problem.stepDuration = 1.0;
        problem.speed = 3.0 * 0.706;
        return problem;
    }

    /** A trajectory on the searches' grid driving \e turns from \e start: +1 a left arc step, -1 a right
        one, 0 a straight step, 2 a wait. */
    Trajectory drive(const MultiRobotProblem &problem, const Pose2 &start, const std::vector<int> &turns)
    {
        const double radius = problem.robots.front().minTurningRadius();
        const double step = problem.stepLength();
        Trajectory trajectory;
        Pose2 pose = start;
        for (std::size_t k = 0; k <= turns.size(); ++k)
        {
            TrajectoryPoint point;
            point.time = static_cast<double>(k) * problem.stepDuration;
            point.pose = pose;
            const bool moves = k < turns.size() && turns[k] != 2;
            point.direction = moves ? Direction::Forward : Direction::Stopped;
            point.phase = Phase::Wait;
            trajectory.push_back(point);
            if (moves)
                pose = poseAlongArc(pose, {turns[k] / radius, step}, 1.0);
        }
        return trajectory;
    }

    /** Every trajectory padded with waits to the longest one. */
    void pad(std::vector<Trajectory> &plan)
    {
        std::size_t longest = 0;
        for (const Trajectory &trajectory : plan)
            longest = std::max(longest, trajectory.size());
        for (Trajectory &trajectory : plan)
            while (trajectory.size() < longest)
            {
                TrajectoryPoint point = trajectory.back();
                point.time += 1.0;
                point.direction = Direction::Stopped;
                trajectory.push_back(point);
            }
    }

    /** The step from which a trajectory stands still to its end. */
    std::size_t arrivalStep(const Trajectory &trajectory)
    {
        std::size_t k = trajectory.size() - 1;
        while (k > 0 && distanceXY(trajectory[k - 1].pose, trajectory.back().pose) < 1e-9 &&
               std::abs(angleDifference(trajectory[k - 1].pose.yaw, trajectory.back().pose.yaw)) < 1e-9)
            --k;
        return k;
    }

    /** Two straight steps, a detour to the left and back to the same line (heading 0 at every end),
        two straight steps: 12 steps for 20.3 m of progress. */
    const std::vector<int> kDetour{0, 0, 1, 1, -1, -1, -1, -1, 1, 1, 0, 0};

    MultiRobotSolution solutionOf(const MultiRobotProblem &problem, std::vector<Trajectory> plan)
    {
        pad(plan);
        MultiRobotSolution solution;
        solution.status = PlanningStatus::Solved;
        for (const Trajectory &trajectory : plan)
        {
            const double arrival = trajectory[arrivalStep(trajectory)].time;
            solution.makespan = std::max(solution.makespan, arrival);
            solution.flowtime += arrival;
        }
        solution.trajectories = std::move(plan);
        (void)problem;
        return solution;
    }

    /** One car with the detour: the problem (its goal where the detour ends) and the plan. */
    MultiRobotSolution detourPlan(MultiRobotProblem &problem)
    {
        const Pose2 start{5.0, 10.0, 0.0};
        const Trajectory detour = drive(problem, start, kDetour);
        problem.starts = {start};
        problem.goals = {detour.back().pose};
        return solutionOf(problem, {detour});
    }
}  // namespace

class DetourShortcut : public ::testing::TestWithParam<bool>
{
};

TEST_P(DetourShortcut, TheDetourBecomesTheStraightLineAndThePlanStaysValid)
{
    MultiRobotProblem problem = openMap(GetParam());
    const MultiRobotSolution input = detourPlan(problem);
    ASSERT_TRUE(validatePlan(problem, input.trajectories).valid);
    ASSERT_DOUBLE_EQ(input.flowtime, 12.0);

    MultiRobotShortcutter shortcutter(problem);
    const MultiRobotSolution output = shortcutter.shortcut(input, 10.0);
    ASSERT_TRUE(output.solved());
    // Start and goal lie on one line with the same heading: the steering curve is the straight between them,
    // ceil(chord / step) steps.
    const double chord = distanceXY(problem.starts[0], problem.goals[0]);
    const double expected = std::ceil(chord / problem.stepLength());
    EXPECT_NEAR(chord, 20.32, 0.01);
    EXPECT_EQ(expected, 10.0);
    EXPECT_DOUBLE_EQ(output.flowtime, expected);
    EXPECT_DOUBLE_EQ(output.makespan, expected);
    EXPECT_EQ(arrivalStep(output.trajectories[0]), 10u);
    for (const TrajectoryPoint &point : output.trajectories[0])
        EXPECT_NEAR(point.pose.y, 10.0, 1e-9);  // the detour went up to y = 15
    EXPECT_EQ(shortcutter.getStatistics().accepted, 1u);
    EXPECT_EQ(shortcutter.getStatistics().stepsSaved, 2u);
    EXPECT_DOUBLE_EQ(shortcutter.getStatistics().flowtimeBefore, 12.0);
    EXPECT_DOUBLE_EQ(shortcutter.getStatistics().flowtimeAfter, 10.0);
    EXPECT_FALSE(shortcutter.getStatistics().reverted);
    const PlanValidationReport report = validatePlan(problem, output.trajectories);
    EXPECT_TRUE(report.valid) << test::describe(report);
    EXPECT_EQ(output.trajectories[0].back().pose.x, problem.goals[0].x);
}

INSTANTIATE_TEST_SUITE_P(ReedsSheppAndDubins, DetourShortcut, ::testing::Bool());

TEST(MultiRobotShortcutter, AShortcutThroughAParkedCarIsRefused)
{
    // Car 1 stands on the line in the middle of car 0's detour, which passes above it.
    MultiRobotProblem problem = openMap(true);
    MultiRobotSolution input = detourPlan(problem);
    const Trajectory &detour = input.trajectories[0];
    const Pose2 top = detour[6].pose;  // the middle of the detour: heading 0 at its highest
    ASSERT_NEAR(top.yaw, 0.0, 1e-9);
    ASSERT_GT(top.y, 15.0);
    const Pose2 parked{top.x - 0.5, 10.0, 0.0};
    problem.robots.push_back(problem.robots[0]);
    problem.starts.push_back(parked);
    problem.goals.push_back(parked);
    TrajectoryPoint still;
    still.pose = parked;
    input = solutionOf(problem, {detour, {still}});
    ASSERT_TRUE(validatePlan(problem, input.trajectories).valid);

    MultiRobotShortcutter shortcutter(problem);
    const MultiRobotSolution output = shortcutter.shortcut(input, 10.0);
    const PlanValidationReport report = validatePlan(problem, output.trajectories);
    EXPECT_TRUE(report.valid) << test::describe(report);
    // The straight line (10 steps) would drive through car 1: refused, the detour over it kept.
    EXPECT_GT(shortcutter.getStatistics().attempts, 0u);
    EXPECT_GT(output.flowtime, 10.0);
    EXPECT_LE(output.flowtime, input.flowtime);
    EXPECT_EQ(output.flowtime, input.flowtime - static_cast<double>(shortcutter.getStatistics().stepsSaved));
    const Trajectory &kept = output.trajectories[0];
    EXPECT_TRUE(std::any_of(kept.begin(), kept.end(),
                            [&](const TrajectoryPoint &point) { return distanceXY(point.pose, top) < 1e-9; }))
        << "the top of the detour is gone";
    // Where car 0's axle could bring its body (2 m ahead, 1 m behind) over car 1's x extent, it stays high.
    for (const TrajectoryPoint &point : kept)
        if (point.pose.x > parked.x - 1.0 - 2.0 && point.pose.x < parked.x + 2.0 + 1.0)
            EXPECT_GT(point.pose.y, 12.0) << "car 0 comes down onto car 1 at x " << point.pose.x;
    // Car 1 is untouched.
    for (const TrajectoryPoint &point : output.trajectories[1])
        EXPECT_EQ(distanceXY(point.pose, parked), 0.0);
}

TEST(MultiRobotShortcutter, RemovesAWaitOnlyWhenTheOtherCarIsGone)
{
    // Car 0 waits three steps before driving straight; with car 1 crossing its line during those steps the
    // waits are needed (kept), with car 1 elsewhere they go.
    for (const bool crossing : {true, false})
    {
        MultiRobotProblem problem = openMap(true);
        problem.robots.push_back(problem.robots[0]);
        const Trajectory waiting = drive(problem, {5.0, 10.0, 0.0}, {2, 2, 2, 0, 0, 0, 0, 0, 0});
        // Car 1 drives up across car 0's line at x = 13 during steps 0..5.
        const Pose2 start1 = crossing ? Pose2{13.0, 3.0, M_PI / 2} : Pose2{40.0, 3.0, M_PI / 2};
        const Trajectory across = drive(problem, start1, {0, 0, 0, 0, 0, 0, 0});
        problem.starts = {waiting.front().pose, across.front().pose};
        problem.goals = {waiting.back().pose, across.back().pose};
        const MultiRobotSolution input = solutionOf(problem, {waiting, across});
        ASSERT_TRUE(validatePlan(problem, input.trajectories).valid) << crossing;

        MultiRobotShortcutter shortcutter(problem);
        const MultiRobotSolution output = shortcutter.shortcut(input, 10.0);
        const PlanValidationReport report = validatePlan(problem, output.trajectories);
        EXPECT_TRUE(report.valid) << test::describe(report);
        const std::size_t arrival = arrivalStep(output.trajectories[0]);
        if (crossing)
        {
            // Leaving at once would meet car 1 at x = 13: some waits stay.
            EXPECT_GT(arrival, 6u);
            EXPECT_LE(arrival, 9u);
        }
        else
            EXPECT_EQ(arrival, 6u);                          // 6 straight steps, no wait
        EXPECT_EQ(arrivalStep(output.trajectories[1]), 7u);  // never later, and never touched
    }
}

TEST(MultiRobotShortcutter, ClcbsPlansGetNoWorseStayValidAndAreReproducible)
{
    const MultiRobotProblem problem =
        test::clcbsBenchmark("map50by50/agents20/empty/map_50by50_obst0_agents20_ex0.yaml");
    CLCBSParameters parameters = CLCBSParameters::originalBenchmark();
    const MultiRobotSolution input = CLCBSSearch(problem, parameters).solve(60.0);
    ASSERT_TRUE(input.solved()) << input.message;
    ASSERT_TRUE(validatePlan(problem, input.trajectories).valid);

    MultiRobotShortcutter shortcutter(problem, parameters);
    const MultiRobotSolution output = shortcutter.shortcut(input, 60.0);
    const ShortcutStatistics statistics = shortcutter.getStatistics();
    const PlanValidationReport report = validatePlan(problem, output.trajectories);
    EXPECT_TRUE(report.valid) << test::describe(report);
    EXPECT_FALSE(statistics.reverted);
    EXPECT_TRUE(statistics.skipped.empty()) << statistics.skipped;
    // Measured: 13 steps saved by 9 shortcuts (flowtime 264 -> 251 s), the search cost not raised.
    EXPECT_GE(statistics.accepted, 5u);
    EXPECT_LE(output.cost, input.cost + 1e-6);
    EXPECT_LE(output.flowtime, input.flowtime - 5.0);
    EXPECT_LE(output.makespan, input.makespan);
    EXPECT_DOUBLE_EQ(input.flowtime - output.flowtime, static_cast<double>(statistics.stepsSaved));
    for (std::size_t i = 0; i < problem.robotCount(); ++i)
        EXPECT_LE(arrivalStep(output.trajectories[i]), arrivalStep(input.trajectories[i])) << "robot " << i;

    // Letting the cost rise buys more time here (measured: 17 steps, flowtime 247 s, makespan 17 -> 16 s).
    MultiRobotShortcutter anyCost(problem, parameters);
    anyCost.setKeepCost(false);
    const MultiRobotSolution faster = anyCost.shortcut(input, 60.0);
    EXPECT_TRUE(validatePlan(problem, faster.trajectories).valid);
    EXPECT_LT(faster.flowtime, output.flowtime);
    EXPECT_LE(faster.makespan, input.makespan);

    MultiRobotShortcutter again(problem, parameters);
    const MultiRobotSolution repeat = again.shortcut(input, 60.0);
    ASSERT_EQ(repeat.trajectories.size(), output.trajectories.size());
    for (std::size_t i = 0; i < output.trajectories.size(); ++i)
    {
        ASSERT_EQ(repeat.trajectories[i].size(), output.trajectories[i].size());
        for (std::size_t k = 0; k < output.trajectories[i].size(); ++k)
            EXPECT_EQ(distanceXY(repeat.trajectories[i][k].pose, output.trajectories[i][k].pose), 0.0);
    }
}

TEST(MultiRobotShortcutter, PrioritizedPlansStayValidAndNoCarArrivesLater)
{
    const MultiRobotProblem problem =
        test::clcbsBenchmark("map50by50/agents10/obstacle/map_50by50_obst25_agents10_ex0.yaml");
    const CLCBSParameters parameters = CLCBSParameters::originalBenchmark();
    const MultiRobotSolution input = PrioritizedSearch(problem, parameters).solve(60.0);
    ASSERT_TRUE(input.solved()) << input.message;
    MultiRobotShortcutter shortcutter(problem, parameters);
    const MultiRobotSolution output = shortcutter.shortcut(input, 60.0);
    const PlanValidationReport report = validatePlan(problem, output.trajectories);
    EXPECT_TRUE(report.valid) << test::describe(report);
    EXPECT_LE(output.makespan, input.makespan);
    EXPECT_LT(output.flowtime, input.flowtime);
    for (std::size_t i = 0; i < problem.robotCount(); ++i)
        EXPECT_LE(arrivalStep(output.trajectories[i]), arrivalStep(input.trajectories[i])) << "robot " << i;
}

TEST(MultiRobotShortcutter, StopsAtTheAttemptLimitAndSkipsPlansOffTheGrid)
{
    MultiRobotProblem problem = openMap(true);
    const MultiRobotSolution input = detourPlan(problem);
    MultiRobotShortcutter shortcutter(problem);
    shortcutter.setMaxAttempts(1);
    shortcutter.shortcut(input, 10.0);
    EXPECT_EQ(shortcutter.getStatistics().attempts, 1u);

    MultiRobotSolution offGrid = input;
    offGrid.trajectories[0][3].time += 0.5;
    const MultiRobotSolution output = MultiRobotShortcutter(problem).shortcut(offGrid, 10.0);
    EXPECT_DOUBLE_EQ(output.flowtime, input.flowtime);
    MultiRobotShortcutter skipping(problem);
    skipping.shortcut(offGrid, 10.0);
    EXPECT_FALSE(skipping.getStatistics().skipped.empty());
    EXPECT_EQ(skipping.getStatistics().attempts, 0u);
}

TEST(MultiRobotShortcutter, TheOmplPlannersShortcutParameter)
{
    const MultiRobotProblem problem =
        test::clcbsBenchmark("map50by50/agents10/empty/map_50by50_obst0_agents10_ex0.yaml");
    double flowtime[2];
    for (const bool shortcut : {false, true})
    {
        MultiRobotSetup setup(problem);
        auto planner = std::make_shared<CLCBS>(setup.getSpaceInformation());
        planner->setParameters(CLCBSParameters::originalBenchmark());
        ASSERT_TRUE(planner->params().setParam("shortcut", shortcut ? "1" : "0"));
        EXPECT_EQ(planner->getShortcut(), shortcut);
        setup.setPlanner(planner);
        ASSERT_EQ(setup.solve(60.0), ompl::base::PlannerStatus::EXACT_SOLUTION);
        const MultiRobotSolution &solution = planner->getSolution();
        EXPECT_TRUE(validatePlan(problem, solution.trajectories).valid);
        flowtime[shortcut ? 1 : 0] = solution.flowtime;
    }
    EXPECT_LT(flowtime[1], flowtime[0]);
}
