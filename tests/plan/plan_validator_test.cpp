// PlanValidator: hand-made plans whose verdict is known, one per kind of defect.
#include <cmath>

#include <gtest/gtest.h>
#include <ompl/util/Console.h>

#include "ompl_pushr/plan/PlanValidator.h"

using namespace ompl_pushr;

namespace
{
    constexpr double kStep = 1.0;  // s per step; the test robots drive 1 m/s

    /** Builds a timed trajectory from a start by exact arc motions, independently of the
        planners' primitives. */
    class PlanBuilder
    {
    public:
        explicit PlanBuilder(const Pose2 &start) { points_.push_back({0.0, start, Direction::Stopped, Phase::Wait}); }

        /** One step: heading change \e turn over signed arc length \e length (negative = reverse). */
        PlanBuilder &drive(double turn, double length, double duration = kStep)
        {
            TrajectoryPoint &last = points_.back();
            last.direction = length >= 0.0 ? Direction::Forward : Direction::Reverse;
            points_.push_back({last.time + duration, arcEnd(last.pose, turn, length), Direction::Stopped, Phase::Wait});
            return *this;
        }

        PlanBuilder &wait(int steps = 1)
        {
            for (int i = 0; i < steps; ++i)
            {
                points_.back().direction = Direction::Stopped;
                TrajectoryPoint next = points_.back();
                next.time += kStep;
                points_.push_back(next);
            }
            return *this;
        }

        /** Appends a point at an arbitrary pose (for defects the arc model cannot produce). */
        PlanBuilder &jump(const Pose2 &pose, Direction direction = Direction::Forward)
        {
            points_.back().direction = direction;
            points_.push_back({points_.back().time + kStep, pose, Direction::Stopped, Phase::Wait});
            return *this;
        }

        Trajectory build() const { return points_; }
        const Pose2 &end() const { return points_.back().pose; }

        static Pose2 arcEnd(const Pose2 &from, double turn, double length)
        {
            double ahead = length;
            double side = 0.0;
            if (turn != 0.0)
            {
                const double radius = length / turn;
                ahead = radius * std::sin(turn);
                side = radius * (1.0 - std::cos(turn));
            }
            return {from.x + ahead * std::cos(from.yaw) - side * std::sin(from.yaw),
                    from.y + ahead * std::sin(from.yaw) + side * std::cos(from.yaw), normalizeAngle(from.yaw + turn)};
        }

    private:
        Trajectory points_;
    };

    /** Robots with the MuSHR footprint (0.4 m front, 0.1 m back, 0.35 m wide) and a 1 m minimum
        turning radius, in a 20 x 20 m workspace whose edge the footprint may not cross. */
    MultiRobotProblem makeProblem(std::size_t robots, bool allowReverse = true)
    {
        MultiRobotProblem problem;
        problem.environment.bounds = {-10.0, -10.0, 10.0, 10.0};
        problem.environment.boundsPolicy = BoundsPolicy::FootprintInside;
        problem.environment.boundsMargin = 0.0;
        RobotModel model;
        model.wheelbase = 0.3;
        model.maxSteering = std::atan(0.3 / 1.0);
        model.allowReverse = allowReverse;
        model.footprint = Footprint::mushrCar();
        problem.robots.assign(robots, model);
        problem.speed = 1.0;
        problem.stepDuration = kStep;
        return problem;
    }

    void setEnds(MultiRobotProblem &problem, const std::vector<Trajectory> &plan)
    {
        problem.starts.clear();
        problem.goals.clear();
        for (const Trajectory &trajectory : plan)
        {
            problem.starts.push_back(trajectory.front().pose);
            problem.goals.push_back(trajectory.back().pose);
        }
    }

    PlanValidationReport validate(MultiRobotProblem problem, const std::vector<Trajectory> &plan,
                                  const PlanValidatorOptions &options = {})
    {
        setEnds(problem, plan);
        return validatePlan(problem, plan, options);
    }

    std::string joined(const PlanValidationReport &report)
    {
        std::string all;
        for (const auto &violation : report.violations)
            all += violation + "\n";
        return all;
    }

