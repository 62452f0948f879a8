// checkPlan: hand-made PuSHR plans on hand-made scenarios whose verdict is known, one per rule of the
// independent judge.
#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "ompl_pushr/plan/PlanChecker.h"
#include "ompl_pushr/validity/Collision2D.h"

using namespace ompl_pushr;

namespace
{
    constexpr double kSpeed = 0.4;  // m/s, the paper's speed limit
    constexpr double kStepLength = 0.2;

    /** Builds one robot's timed trajectory by exact arc motions at kSpeed, in steps of kStepLength. */
    class TrajectoryBuilder
    {
    public:
        explicit TrajectoryBuilder(const Pose2 &start)
        {
            points_.push_back({0.0, start, Direction::Stopped, Phase::Wait});
        }

        /** Drives \e length metres (negative: reverse) at steering \e steering, labelled \e phase. */
        TrajectoryBuilder &drive(double length, double steering, Phase phase)
        {
            const double curvature = std::tan(steering) / kMushrWheelbase;
            const int steps = std::max(1, static_cast<int>(std::ceil(std::fabs(length) / kStepLength - 1e-9)));
            for (int i = 0; i < steps; ++i)
            {
                TrajectoryPoint &last = points_.back();
                last.direction = length >= 0.0 ? Direction::Forward : Direction::Reverse;
                last.phase = phase;
                const double piece = length / steps;
                points_.push_back({last.time + std::fabs(piece) / kSpeed, advanceAlongArc(last.pose, curvature, piece),
                                   Direction::Stopped, Phase::Wait});
            }
            return *this;
        }

        TrajectoryBuilder &wait(double duration, Phase phase = Phase::Wait)
        {
            TrajectoryPoint &last = points_.back();
            last.direction = Direction::Stopped;
            last.phase = phase;
            TrajectoryPoint next = last;
            next.time += duration;
            next.phase = Phase::Wait;
            points_.push_back(next);
            return *this;
        }

        const Trajectory &build() const { return points_; }
        const Pose2 &end() const { return points_.back().pose; }

    private:
        Trajectory points_;
    };

    /** A 4 x 6 m workspace, arena margin 0.4 m, no obstacles, default physics. */
    Scenario emptyScenario()
    {
        Scenario scenario;
        scenario.name = "hand-made";
        scenario.bounds = {0.0, 0.0, 4.0, 6.0};
        scenario.arenaMargin = 0.4;
        return scenario;
    }

    /** The plan of \e trajectories for \e scenario: robot i pushes blocksOfRobot[i] in one round each. */
    Plan makePlan(const Scenario &scenario, const std::vector<Trajectory> &trajectories,
                  const std::vector<std::vector<int>> &blocksOfRobot)
    {
        Plan plan;
        plan.scenarioName = scenario.name;
        plan.status = PlanningStatus::Solved;
        plan.physics = scenario.physics;
        plan.trajectories = trajectories;
        plan.blocksOfRobot = blocksOfRobot;
        std::size_t rounds = 0;
        for (const auto &blocks : blocksOfRobot)
            rounds = std::max(rounds, blocks.size());
        plan.rounds.assign(rounds, std::vector<int>(scenario.robotCount(), -1));
        for (std::size_t i = 0; i < blocksOfRobot.size(); ++i)
            for (std::size_t r = 0; r < blocksOfRobot[i].size(); ++r)
                plan.rounds[r][i] = blocksOfRobot[i][r];
        for (const Trajectory &trajectory : trajectories)
            plan.makespan = std::max(plan.makespan, trajectory.back().time);
        return plan;
    }

    std::string joined(const PlanValidationReport &report)
    {
        std::string all;
        for (const auto &violation : report.violations)
            all += violation + "\n";
        return all;
    }

    /** One robot that pushes one block 2 m straight up the workspace and backs off 0.1 m. */
    class OnePush : public ::testing::Test
    {
    protected:
        void SetUp() override
        {
            scenario_ = emptyScenario();
            Block block;
            block.name = "task1";
            block.start = {2.0, 2.0, M_PI / 2.0};
            block.goal = {2.0, 4.0, M_PI / 2.0};
            scenario_.blocks.push_back(block);
            scenario_.robots.push_back({"car1", scenario_.physics.car.standoffPose(block.start, block.size)});
        }

        /** The push of \e length metres at \e steering, then the back-off. */
        Trajectory push(double length = 2.0, double steering = 0.0) const
        {
            return TrajectoryBuilder(scenario_.robots[0].start)
                .drive(length, steering, Phase::Push)
                .drive(-0.1, 0.0, Phase::BackOff)
                .build();
        }

