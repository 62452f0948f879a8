// The priority-based search (PBS) over one group: a door that only one car at a time fits through is
// solved by ordering the two cars, and the plan passes the independent validator; a problem whose
// cars cannot all be ordered fails without claiming anything.
#include <cmath>

#include <gtest/gtest.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/util/Console.h>

#include "MultiRobotTestProblems.h"
#include "detail/PlanningContext.h"
#include "detail/PriorityTreeSearch.h"
#include "ompl_pushr/multirobot/CLCBSSearch.h"

using namespace ompl_pushr;

namespace
{
    /** Two CL-CBS cars (r = 3 m, 2.118 m steps, 3 x 2 m) crossing a wall of touching discs along
        y = 15 through a door 3.6 m wide in opposite directions. */
    MultiRobotProblem doorCrossing()
    {
        MultiRobotProblem problem;
        problem.environment.bounds = {0.0, 0.0, 40.0, 30.0};
        problem.environment.boundsPolicy = BoundsPolicy::ReferencePointOnly;
        for (double x = 0.0; x <= 37.0; x += 1.0)
            problem.environment.circleObstacles.push_back({x <= 17.0 ? x : x + 3.6, 15.0, 0.5});
        RobotModel car;
        car.wheelbase = 2.0;
        car.maxSteering = std::atan(2.0 / 3.0);
        car.allowReverse = true;
        car.footprint = {2.0, 1.0, 1.0};
        problem.robots = {car, car};
        problem.starts = {{12.0, 4.0, M_PI / 2}, {28.0, 24.0, -M_PI / 2}};
        problem.goals = {{28.0, 26.0, M_PI / 2}, {12.0, 6.0, -M_PI / 2}};
        problem.stepDuration = 1.0;
        problem.speed = 3.0 * 0.706;
        return problem;
    }
}  // namespace

TEST(PriorityTreeSearch, OrdersTwoCarsThroughADoor)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const MultiRobotProblem problem = doorCrossing();
    detail::PlanningContext context(problem, CLCBSParameters::originalBenchmark(), "test");
    const detail::MovingObstacles nobody;
    const detail::GroupResult result = detail::searchPriorityTree(context, {0, 1}, context.obstacles(), nobody, 100,
                                                                  ompl::base::timedPlannerTerminationCondition(30.0));
    ASSERT_EQ(result.status, detail::GroupResult::Status::Solved) << result.message;
    // The paths alone collide in the door (the root had a conflict to resolve).
    EXPECT_GE(context.statistics().highLevelExpansions, 1u);
    const MultiRobotSolution solution = context.assemble(result.paths);
    const PlanValidationReport report = validatePlan(problem, solution.trajectories);
    EXPECT_TRUE(report.valid) << test::describe(report);
    EXPECT_EQ(test::overlapsAtInstants(problem, solution.trajectories), 0u);
}

TEST(PriorityTreeSearch, CLCBSHandsAStalledBatchToIt)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const MultiRobotProblem problem = doorCrossing();
    CLCBSParameters parameters = CLCBSParameters::originalBenchmark();
    parameters.priorityAfterExpansions = 1;
    const MultiRobotSolution solution = CLCBSSearch(problem, parameters).solve(30.0);
    ASSERT_EQ(solution.status, PlanningStatus::Solved) << solution.message;
    EXPECT_TRUE(validatePlan(problem, solution.trajectories).valid);
}

TEST(PriorityTreeSearch, BudgetAndTimeLimitStopIt)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const MultiRobotProblem problem = test::congestedCrossing();
    detail::PlanningContext context(problem, CLCBSParameters{}, "test");
    const detail::MovingObstacles nobody;
    std::vector<int> everyone(problem.robotCount());
    for (std::size_t i = 0; i < everyone.size(); ++i)
        everyone[i] = static_cast<int>(i);
    const detail::GroupResult budget = detail::searchPriorityTree(context, everyone, context.obstacles(), nobody, 0,
                                                                  ompl::base::timedPlannerTerminationCondition(30.0));
    EXPECT_EQ(budget.status, detail::GroupResult::Status::OutOfBudget) << budget.message;
    EXPECT_FALSE(budget.exhaustive);
    const detail::GroupResult timeout = detail::searchPriorityTree(context, everyone, context.obstacles(), nobody, 1000,
                                                                   ompl::base::plannerAlwaysTerminatingCondition());
    EXPECT_EQ(timeout.status, detail::GroupResult::Status::Timeout) << timeout.message;
}