    class PlanValidatorTest : public ::testing::Test
    {
    protected:
        void SetUp() override { ompl::msg::setLogLevel(ompl::msg::LOG_WARN); }
    };
}  // namespace

TEST_F(PlanValidatorTest, StraightsArcsAndWaitsOfTwoRobotsPass)
{
    const Trajectory first =
        PlanBuilder({0.0, 0.0, 0.0}).drive(0.0, 1.0).drive(1.0, 1.0).drive(-0.5, 0.8).wait(2).drive(0.0, -0.5).build();
    const Trajectory second = PlanBuilder({0.0, 5.0, M_PI / 2.0}).drive(0.3, 0.9).wait().drive(-0.2, -1.0).build();
    const PlanValidationReport report = validate(makeProblem(2), {first, second});
    EXPECT_TRUE(report.valid) << joined(report);
    EXPECT_EQ(report.violationCount, 0u);
    // The robots start 5 m apart and only drift closer.
    EXPECT_LT(report.minRobotDistance, 5.0);
    EXPECT_GT(report.minRobotDistance, 2.0);
}

TEST_F(PlanValidatorTest, MinimumDistanceIsTheClosestReferencePointApproach)
{
    // Two parallel robots 2 m apart, one overtaking nothing: the distance never changes.
    const Trajectory first = PlanBuilder({0.0, 0.0, 0.0}).drive(0.0, 1.0).drive(0.0, 1.0).build();
    const Trajectory second = PlanBuilder({0.0, 2.0, 0.0}).drive(0.0, 1.0).drive(0.0, 1.0).build();
    const PlanValidationReport report = validate(makeProblem(2), {first, second});
    EXPECT_TRUE(report.valid) << joined(report);
    EXPECT_NEAR(report.minRobotDistance, 2.0, 1e-9);
}

TEST_F(PlanValidatorTest, ArcTurningMoreThanHalfACircleInOneStepIsReconstructed)
{
    // 1.5 pi at radius 1.2: the heading change wraps, so the validator must try phi - 2 pi.
    const double turn = 1.5 * M_PI;
    MultiRobotProblem problem = makeProblem(1);
    const Trajectory plan = PlanBuilder({0.0, 0.0, 0.0}).drive(turn, 1.2 * turn, 6.0).build();
    const PlanValidationReport report = validate(problem, {plan});
    EXPECT_TRUE(report.valid) << joined(report);
}

TEST_F(PlanValidatorTest, ArcTighterThanTheTurningRadiusIsCaught)
{
    // Radius 0.9 m < 1 m.
    const Trajectory plan = PlanBuilder({0.0, 0.0, 0.0}).drive(0.0, 1.0).drive(1.0 / 0.9, 1.0).build();
    const PlanValidationReport report = validate(makeProblem(1), {plan});
    EXPECT_FALSE(report.valid);
    EXPECT_EQ(report.count(PlanViolationKind::TooTightTurn), 1u) << joined(report);
    EXPECT_EQ(report.violationCount, 1u) << joined(report);
    EXPECT_NE(joined(report).find("robot 0, t = 1.000 s"), std::string::npos) << joined(report);
    // Exactly at the limit is fine.
    const Trajectory atLimit = PlanBuilder({0.0, 0.0, 0.0}).drive(1.0, 1.0).drive(-1.0, 1.0).build();
    EXPECT_TRUE(validate(makeProblem(1), {atLimit}).valid);
}

TEST_F(PlanValidatorTest, ReverseIsCaughtOnlyWhenTheRobotMayNotReverse)
{
    const Trajectory plan = PlanBuilder({0.0, 0.0, 0.0}).drive(0.0, 1.0).drive(0.5, -0.8).build();
    EXPECT_TRUE(validate(makeProblem(1, true), {plan}).valid);
    const PlanValidationReport forbidden = validate(makeProblem(1, false), {plan});
    EXPECT_EQ(forbidden.count(PlanViolationKind::ForbiddenReverse), 1u) << joined(forbidden);
    EXPECT_EQ(forbidden.violationCount, 1u) << joined(forbidden);
}