        /** Where the block ends when the car pushes it along \e trajectory from the standoff. */
        Pose2 blockEnd(const Trajectory &trajectory) const
        {
            for (std::size_t i = trajectory.size(); i-- > 0;)
                if (trajectory[i].phase == Phase::Push)
                    return offsetAlongHeading(trajectory[i + 1].pose, 0.46);
            return {};
        }

        PlanValidationReport check(const Trajectory &trajectory, const PlanCheckerOptions &options = {}) const
        {
            return checkPlan(scenario_, makePlan(scenario_, {trajectory}, {{0}}), options);
        }

        Scenario scenario_;
    };
}  // namespace

TEST_F(OnePush, StraightPushAndBackOffIsValid)
{
    const PlanValidationReport report = check(push());
    EXPECT_TRUE(report.valid) << joined(report);
    EXPECT_EQ(report.violationCount, 0u);
    // validatePlan() of a scenario is this checker.
    EXPECT_TRUE(validatePlan(scenario_, makePlan(scenario_, {push()}, {{0}})).valid);
}

TEST_F(OnePush, PushTighterThanTheStableRadiusIsCaught)
{
    // The stable limit is 0.17 rad (radius 1.69 m): 0.25 rad (1.13 m) is too tight, 0.15 rad fine.
    ASSERT_NEAR(scenario_.physics.stableSteeringLimit(0.1), 0.17, 1e-3);
    for (const double steering : {0.25, 0.15})
    {
        const Trajectory trajectory = push(1.6, steering);
        scenario_.blocks[0].goal = blockEnd(trajectory);
        const PlanValidationReport report = check(trajectory);
        if (steering > 0.17)
        {
            EXPECT_EQ(report.count(PlanViolationKind::TooTightTurn), 8u) << joined(report);
            EXPECT_EQ(report.violationCount, 8u) << joined(report);
            EXPECT_NE(joined(report).find("while pushing block task1"), std::string::npos) << joined(report);
        }
        else
            EXPECT_TRUE(report.valid) << joined(report);
    }
}

TEST_F(OnePush, PlanForAnotherFrictionIsCaughtUnlessThatFrictionIsChecked)
{
    // Planned for a grippier bumper, pushing at a steering only that friction holds.
    PushingPhysics grippy = scenario_.physics;
    grippy.contact.bumperFriction = 0.35;
    const double steering = grippy.stableSteeringLimit(0.1) - 0.01;
    ASSERT_GT(steering, scenario_.physics.stableSteeringLimit(0.1));
    const Trajectory trajectory = push(1.6, steering);
    scenario_.blocks[0].goal = blockEnd(trajectory);
    Plan plan = makePlan(scenario_, {trajectory}, {{0}});
    plan.physics = grippy;

    const PlanValidationReport report = checkPlan(scenario_, plan);
    EXPECT_EQ(report.count(PlanViolationKind::PhysicsMismatch), 1u) << joined(report);
    EXPECT_GT(report.count(PlanViolationKind::TooTightTurn), 0u) << joined(report);
    EXPECT_EQ(report.details.front().kind, PlanViolationKind::PhysicsMismatch);
    EXPECT_NE(report.violations.front().find("bumper friction 0.35"), std::string::npos) << joined(report);

    PlanCheckerOptions options;
    options.physics = grippy;
    EXPECT_TRUE(checkPlan(scenario_, plan, options).valid) << joined(checkPlan(scenario_, plan, options));
}

TEST_F(OnePush, PushThatStartsOffTheBumperIsCaught)
{
    // The block 5 cm to the side, 10 cm further ahead, or turned by 0.3 rad when the car arrives.
    const Pose2 start = scenario_.blocks[0].start;
    for (const Pose2 &moved : {Pose2{start.x + 0.05, start.y, start.yaw}, Pose2{start.x, start.y + 0.1, start.yaw},
                               Pose2{start.x, start.y, start.yaw + 0.3}})
    {
        Scenario scenario = scenario_;
        scenario.blocks[0].start = moved;
        scenario.blocks[0].goal = {moved.x, moved.y + 2.0, moved.yaw};
        const PlanValidationReport report = checkPlan(scenario, makePlan(scenario, {push()}, {{0}}));
        EXPECT_EQ(report.count(PlanViolationKind::PushOffBumper), 1u) << joined(report);
        EXPECT_EQ(report.violationCount, 1u) << joined(report);
        EXPECT_EQ(report.details.front().robot, 0);
        EXPECT_EQ(report.details.front().time, 0.0);
    }
}

