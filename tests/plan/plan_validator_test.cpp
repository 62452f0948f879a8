// PlanValidator: hand-made plans whose verdict is known, one per kind of defect, and proofs that the
// continuous check lets no contact hide between samples.
#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>
#include <ompl/util/Console.h>

#include "ompl_pushr/plan/Plan.h"
#include "ompl_pushr/plan/PlanValidator.h"
#include "ompl_pushr/validity/Collision2D.h"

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
    PlanValidatorOptions farSighted;
    farSighted.clearanceHorizon = 10.0;
    const PlanValidationReport report = validate(makeProblem(2), {first, second}, farSighted);
    EXPECT_TRUE(report.valid) << joined(report);
    EXPECT_EQ(report.violationCount, 0u);
    // The robots start 5 m apart and only drift closer; their footprints stay more than a metre apart.
    EXPECT_LT(report.minRobotDistance, 5.0);
    EXPECT_GT(report.minRobotDistance, 1.0);
    // Beyond the default horizon of 1 m nobody is measured.
    EXPECT_EQ(validate(makeProblem(2), {first, second}).minRobotDistance, std::numeric_limits<double>::infinity());
}

TEST_F(PlanValidatorTest, MinimumDistanceIsTheClosestFootprintApproach)
{
    // Two parallel robots 1.5 m apart: their 0.35 m wide footprints are 1.15 m apart all the way.
    const Trajectory first = PlanBuilder({0.0, 0.0, 0.0}).drive(0.0, 1.0).drive(0.0, 1.0).build();
    const Trajectory second = PlanBuilder({0.0, 1.5, 0.0}).drive(0.0, 1.0).drive(0.0, 1.0).build();
    PlanValidatorOptions options;
    options.clearanceHorizon = 2.0;
    const PlanValidationReport report = validate(makeProblem(2), {first, second}, options);
    EXPECT_TRUE(report.valid) << joined(report);
    EXPECT_NEAR(report.minRobotDistance, 1.15, 1e-6);

    // Two robots whose footprints pass each other's corner 3 cm apart at the closest, mid-step: measured to
    // within the clearance resolution, although neither step end is that close.
    const Trajectory across = PlanBuilder({0.0, -1.0, M_PI / 2.0}).drive(0.0, 1.0).drive(0.0, 1.0).build();
    const Trajectory still = PlanBuilder({0.175 + 0.03 + 0.1, 0.0, 0.0}).wait(2).build();
    const PlanValidationReport passing = validate(makeProblem(2), {across, still});
    EXPECT_TRUE(passing.valid) << joined(passing);
    EXPECT_GE(passing.minRobotDistance, 0.03 - 1e-6);
    EXPECT_LE(passing.minRobotDistance, 0.03 + PlanValidatorOptions().clearanceResolution);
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
    // The fronts (0.4 m ahead of the axles, 1 m apart) meet after 0.1 s of closing at 2 m/s.
    ASSERT_EQ(report.details.size(), 1u);
    EXPECT_NEAR(report.details.front().time, 0.1, 1e-3);
    EXPECT_EQ(report.details.front().robot, 0);
    EXPECT_EQ(report.details.front().otherRobot, 1);
}

TEST_F(PlanValidatorTest, CornerClipOfThirtyMillisecondsBetweenSamplesIsCaught)
{
    // Robot 0 drives -x and robot 1 +y, both at 0.8 m/s: robot 1's back-right footprint corner clips robot
    // 0's front-right corner by at most 1.2 x 1.2 cm, from t = 0.510 s to t = 0.540 s, strictly between the
    // 0.05 s samples of a sampling validator (0.50 and 0.55) and far from both step ends.
    const Trajectory first = PlanBuilder({0.983, 0.0, M_PI}).drive(0.0, 0.8).build();
    const Trajectory second = PlanBuilder({0.0, -0.157, M_PI / 2.0}).drive(0.0, 0.8).build();
    for (const double time : {0.0, 0.5, 0.55, 1.0})
        EXPECT_FALSE(footprintsOverlap(Footprint::mushrCar(), poseAtTime(first, time), Footprint::mushrCar(),
                                       poseAtTime(second, time)))
            << "t = " << time;
    EXPECT_TRUE(footprintsOverlap(Footprint::mushrCar(), poseAtTime(first, 0.525), Footprint::mushrCar(),
                                  poseAtTime(second, 0.525)));
    const PlanValidationReport report = validate(makeProblem(2), {first, second});
    EXPECT_EQ(report.count(PlanViolationKind::RobotOverlap), 1u) << joined(report);
    EXPECT_EQ(report.violationCount, 1u) << joined(report);
    ASSERT_EQ(report.details.size(), 1u);
    EXPECT_GE(report.details.front().time, 0.509);
    EXPECT_LE(report.details.front().time, 0.512);

    // Started 2.97 cm further away, robot 0 lets the corners pass 4.0 mm apart at the closest: valid, and
    // the distance is measured.
    const Trajectory shifted = PlanBuilder({1.0127, 0.0, M_PI}).drive(0.0, 0.8).build();
    const PlanValidationReport clear = validate(makeProblem(2), {shifted, second});
    EXPECT_TRUE(clear.valid) << joined(clear);
    EXPECT_GE(clear.minRobotDistance, 0.00403 - 1e-4);
    EXPECT_LE(clear.minRobotDistance, 0.00403 + PlanValidatorOptions().clearanceResolution);
}

