// Every planner of the registry on a joint problem of three forward-only cars: a valid path, a timeout or a
// clear refusal at setup(), never a hang (CTest's TIMEOUT) and never an invalid "exact" path.
#include <iostream>
#include <string>

#include <gtest/gtest.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>
#include <ompl/util/RandomNumbers.h>

#include "MultiRobotTestProblems.h"
#include "ompl_pushr/multirobot/PlannerRegistry.h"

using namespace ompl_pushr;
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    /** Three forward-only MuSHR cars in an empty 6 x 6 m arena, each turning around (a U-turn needs a loop
        of 1.8 m across) while the others cross its way. */
    MultiRobotProblem threeForwardOnlyCars()
    {
        MultiRobotProblem problem = test::mushrArena({{1.0, 1.0, 0.0}, {1.0, 3.0, 0.0}, {1.0, 5.0, 0.0}},
                                                     {{1.5, 4.0, -M_PI}, {1.5, 2.0, -M_PI}, {4.5, 3.0, M_PI / 2}});
        problem.environment.bounds = {0.0, 0.0, 6.0, 6.0};
        return problem;
    }

    class StockPlanner : public ::testing::TestWithParam<std::string>
    {
    protected:
        void SetUp() override { ompl::msg::setLogLevel(ompl::msg::LOG_ERROR); }
    };
}  // namespace

TEST_P(StockPlanner, ReturnsAValidPathATimeoutOrARefusal)
{
    ompl::RNG::setSeed(11);
    const MultiRobotProblem problem = threeForwardOnlyCars();
    MultiRobotSetup setup(problem);
    ASSERT_FALSE(setup.getStateSpace()->isMetricSpace());
    const ob::PlannerPtr planner = allocatePlanner(GetParam(), setup.getSpaceInformation());
    setup.setPlanner(planner);
    const std::string refusal = plannerRefusal(*planner, setup.getGoal().get());
    if (!refusal.empty())
    {
        EXPECT_NE(refusal.find(planner->getName()), std::string::npos) << refusal;
        EXPECT_NE(refusal.find("RRTConnect"), std::string::npos) << "the refusal names what works: " << refusal;
        EXPECT_THROW(setup.setup(), ompl::Exception);
        return;
    }
    ASSERT_NO_THROW(setup.setup());
    const ob::PlannerStatus status = setup.solve(ob::timedPlannerTerminationCondition(1.0));
    std::cout << GetParam() << ": " << status.asString() << "\n";
    ASSERT_TRUE(status == ob::PlannerStatus::EXACT_SOLUTION || status == ob::PlannerStatus::APPROXIMATE_SOLUTION ||
                status == ob::PlannerStatus::TIMEOUT)
        << status.asString();
    if (status == ob::PlannerStatus::TIMEOUT)
        return;
    const og::PathGeometric &path = setup.getSolutionPath();
    EXPECT_TRUE(path.check()) << GetParam() << " returned a path its own motion validator rejects";
    EXPECT_TRUE(test::denselyValid(problem, setup, path));
    if (status == ob::PlannerStatus::EXACT_SOLUTION)
    {
        EXPECT_TRUE(setup.getGoal()->isSatisfied(path.getState(path.getStateCount() - 1)));
        const auto &space = *setup.getStateSpace()->as<MultiRobotStateSpace>();
        const PlanValidationReport report = validatePlan(problem, space.timedTrajectories(path));
        EXPECT_TRUE(report.valid) << test::describe(report);
    }
}

INSTANTIATE_TEST_SUITE_P(Registry, StockPlanner, ::testing::ValuesIn(plannerNames()),
                         [](const ::testing::TestParamInfo<std::string> &info) { return info.param; });