TEST_F(OnePush, PlanThatEndsBeforeTheBlockReachesItsGoalIsCaught)
{
    const PlanValidationReport report = check(push(1.0));
    EXPECT_EQ(report.count(PlanViolationKind::BlockGoalMissed), 1u) << joined(report);
    EXPECT_EQ(report.violationCount, 1u) << joined(report);
    EXPECT_NE(joined(report).find("1.0000 m from its goal"), std::string::npos) << joined(report);
    // Within the 0.1 m tolerance is a success.
    EXPECT_TRUE(check(push(1.95)).valid);
}

TEST_F(OnePush, CarriedBlockThroughAnObstacleIsCaught)
{
    // A 2 x 2 cm post the block passes over and the car's body, which stops 5 mm short of it, never reaches.
    scenario_.boxObstacles.push_back({2.0, 3.935, 0.0, 0.01, 0.01});
    const PlanValidationReport report = check(push());
    EXPECT_EQ(report.count(PlanViolationKind::ObstacleCollision), 1u) << joined(report);
    EXPECT_EQ(report.violationCount, 1u) << joined(report);
    EXPECT_NE(joined(report).find("carried block task1"), std::string::npos) << joined(report);
    // The block's front face reaches the post after 1.875 m of pushing.
    EXPECT_NEAR(report.details.front().time, 1.875 / kSpeed, 1e-3);
}

TEST_F(OnePush, CarOverAnUncarriedBlockIsCaught)
{
    // A second, idle car drives across the block after its delivery, 4.5 cm clear of the first car.
    scenario_.robots.push_back({"car2", {0.5, 4.0, 0.0}});
    const Trajectory crossing = TrajectoryBuilder({0.5, 4.0, 0.0}).wait(6.0).drive(3.0, 0.0, Phase::Approach).build();
    Plan plan = makePlan(scenario_, {push(), crossing}, {{0}, {}});
    const PlanValidationReport report = checkPlan(scenario_, plan);
    EXPECT_EQ(report.count(PlanViolationKind::BlockCollision), 1u) << joined(report);
    EXPECT_EQ(report.violationCount, 1u) << joined(report);
    EXPECT_EQ(report.details.front().robot, 1);
    // Its bumper meets the block's side after 1.07 m.
    EXPECT_NEAR(report.details.front().time, 6.0 + 1.07 / kSpeed, 1e-3);
    EXPECT_NE(joined(report).find("block task1 (at rest)"), std::string::npos) << joined(report);

    // Crossing 10 cm higher it passes the block and the first car.
    plan.trajectories[1] = TrajectoryBuilder({0.5, 4.2, 0.0}).wait(6.0).drive(3.0, 0.0, Phase::Approach).build();
    scenario_.robots[1].start = {0.5, 4.2, 0.0};
    EXPECT_TRUE(checkPlan(scenario_, plan).valid) << joined(checkPlan(scenario_, plan));
}

TEST_F(OnePush, PenetratingTheBlockItIsAboutToPushIsCaughtTouchingIsNot)
{
    // Started 3 cm further back, the car drives until its bumper touches the block, then pushes.
    scenario_.robots[0].start = offsetAlongHeading(scenario_.robots[0].start, -0.03);
    const auto approach = [&](double length)
    {
        return TrajectoryBuilder(scenario_.robots[0].start)
            .drive(length, 0.0, Phase::Approach)
            .drive(2.0, 0.0, Phase::Push)
            .drive(-0.1, 0.0, Phase::BackOff)
            .build();
    };
    EXPECT_TRUE(check(approach(0.06)).valid) << joined(check(approach(0.06)));
    // Driving 1 cm into it first (the block, pushed from inside the bumper, stays in it when delivered).
    const PlanValidationReport report = check(approach(0.07));
    EXPECT_EQ(report.details.front().kind, PlanViolationKind::BlockCollision) << joined(report);
    EXPECT_NEAR(report.details.front().time, 0.06 / kSpeed, 1e-3);
    EXPECT_EQ(report.count(PlanViolationKind::PushOffBumper), 1u) << joined(report);
}

TEST(PlanChecker, CarOutsideTheArenaIsCaught)
{
    // A car whose bumper reaches 0.455 m beyond the 4 x 6 m workspace: outside an arena margin of 0.4 m.
    Scenario scenario = emptyScenario();
    scenario.robots.push_back({"car1", {3.0, 3.0, 0.0}});
    const Trajectory trajectory = TrajectoryBuilder({3.0, 3.0, 0.0}).drive(1.075, 0.0, Phase::Approach).build();
    const Plan plan = makePlan(scenario, {trajectory}, {{}});
    const PlanValidationReport report = checkPlan(scenario, plan);
    EXPECT_EQ(report.count(PlanViolationKind::OutOfBounds), 1u) << joined(report);
    EXPECT_EQ(report.violationCount, 1u) << joined(report);
    EXPECT_NE(joined(report).find("by up to 0.0550 m"), std::string::npos) << joined(report);
    // The bumper crosses x = 4.4 after 1.02 m.
    EXPECT_NEAR(report.details.front().time, 1.02 / kSpeed, 1e-6);
    scenario.arenaMargin = 0.5;
    EXPECT_TRUE(checkPlan(scenario, plan).valid);
}