TEST_F(PlanValidatorTest, GearMustMatchTheDirectionOfTravel)
{
    // A backward move flagged Forward, and a forward move flagged Reverse.
    Trajectory plan = PlanBuilder({0.0, 0.0, 0.0}).drive(0.0, -1.0).drive(0.0, 1.0).build();
    plan[0].direction = Direction::Forward;
    plan[1].direction = Direction::Reverse;
    const PlanValidationReport report = validate(makeProblem(1), {plan});
    EXPECT_EQ(report.count(PlanViolationKind::NotACarMotion), 2u) << joined(report);
    EXPECT_EQ(report.violationCount, 2u) << joined(report);

    // A forward arc flagged Reverse could only be the reverse arc the long way round: far too long.
    Trajectory arc = PlanBuilder({0.0, 0.0, 0.0}).drive(0.4, 0.9).build();
    arc[0].direction = Direction::Reverse;
    const PlanValidationReport longWay = validate(makeProblem(1), {arc});
    EXPECT_EQ(longWay.count(PlanViolationKind::TooFast), 1u) << joined(longWay);
}

TEST_F(PlanValidatorTest, TeleportsAndSidewaysJumpsAreCaught)
{
    // 3 m in one 1 s step at 1 m/s.
    const Trajectory teleport = PlanBuilder({0.0, 0.0, 0.0}).drive(0.0, 3.0).build();
    const PlanValidationReport fast = validate(makeProblem(1), {teleport});
    EXPECT_EQ(fast.count(PlanViolationKind::TooFast), 1u) << joined(fast);
    EXPECT_EQ(fast.violationCount, 1u) << joined(fast);

    // Sideways by 0.5 m without turning: no arc joins the poses.
    const Trajectory sideways = PlanBuilder({0.0, 0.0, 0.0}).jump({0.0, 0.5, 0.0}).build();
    const PlanValidationReport jump = validate(makeProblem(1), {sideways});
    EXPECT_EQ(jump.count(PlanViolationKind::NotACarMotion), 1u) << joined(jump);

    // Turning on the spot is no car motion.
    const Trajectory spin = PlanBuilder({0.0, 0.0, 0.0}).jump({0.0, 0.0, 0.5}).build();
    EXPECT_EQ(validate(makeProblem(1), {spin}).count(PlanViolationKind::NotACarMotion), 1u);
}

TEST_F(PlanValidatorTest, WaitsMustNotMove)
{
    Trajectory plan = PlanBuilder({0.0, 0.0, 0.0}).drive(0.0, 1.0).build();
    plan[0].direction = Direction::Stopped;
    const PlanValidationReport report = validate(makeProblem(1), {plan});
    EXPECT_EQ(report.count(PlanViolationKind::MovingWait), 1u) << joined(report);
}

TEST_F(PlanValidatorTest, OverlapBetweenStepsOnlyIsCaughtAtTheFinerResolution)
{
    // A head-on swap: 1 m apart at t = 0 and t = 1 (the 0.5 m footprints do not touch), on top of
    // each other at t = 0.5.
    const Trajectory first = PlanBuilder({0.0, 0.0, 0.0}).drive(0.0, 1.0).build();
    const Trajectory second = PlanBuilder({1.0, 0.0, M_PI}).drive(0.0, 1.0).build();
    const PlanValidationReport report = validate(makeProblem(2), {first, second});
    EXPECT_EQ(report.count(PlanViolationKind::RobotOverlap), 1u) << joined(report);
    EXPECT_EQ(report.violationCount, 1u) << joined(report);
    EXPECT_NE(joined(report).find("robots 0 and 1"), std::string::npos) << joined(report);
    EXPECT_NEAR(report.minRobotDistance, 0.0, 1e-9);

    // Checking only at the trajectory points misses it, which is why the validator samples between.
    PlanValidatorOptions pointsOnly;
    pointsOnly.timeResolution = kStep;
    const PlanValidationReport coarse = validate(makeProblem(2), {first, second}, pointsOnly);
    EXPECT_TRUE(coarse.valid) << joined(coarse);
    EXPECT_NEAR(coarse.minRobotDistance, 1.0, 1e-9);
}

