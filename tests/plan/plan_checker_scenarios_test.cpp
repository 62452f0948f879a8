// checkPlan on what PushrPlanner makes for the eight bundled scenarios: every plan passes, and a tampered
// copy of each (a pose jump, another friction, a moved goal, a block that is not where the car arrives, a
// post in a car's path, a squeezed clock) is rejected for the reason it was tampered with.
#include <map>
#include <memory>
#include <string>
#include <utility>

#include <gtest/gtest.h>
#include <ompl/util/Console.h>

#include "ompl_pushr/io/ScenarioLoader.h"
#include "ompl_pushr/pipeline/PushrPlanner.h"
#include "ompl_pushr/plan/PlanChecker.h"
#include "support/TestData.h"

using namespace ompl_pushr;

namespace
{
    const std::vector<std::string> kScenarios = {"ex1", "ex2", "ex3", "ex4", "ex5", "ex6", "ex8", "ex9"};

    class CheckedScenarios : public ::testing::TestWithParam<std::string>
    {
    protected:
        static void TearDownTestSuite() { planned_.reset(); }

        /** The scenario of the test's parameter and its plan, planned on first use: CTest runs every test in
            a process of its own, which then plans one scenario instead of eight. */
        static const std::pair<Scenario, Plan> &planned()
        {
            ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
            if (!planned_)
                planned_ = std::make_unique<std::map<std::string, std::pair<Scenario, Plan>>>();
            const std::string stem = GetParam();
            if (planned_->count(stem) == 0)
            {
                const Scenario scenario = loadScenario(ompl_pushr::test::scenarioFile(stem));
                (*planned_)[stem] = {scenario, PushrPlanner().plan(scenario)};
            }
            return planned_->at(stem);
        }

        static const Scenario &scenario() { return planned().first; }
        static const Plan &plan() { return planned().second; }

        /** The first robot that pushes, and its first point that drives forwards into a forward push step. */
        static std::pair<std::size_t, std::size_t> firstPush()
        {
            for (std::size_t i = 0; i < plan().robotCount(); ++i)
            {
                const Trajectory &trajectory = plan().trajectories[i];
                for (std::size_t j = 0; j + 1 < trajectory.size(); ++j)
                    if (trajectory[j].phase == Phase::Push && trajectory[j].direction == Direction::Forward &&
                        trajectory[j + 1].direction == Direction::Forward)
                        return {i, j};
            }
            return {0, 0};
        }

        static std::string first(const PlanValidationReport &report)
        {
            return report.violations.empty() ? "(none)" : report.violations.front();
        }

        static std::unique_ptr<std::map<std::string, std::pair<Scenario, Plan>>> planned_;
    };

    std::unique_ptr<std::map<std::string, std::pair<Scenario, Plan>>> CheckedScenarios::planned_;
}  // namespace

TEST_P(CheckedScenarios, PlannerPlanPasses)
{
    ASSERT_TRUE(plan().solved()) << plan().message;
    EXPECT_TRUE(plan().valid) << (plan().violations.empty() ? "" : plan().violations.front());
    const PlanValidationReport report = checkPlan(scenario(), plan());
    EXPECT_TRUE(report.valid) << first(report);
    EXPECT_EQ(report.violationCount, 0u);
    // The cars keep their bodies apart.
    EXPECT_GT(report.minRobotDistance, 0.0);
}

TEST_P(CheckedScenarios, PoseJumpIsRejected)
{
    const auto [robot, point] = firstPush();
    Plan tampered = plan();
    tampered.trajectories[robot][point + 1].pose.x += 0.05;
    const PlanValidationReport report = checkPlan(scenario(), tampered);
    EXPECT_GT(report.count(PlanViolationKind::NotACarMotion), 0u) << first(report);
}

TEST_P(CheckedScenarios, PlanForAnotherFrictionIsRejected)
{
    Plan tampered = plan();
    tampered.physics.contact.bumperFriction *= 1.3;
    const PlanValidationReport report = checkPlan(scenario(), tampered);
    EXPECT_EQ(report.count(PlanViolationKind::PhysicsMismatch), 1u) << first(report);
}

TEST_P(CheckedScenarios, MovedGoalIsMissed)
{
    Scenario moved = scenario();
    moved.blocks.front().goal.x += 0.3;
    const PlanValidationReport report = checkPlan(moved, plan());
    EXPECT_EQ(report.count(PlanViolationKind::BlockGoalMissed), 1u) << first(report);
}

TEST_P(CheckedScenarios, BlockThatIsNotWhereTheCarArrivesIsOffTheBumper)
{
    const auto [robot, point] = firstPush();
    Scenario moved = scenario();
    const int block = plan().blocksOfRobot[robot].front();
    moved.blocks[block].start = offsetAlongHeading(moved.blocks[block].start, 0.15);
    const PlanValidationReport report = checkPlan(moved, plan());
    EXPECT_EQ(report.count(PlanViolationKind::PushOffBumper), 1u) << first(report);
    EXPECT_EQ(report.details.front().kind, PlanViolationKind::PushOffBumper) << first(report);
    EXPECT_EQ(report.details.front().robot, static_cast<int>(robot));
}

TEST_P(CheckedScenarios, PostInACarsPathIsHit)
{
    // A 2 cm post where the first pushing car's rear axle passes a few steps into its push.
    const auto [robot, point] = firstPush();
    Scenario moved = scenario();
    const Pose2 &pose = plan().trajectories[robot][point + 3].pose;
    moved.circleObstacles.push_back({pose.x, pose.y, 0.01});
    const PlanValidationReport report = checkPlan(moved, plan());
    EXPECT_GT(report.count(PlanViolationKind::ObstacleCollision), 0u) << first(report);
}

TEST_P(CheckedScenarios, SqueezedClockIsTooFast)
{
    Plan tampered = plan();
    for (Trajectory &trajectory : tampered.trajectories)
        for (TrajectoryPoint &point : trajectory)
            point.time *= 0.5;
    tampered.makespan *= 0.5;
    const PlanValidationReport report = checkPlan(scenario(), tampered);
    EXPECT_GT(report.count(PlanViolationKind::TooFast), 0u) << first(report);
}

INSTANTIATE_TEST_SUITE_P(PaperScenarios, CheckedScenarios, ::testing::ValuesIn(kScenarios),
                         [](const ::testing::TestParamInfo<std::string> &info) { return info.param; });