TEST_F(PlanValidatorTest, NoOverlapHidesBetweenQueriesOnRandomArcs)
{
    // Random pairs of one-step arcs, judged by dense sampling with the planners' own 2-D geometry (an
    // independent engine): every pair that overlaps at some sample is reported, and every reported pair
    // comes within the contact tolerance at some instant.
    std::mt19937 random(7);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    int overlapping = 0;
    for (int trial = 0; trial < 120; ++trial)
    {
        const Pose2 startA{unit(random), unit(random), M_PI * unit(random)};
        const Pose2 startB{unit(random) + 0.8, unit(random), M_PI * unit(random)};
        const Trajectory a = PlanBuilder(startA).drive(unit(random), 0.9 + 0.1 * unit(random)).build();
        const Trajectory b = PlanBuilder(startB).drive(unit(random), -0.9 - 0.1 * unit(random)).build();
        double closest = std::numeric_limits<double>::infinity();
        for (int k = 0; k <= 5000; ++k)
        {
            const double time = k / 5000.0;
            closest = std::min(closest, footprintDistance(Footprint::mushrCar(), poseAtTime(a, time),
                                                          Footprint::mushrCar(), poseAtTime(b, time)));
        }
        const PlanValidationReport report = validate(makeProblem(2), {a, b});
        const bool reported = report.count(PlanViolationKind::RobotOverlap) > 0;
        if (closest <= 0.0)
        {
            ++overlapping;
            EXPECT_TRUE(reported) << "trial " << trial << ": overlap missed";
        }
        if (reported)
            EXPECT_LE(closest, PlanValidatorOptions().contactTolerance + 5e-4) << "trial " << trial;
        else
            EXPECT_NEAR(std::min(report.minRobotDistance, 1.0), std::min(closest, 1.0),
                        PlanValidatorOptions().clearanceResolution + 1e-4)
                << "trial " << trial;
    }
    EXPECT_GT(overlapping, 15);  // the trials do exercise contacts
}

TEST_F(PlanValidatorTest, LongContactAcrossBroadphaseWindowsIsOneViolation)
{
    // Two robots driving side by side, overlapping by 5 cm for 6 s, with 0.5 s broadphase windows.
    PlanBuilder left({0.0, 0.0, 0.0});
    PlanBuilder right({0.0, 0.30, 0.0});
    for (int i = 0; i < 6; ++i)
    {
        left.drive(0.0, 1.0);
        right.drive(0.0, 1.0);
    }
    PlanValidatorOptions options;
    options.broadphaseWindow = 0.5;
    const PlanValidationReport report = validate(makeProblem(2), {left.build(), right.build()}, options);
    EXPECT_EQ(report.count(PlanViolationKind::RobotOverlap), 1u) << joined(report);
    EXPECT_EQ(report.violationCount, 1u) << joined(report);
}

TEST_F(PlanValidatorTest, ViolationsComeInTimeOrder)
{
    // A too tight turn at t = 2 and a teleport at t = 0 of another robot: the teleport is reported first.
    const Trajectory tight = PlanBuilder({0.0, 0.0, 0.0}).drive(0.0, 1.0).drive(0.0, 1.0).drive(1.0 / 0.8, 1.0).build();
    const Trajectory fast = PlanBuilder({0.0, 5.0, 0.0}).drive(0.0, 3.0).wait(2).build();
    const PlanValidationReport report = validate(makeProblem(2), {tight, fast});
    ASSERT_EQ(report.details.size(), 2u) << joined(report);
    EXPECT_EQ(report.details[0].kind, PlanViolationKind::TooFast);
    EXPECT_EQ(report.details[0].robot, 1);
    EXPECT_EQ(report.details[1].kind, PlanViolationKind::TooTightTurn);
    EXPECT_NEAR(report.details[1].time, 2.0, 1e-9);
    EXPECT_EQ(report.violations[0], report.details[0].describe());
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
    EXPECT_NE(joined(report).find("circle obstacle 0"), std::string::npos) << joined(report);
    // Reported when it begins, which dense sampling with the planners' 2-D geometry confirms.
    ASSERT_EQ(report.details.size(), 1u);
    double firstContact = 1.0;
    for (int k = 10000; k >= 0; --k)
        if (footprintCollides(Footprint::mushrCar(), poseAtTime(plan, k / 10000.0), problem.environment))
            firstContact = k / 10000.0;
    EXPECT_GT(firstContact, 0.0);
    EXPECT_LT(firstContact, 1.0);
    EXPECT_NEAR(report.details.front().time, firstContact, 2e-4);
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
    // The front reaches the edge after 0.9 s, found exactly.
    EXPECT_NE(joined(footprintPolicy).find("t = 0.900"), std::string::npos) << joined(footprintPolicy);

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