TEST_F(PlanValidatorTest, RobotThatHasArrivedKeepsOccupyingItsGoal)
{
    // Robot 0 parks at (2, 0) after one... two steps; robot 1 drives through there at t = 4.
    const Trajectory parked = PlanBuilder({0.0, 0.0, 0.0}).drive(0.0, 1.0).drive(0.0, 1.0).build();
    const Trajectory passing = PlanBuilder({2.0, -4.0, M_PI / 2.0})
                                   .drive(0.0, 1.0)
                                   .drive(0.0, 1.0)
                                   .drive(0.0, 1.0)
                                   .drive(0.0, 1.0)
                                   .drive(0.0, 1.0)
                                   .drive(0.0, 1.0)
                                   .build();
    const PlanValidationReport report = validate(makeProblem(2), {parked, passing});
    EXPECT_EQ(report.count(PlanViolationKind::RobotOverlap), 1u) << joined(report);
    EXPECT_NE(joined(report).find("t = 3."), std::string::npos) << joined(report);
}

TEST_F(PlanValidatorTest, ObstacleTouchedOnlyMidArcIsCaught)
{
    // A 1 rad arc at radius 1: a small disc at the middle of the arc, clear of both end footprints.
    MultiRobotProblem problem = makeProblem(1);
    const Pose2 middle = PlanBuilder::arcEnd({0.0, 0.0, 0.0}, 0.5, 0.5);
    problem.environment.circleObstacles.push_back(
        {middle.x + 0.1 * std::cos(middle.yaw), middle.y + 0.1 * std::sin(middle.yaw), 0.05});
    const Trajectory plan = PlanBuilder({0.0, 0.0, 0.0}).drive(1.0, 1.0).build();
    const PlanValidationReport report = validate(problem, {plan});
    EXPECT_EQ(report.count(PlanViolationKind::ObstacleCollision), 1u) << joined(report);
    EXPECT_EQ(report.violationCount, 1u) << joined(report);
    EXPECT_NE(joined(report).find("mid-step 0"), std::string::npos) << joined(report);
    EXPECT_NE(joined(report).find("circle obstacle 0"), std::string::npos) << joined(report);

    PlanValidatorOptions pointsOnly;
    pointsOnly.timeResolution = kStep;
    EXPECT_TRUE(validate(problem, {plan}, pointsOnly).valid);
}

TEST_F(PlanValidatorTest, BoxObstacleIsAnOrientedBox)
{
    // A thin box rotated 45 degrees whose corner would reach the car only if it were axis-aligned.
    MultiRobotProblem problem = makeProblem(1);
    problem.environment.boxObstacles.push_back({1.0, 0.6, M_PI / 4.0, 0.3, 0.05});
    const Trajectory plan = PlanBuilder({0.0, 0.0, 0.0}).drive(0.0, 0.6).build();
    EXPECT_TRUE(validate(problem, {plan}).valid);
    problem.environment.boxObstacles.front().centerY = 0.3;
    const PlanValidationReport report = validate(problem, {plan});
    EXPECT_EQ(report.count(PlanViolationKind::ObstacleCollision), 1u) << joined(report);
    EXPECT_NE(joined(report).find("box obstacle 0"), std::string::npos) << joined(report);
}

TEST_F(PlanValidatorTest, LeavingTheWorkspaceFollowsTheBoundsPolicy)
{
    // Drive to x = 9.7: the reference point stays inside, the front (0.4 m ahead) does not.
    MultiRobotProblem problem = makeProblem(1);
    const Trajectory plan = PlanBuilder({8.7, 0.0, 0.0}).drive(0.0, 1.0).build();
    const PlanValidationReport footprintPolicy = validate(problem, {plan});
    EXPECT_EQ(footprintPolicy.count(PlanViolationKind::OutOfBounds), 1u) << joined(footprintPolicy);
    EXPECT_NE(joined(footprintPolicy).find("t = 0.950"), std::string::npos) << joined(footprintPolicy);

    problem.environment.boundsMargin = 0.15;
    EXPECT_TRUE(validate(problem, {plan}).valid);

    problem.environment.boundsMargin = 0.0;
    problem.environment.boundsPolicy = BoundsPolicy::ReferencePointOnly;
    EXPECT_TRUE(validate(problem, {plan}).valid);
    const Trajectory further = PlanBuilder({9.5, 0.0, 0.0}).drive(0.0, 1.0).build();
    EXPECT_EQ(validate(problem, {further}).count(PlanViolationKind::OutOfBounds), 1u);
}