TEST(PlanChecker, FreeDrivingIsLimitedByTheCarsSteeringRange)
{
    // 0.35 rad is within the MuSHR servo's 0.38 rad, 0.45 rad is not.
    Scenario scenario = emptyScenario();
    scenario.robots.push_back({"car1", {2.0, 1.0, 0.0}});
    for (const double steering : {0.35, 0.45})
    {
        const Trajectory trajectory = TrajectoryBuilder({2.0, 1.0, 0.0}).drive(1.0, steering, Phase::Approach).build();
        const PlanValidationReport report = checkPlan(scenario, makePlan(scenario, {trajectory}, {{}}));
        EXPECT_EQ(report.valid, steering < kMushrSteeringLimit) << joined(report);
        EXPECT_EQ(report.count(PlanViolationKind::TooTightTurn), steering < kMushrSteeringLimit ? 0u : 5u);
    }
}

TEST_F(OnePush, PoseJumpIsCaught)
{
    Trajectory trajectory = push();
    trajectory[5].pose.x += 0.05;  // mid-push, 5 cm sideways
    const PlanValidationReport report = check(trajectory);
    EXPECT_EQ(report.count(PlanViolationKind::NotACarMotion), 2u) << joined(report);
    EXPECT_EQ(report.details.front().kind, PlanViolationKind::NotACarMotion);
    EXPECT_NEAR(report.details.front().time, 2.0, 1e-9);
    EXPECT_EQ(report.details.front().robot, 0);
}

TEST(PlanChecker, CornerClipBetweenSamplesIsCaught)
{
    // Two cars at 0.4 m/s, one driving -x and one +y: their bodies' corners overlap by up to 6 x 6 mm from
    // t = 1.26 s to t = 1.29 s, 30 ms strictly between 0.05 s samples and inside a 0.5 s step.
    Scenario scenario = emptyScenario();
    const Pose2 startA{3.019, 3.0, M_PI};
    const Pose2 startB{2.0, 2.699, M_PI / 2.0};
    scenario.robots = {{"car1", startA}, {"car2", startB}};
    const Trajectory a = TrajectoryBuilder(startA).drive(1.0, 0.0, Phase::Approach).build();
    const Trajectory b = TrajectoryBuilder(startB).drive(1.0, 0.0, Phase::Approach).build();
    const Footprint body = Footprint::body();
    for (const double time : {1.0, 1.25, 1.3, 1.5})
        EXPECT_FALSE(footprintsOverlap(body, poseAtTime(a, time), body, poseAtTime(b, time))) << "t = " << time;
    EXPECT_TRUE(footprintsOverlap(body, poseAtTime(a, 1.275), body, poseAtTime(b, 1.275)));

    const PlanValidationReport report = checkPlan(scenario, makePlan(scenario, {a, b}, {{}, {}}));
    EXPECT_EQ(report.count(PlanViolationKind::RobotOverlap), 1u) << joined(report);
    EXPECT_EQ(report.violationCount, 1u) << joined(report);
    EXPECT_NEAR(report.details.front().time, 1.26, 1e-3);
    EXPECT_NE(joined(report).find("robots 0 and 1"), std::string::npos) << joined(report);
}

TEST(PlanChecker, PlanThatDoesNotFitTheScenarioIsMalformed)
{
    Scenario scenario = emptyScenario();
    scenario.robots.push_back({"car1", {2.0, 1.0, 0.0}});
    Block block;
    block.start = {2.0, 3.0, 0.0};
    block.goal = {2.0, 3.0, 0.0};
    scenario.blocks.push_back(block);
    const Trajectory still = TrajectoryBuilder({2.0, 1.0, 0.0}).wait(1.0).build();
    // The block is assigned to nobody, and then twice.
    EXPECT_GT(checkPlan(scenario, makePlan(scenario, {still}, {{}})).count(PlanViolationKind::MalformedPlan), 0u);
    EXPECT_GT(checkPlan(scenario, makePlan(scenario, {still}, {{0, 0}})).count(PlanViolationKind::MalformedPlan), 0u);
    // Two trajectories for one robot.
    EXPECT_EQ(checkPlan(scenario, makePlan(scenario, {still, still}, {{0}})).count(PlanViolationKind::MalformedPlan),
              1u);
}