TEST_F(PlanValidatorTest, MissedGoalIsCaughtUnlessGoalsAreOptional)
{
    MultiRobotProblem problem = makeProblem(1);
    const Trajectory plan = PlanBuilder({0.0, 0.0, 0.0}).drive(0.0, 1.0).build();
    problem.starts = {plan.front().pose};
    problem.goals = {{1.5, 0.0, 0.0}};
    const PlanValidationReport report = validatePlan(problem, {plan});
    EXPECT_EQ(report.count(PlanViolationKind::GoalMissed), 1u) << joined(report);
    EXPECT_NE(joined(report).find("0.5000 m"), std::string::npos) << joined(report);

    problem.goals = {{1.0, 0.0, 0.2}};
    EXPECT_EQ(validatePlan(problem, {plan}).count(PlanViolationKind::GoalMissed), 1u);
    problem.goalYawTolerance = 0.25;
    EXPECT_TRUE(validatePlan(problem, {plan}).valid);

    PlanValidatorOptions optional;
    optional.requireGoals = false;
    problem.goals = {{5.0, 5.0, 0.0}};
    EXPECT_TRUE(validatePlan(problem, {plan}, optional).valid);
}

TEST_F(PlanValidatorTest, WrongStartPoseOrTimeIsCaught)
{
    MultiRobotProblem problem = makeProblem(1);
    Trajectory plan = PlanBuilder({0.0, 0.0, 0.0}).drive(0.0, 1.0).build();
    problem.starts = {{0.0, 0.1, 0.0}};
    problem.goals = {plan.back().pose};
    EXPECT_EQ(validatePlan(problem, {plan}).count(PlanViolationKind::WrongStart), 1u);

    problem.starts = {plan.front().pose};
    for (auto &point : plan)
        point.time += 0.5;
    EXPECT_EQ(validatePlan(problem, {plan}).count(PlanViolationKind::WrongStart), 1u);
}

TEST_F(PlanValidatorTest, MalformedPlansAreReportedNotTrusted)
{
    MultiRobotProblem problem = makeProblem(2);
    const Trajectory plan = PlanBuilder({0.0, 0.0, 0.0}).drive(0.0, 1.0).build();
    problem.starts = {plan.front().pose, {3.0, 0.0, 0.0}};
    problem.goals = {plan.back().pose, {3.0, 0.0, 0.0}};
    EXPECT_EQ(validatePlan(problem, {plan}).count(PlanViolationKind::MalformedPlan), 1u);
    EXPECT_EQ(validatePlan(problem, {plan, Trajectory{}}).count(PlanViolationKind::MalformedPlan), 1u);

    Trajectory backwardsInTime = plan;
    backwardsInTime.back().time = 0.0;
    const PlanValidationReport report = validate(makeProblem(1), {backwardsInTime});
    EXPECT_EQ(report.count(PlanViolationKind::TimeOrder), 1u) << joined(report);

    Trajectory notANumber = plan;
    notANumber.back().pose.x = std::nan("");
    EXPECT_EQ(validate(makeProblem(1), {notANumber}).count(PlanViolationKind::MalformedPlan), 1u);
}

TEST_F(PlanValidatorTest, ReportListsAFewViolationsButCountsAll)
{
    PlanBuilder builder({0.0, 0.0, 0.0});
    for (int i = 0; i < 10; ++i)
        builder.drive(0.0, 2.0);
    PlanValidatorOptions options;
    options.maxReportedViolations = 3;
    MultiRobotProblem problem = makeProblem(1);
    problem.environment.bounds = {-100.0, -100.0, 100.0, 100.0};
    const PlanValidationReport report = validate(problem, {builder.build()}, options);
    EXPECT_EQ(report.count(PlanViolationKind::TooFast), 10u);
    EXPECT_EQ(report.violationCount, 10u);
    EXPECT_EQ(report.violations.size(), 3u);
}
