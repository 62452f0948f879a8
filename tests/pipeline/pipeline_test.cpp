// PuSHR end to end on the paper's eight scenarios: every plan solves, passes the validator, is synchronised
// segment by segment, never drives a robot through a block it is not carrying, survives a JSON round
// trip, and one unperturbed simulated trial of it succeeds.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <utility>

#include <gtest/gtest.h>
#include <ompl/util/Console.h>

#include "ompl_pushr/io/InputError.h"
#include "ompl_pushr/io/PlanJson.h"
#include "ompl_pushr/io/PlanSvg.h"
#include "ompl_pushr/io/ScenarioLoader.h"
#include "ompl_pushr/pipeline/MonteCarloTrials.h"
#include "ompl_pushr/pipeline/PushrPlanner.h"
#include "ompl_pushr/plan/PlanChecker.h"
#include "ompl_pushr/validity/Collision2D.h"
#include "support/TestData.h"

using namespace ompl_pushr;

namespace
{
    const std::vector<std::string> kScenarios = {"ex1", "ex2", "ex3", "ex4", "ex5", "ex6", "ex8", "ex9"};

    std::string scenarioPath(const std::string &stem)
    {
        return ompl_pushr::test::scenarioFile(stem);
    }

    /** Every scenario is loaded and planned once, on first use: CTest runs every test in a process of its
        own, which then plans only the scenario it tests (planning is the expensive part). */
    class PlannedScenarios : public ::testing::TestWithParam<std::string>
    {
    protected:
        static void TearDownTestSuite()
        {
            scenarios_.reset();
            plans_.reset();
        }

        static const Scenario &scenario() { return planned().first; }
        static const Plan &plan() { return planned().second; }

        static std::pair<const Scenario &, const Plan &> planned()
        {
            ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
            if (!scenarios_)
            {
                scenarios_ = std::make_unique<std::map<std::string, Scenario>>();
                plans_ = std::make_unique<std::map<std::string, Plan>>();
            }
            const std::string stem = GetParam();
            if (scenarios_->count(stem) == 0)
            {
                (*scenarios_)[stem] = loadScenario(scenarioPath(stem));
                (*plans_)[stem] = PushrPlanner().plan(scenarios_->at(stem));
            }
            return {scenarios_->at(stem), plans_->at(stem)};
        }

        static std::unique_ptr<std::map<std::string, Scenario>> scenarios_;
        static std::unique_ptr<std::map<std::string, Plan>> plans_;
    };

    std::unique_ptr<std::map<std::string, Scenario>> PlannedScenarios::scenarios_;
    std::unique_ptr<std::map<std::string, Plan>> PlannedScenarios::plans_;

    bool moves(const Trajectory &trajectory)
    {
        return std::any_of(trajectory.begin(), trajectory.end(),
                           [&](const TrajectoryPoint &point)
                           { return distanceXY(point.pose, trajectory.front().pose) > 1e-9; });
    }
}  // namespace

TEST_P(PlannedScenarios, PlansEveryBlockAndPassesTheValidator)
{
    const Plan &p = plan();
    ASSERT_TRUE(p.solved()) << p.message;
    EXPECT_TRUE(p.valid) << (p.violations.empty() ? "" : p.violations.front());
    EXPECT_GT(p.makespan, 0.0);

    // Independently of the planner's own flag.
    const PlanValidationReport report = validatePlan(scenario(), p);
    EXPECT_TRUE(report.valid) << (report.violations.empty() ? "" : report.violations.front());
    EXPECT_EQ(report.violationCount, 0u);

    // Every block is pushed by exactly one robot.
    std::vector<int> pushes(scenario().blockCount(), 0);
    for (const auto &blocks : p.blocksOfRobot)
        for (int block : blocks)
            ++pushes.at(block);
    EXPECT_TRUE(std::all_of(pushes.begin(), pushes.end(), [](int count) { return count == 1; }));
    // Four segments per round: approach, final approach, push, final push.
    EXPECT_EQ(p.segments.size(), 5 * p.rounds.size());
}

TEST_P(PlannedScenarios, PushingRobotsEndWithTheirBlockOnTheGoal)
{
    const Plan &p = plan();
    ASSERT_TRUE(p.solved()) << p.message;
    const Scenario &s = scenario();
    for (const PlanSegment &segment : p.segments)
    {
        if (segment.kind != SegmentKind::FinalPush)
            continue;
        for (std::size_t i = 0; i < p.robotCount(); ++i)
        {
            const int block = p.rounds[segment.round][i];
            if (block < 0)
                continue;
            // At the end of the push the block rides on the bumper, centred on its goal.
            const Pose2 carried =
                s.physics.car.blockOnBumper(poseAtTime(p.trajectories[i], segment.endTime()), s.blocks[block].size);
            EXPECT_LT(distanceXY(carried, s.blocks[block].goal), 0.01) << "robot " << i;
        }
    }
}

TEST_P(PlannedScenarios, NoRobotStartsASegmentBeforeThePreviousOneIsOver)
{
    const Plan &p = plan();
    ASSERT_TRUE(p.solved()) << p.message;
    double boundary = 0.0;
    for (std::size_t k = 0; k < p.segments.size(); ++k)
    {
        const PlanSegment &segment = p.segments[k];
        EXPECT_NEAR(segment.startTime, boundary, 1e-6) << "segment " << k;
        boundary = segment.endTime();
        for (std::size_t i = 0; i < p.robotCount(); ++i)
        {
            // At the end of the segment every robot is at its goal of that segment, and it started it at
            // its start: nobody runs ahead into the next one.
            EXPECT_LT(distanceXY(poseAtTime(p.trajectories[i], segment.startTime), segment.problem.starts[i]), 1e-6);
            EXPECT_LT(distanceXY(poseAtTime(p.trajectories[i], segment.endTime()), segment.problem.goals[i]), 2e-3)
                << "robot " << i << " segment " << k;
        }
    }
    // No motion straddles a segment boundary.
    for (std::size_t i = 0; i < p.robotCount(); ++i)
    {
        const Trajectory &trajectory = p.trajectories[i];
        for (std::size_t j = 0; j + 1 < trajectory.size(); ++j)
            for (const PlanSegment &segment : p.segments)
                EXPECT_FALSE(trajectory[j].time < segment.endTime() - 1e-6 &&
                             trajectory[j + 1].time > segment.endTime() + 1e-6)
                    << "robot " << i << " moves across t = " << segment.endTime();
    }
}

TEST_P(PlannedScenarios, BlocksNeverOverlapARobotThatIsNotCarryingThem)
{
    const Plan &p = plan();
    ASSERT_TRUE(p.solved()) << p.message;
    const Scenario &s = scenario();
    const PushrPlannerParameters parameters;
    // Where each block is during each segment: at its start until its round's push, carried during it
    // (then it is part of the pusher's footprint), at its goal afterwards.
    for (const PlanSegment &segment : p.segments)
    {
        const std::vector<int> &taskOf = p.rounds[segment.round];
        const bool pushing = segment.kind == SegmentKind::Push || segment.kind == SegmentKind::FinalPush;
        for (double t = segment.startTime; t <= segment.endTime() + 1e-9; t += 0.05)
            for (std::size_t b = 0; b < s.blockCount(); ++b)
            {
                const auto pusher = std::find(taskOf.begin(), taskOf.end(), static_cast<int>(b));
                const bool carriedNow = pushing && pusher != taskOf.end();
                bool delivered = false;
                for (unsigned r = 0; r < segment.round; ++r)
                    delivered = delivered || std::find(p.rounds[r].begin(), p.rounds[r].end(), static_cast<int>(b)) !=
                                                 p.rounds[r].end();
                Pose2 blockPose = delivered ? s.blocks[b].goal : s.blocks[b].start;
                std::ptrdiff_t carrier = -1;
                if (carriedNow)
                {
                    carrier = pusher - taskOf.begin();
                    blockPose = s.physics.car.blockOnBumper(poseAtTime(p.trajectories[carrier], t), s.blocks[b].size);
                }
                const OrientedBox box{blockPose.x, blockPose.y, blockPose.yaw, 0.5 * s.blocks[b].size,
                                      0.5 * s.blocks[b].size};
                for (std::size_t i = 0; i < p.robotCount(); ++i)
                {
                    if (static_cast<std::ptrdiff_t>(i) == carrier)
                        continue;
                    const OrientedBox car = Footprint::body(s.physics.car).at(poseAtTime(p.trajectories[i], t));
                    EXPECT_FALSE(overlaps(car, box))
                        << "robot " << i << " overlaps block " << b << " at t = " << t << " (" << toString(segment.kind)
                        << ", round " << segment.round + 1 << ")";
                }
            }
    }
}

TEST_P(PlannedScenarios, JsonRoundTripKeepsAValidPlan)
{
    const Plan &p = plan();
    ASSERT_TRUE(p.solved()) << p.message;
    const Plan read = planFromJson(toJson(p), "round-trip");
    ASSERT_EQ(read.trajectories.size(), p.trajectories.size());
    ASSERT_EQ(read.segments.size(), p.segments.size());
    for (std::size_t i = 0; i < p.trajectories.size(); ++i)
    {
        ASSERT_EQ(read.trajectories[i].size(), p.trajectories[i].size());
        for (std::size_t j = 0; j < p.trajectories[i].size(); ++j)
        {
            EXPECT_EQ(read.trajectories[i][j].time, p.trajectories[i][j].time);
            EXPECT_EQ(read.trajectories[i][j].pose.x, p.trajectories[i][j].pose.x);
            EXPECT_EQ(read.trajectories[i][j].phase, p.trajectories[i][j].phase);
            EXPECT_EQ(read.trajectories[i][j].direction, p.trajectories[i][j].direction);
        }
    }
    EXPECT_EQ(read.rounds, p.rounds);
    EXPECT_TRUE(validatePlan(scenario(), read).valid);
    // The picture names every robot of the scenario.
    const std::string svg = renderPlanSvg(scenario(), p);
    for (const Robot &robot : scenario().robots)
        EXPECT_NE(svg.find(">" + robot.name + "<"), std::string::npos);
}

TEST_P(PlannedScenarios, ValidationCatchesATamperedPlan)
{
    const Plan &p = plan();
    ASSERT_TRUE(p.solved()) << p.message;
    // A robot that jumps sideways mid-plan.
    Plan jumped = p;
    Trajectory &trajectory = jumped.trajectories.front();
    trajectory[trajectory.size() / 2].pose.x += 0.3;
    EXPECT_FALSE(validatePlan(scenario(), jumped).valid);
    // A robot that starts a second later than the plan says: its trajectory no longer starts at t = 0.
    Plan late = p;
    for (TrajectoryPoint &point : late.trajectories.front())
        point.time += 1.0;
    EXPECT_FALSE(validatePlan(scenario(), late).valid);
    // A plan that ends before its makespan.
    Plan truncated = p;
    truncated.makespan += 1.0;
    EXPECT_FALSE(validatePlan(scenario(), truncated).valid);
}

TEST_P(PlannedScenarios, OneUnperturbedSimulatedTrialSucceeds)
{
    const Plan &p = plan();
    ASSERT_TRUE(p.solved()) << p.message;
    MonteCarloOptions options;
    options.trials = 1;
    options.perturbRadius = 0.0;
    const MonteCarloSummary summary = runTrials(p, scenario(), options);
    ASSERT_EQ(summary.results.size(), 1u);
    const TrialMetrics &trial = summary.results.front().metrics;
    EXPECT_TRUE(trial.success) << "collision " << trial.collision << ", timeout " << trial.timeout;
    for (std::size_t b = 0; b < trial.blockErrors.size(); ++b)
        EXPECT_LT(trial.blockErrors[b], 0.1) << "block " << b;
    EXPECT_GT(trial.minDistance, 0.3);
    EXPECT_GE(trial.makespan, 0.5 * p.makespan);
}

INSTANTIATE_TEST_SUITE_P(PaperScenarios, PlannedScenarios, ::testing::ValuesIn(kScenarios),
                         [](const ::testing::TestParamInfo<std::string> &info) { return info.param; });

TEST(PushrPlanner, MoreRobotsThanBlocksLeavesOneIdleRobotParked)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const Scenario scenario = loadScenario(scenarioPath("ex8"));
    ASSERT_GT(scenario.robotCount(), scenario.blockCount());
    const Plan plan = PushrPlanner().plan(scenario);
    ASSERT_TRUE(plan.solved()) << plan.message;
    EXPECT_EQ(plan.rounds.size(), 1u);
    std::size_t idle = 0;
    for (std::size_t i = 0; i < plan.robotCount(); ++i)
        if (plan.blocksOfRobot[i].empty())
        {
            ++idle;
            EXPECT_FALSE(moves(plan.trajectories[i])) << "idle robot " << i << " moves";
            for (const TrajectoryPoint &point : plan.trajectories[i])
                EXPECT_EQ(point.phase, Phase::Wait);
        }
    EXPECT_EQ(idle, scenario.robotCount() - scenario.blockCount());
}

TEST(PushrPlanner, FewerRobotsThanBlocksPlansTwoRoundsWithABackOff)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const Scenario scenario = loadScenario(scenarioPath("ex9"));
    ASSERT_LT(scenario.robotCount(), scenario.blockCount());
    const Plan plan = PushrPlanner().plan(scenario);
    ASSERT_TRUE(plan.solved()) << plan.message;
    ASSERT_EQ(plan.rounds.size(), 2u);
    const SegmentKind order[] = {SegmentKind::Approach, SegmentKind::FinalApproach, SegmentKind::Push,
                                 SegmentKind::FinalPush, SegmentKind::Release};
    ASSERT_EQ(plan.segments.size(), 10u);
    for (std::size_t k = 0; k < plan.segments.size(); ++k)
        EXPECT_EQ(plan.segments[k].kind, order[k % 5]) << "segment " << k;
    // Reverse driving happens only where it is allowed: releasing a delivered block (labelled back-off), and
    // the approach of the second round (the back-off profile).
    for (std::size_t i = 0; i < plan.robotCount(); ++i)
        for (const TrajectoryPoint &point : plan.trajectories[i])
            if (point.direction == Direction::Reverse)
            {
                const auto segment = std::find_if(
                    plan.segments.begin(), plan.segments.end(),
                    [&](const PlanSegment &s) { return point.time >= s.startTime - 1e-9 && point.time < s.endTime(); });
                ASSERT_NE(segment, plan.segments.end());
                if (segment->kind == SegmentKind::Release)
                    EXPECT_EQ(point.phase, Phase::BackOff);
                EXPECT_TRUE(segment->kind == SegmentKind::Release ||
                            (segment->kind == SegmentKind::Approach && segment->round == 1))
                    << "robot " << i << " reverses in " << toString(segment->kind) << " of round "
                    << segment->round + 1;
            }
    for (const PlanSegment &segment : plan.segments)
        for (std::size_t i = 0; i < segment.problem.robotCount(); ++i)
        {
            const bool busy = plan.rounds[segment.round][i] >= 0;
            const bool mayReverse = busy && (segment.kind == SegmentKind::Release ||
                                             (segment.kind == SegmentKind::Approach && segment.round > 0));
            EXPECT_EQ(segment.problem.robots[i].allowReverse, mayReverse)
                << toString(segment.kind) << " of round " << segment.round + 1 << ", robot " << i;
        }
}

TEST(PushrPlanner, ProfilesFollowTheScenariosPhysics)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const Scenario scenario = loadScenario(scenarioPath("ex1"));
    const Plan plan = PushrPlanner().plan(scenario);
    ASSERT_TRUE(plan.solved()) << plan.message;
    // Pushes are planned at the stable limit (0.17 rad with the default physics) minus the 0.02 rad margin.
    ASSERT_EQ(plan.pushSteering.size(), scenario.blockCount());
    for (double steering : plan.pushSteering)
        EXPECT_NEAR(steering, 0.15, 1e-12);
    for (const PlanSegment &segment : plan.segments)
        for (std::size_t i = 0; i < segment.problem.robotCount(); ++i)
        {
            const RobotModel &robot = segment.problem.robots[i];
            const int block = plan.rounds[segment.round][i];
            const bool carrying =
                block >= 0 && (segment.kind == SegmentKind::Push || segment.kind == SegmentKind::FinalPush ||
                               segment.kind == SegmentKind::Release);
            EXPECT_DOUBLE_EQ(robot.maxSteering, carrying ? 0.15 : 0.314);
            EXPECT_DOUBLE_EQ(robot.footprint.front, carrying ? 0.53 : 0.40);  // carrying: 0.38 + 0.03 + 0.1 + 0.02
            EXPECT_EQ(robot.allowReverse, segment.kind == SegmentKind::Release && block >= 0);
        }
    // The approach ends with the bumper 3 cm short of the block face: the rear axle 0.46 m behind the centre.
    const Block &block = scenario.blocks[plan.blocksOfRobot[0].front()];
    const PlanSegment &finalApproach = plan.segments[1];
    ASSERT_EQ(finalApproach.kind, SegmentKind::FinalApproach);
    EXPECT_NEAR(distanceXY(finalApproach.problem.goals[0], block.start), 0.46, 1e-3);
}

TEST(PushrPlanner, PlansForTheScenariosFriction)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    Scenario scenario = loadScenario(scenarioPath("ex1"));
    scenario.physics.contact.bumperFriction = 0.35;
    const Plan plan = PushrPlanner().plan(scenario);
    ASSERT_TRUE(plan.solved()) << plan.message;
    EXPECT_DOUBLE_EQ(plan.physics.contact.bumperFriction, 0.35);
    EXPECT_NEAR(plan.pushSteering.front(), scenario.physics.stableSteeringLimit(0.1) - 0.02, 1e-12);
    EXPECT_GT(plan.pushSteering.front(), 0.2);
    // A friction so low that nothing but a straight push is stable is refused before any search.
    scenario.physics.contact.bumperFriction = 0.02;
    const Plan hopeless = PushrPlanner().plan(scenario);
    EXPECT_EQ(hopeless.status, PlanningStatus::Infeasible);
    EXPECT_NE(hopeless.message.find("control margin"), std::string::npos) << hopeless.message;
}

TEST(PushrPlanner, GivenAssignmentIsUsedWhenAsked)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const Scenario scenario = loadScenario(scenarioPath("ex3"));
    ASSERT_TRUE(scenario.givenAssignment.has_value());
    PushrPlannerParameters parameters;
    parameters.useGivenAssignment = true;
    const Plan plan = PushrPlanner(parameters).plan(scenario);
    EXPECT_EQ(plan.assignmentSource, "given");
    EXPECT_EQ(plan.blocksOfRobot, *scenario.givenAssignment);
    EXPECT_EQ(givenAssignmentRounds(scenario).size(), 1u);
}

TEST(PushrPlanner, RoundRobinForTaskListsWithoutAnAssignment)
{
    Scenario scenario;
    scenario.robots.resize(3);
    scenario.blocks.resize(4);
    const std::vector<std::vector<int>> rounds = givenAssignmentRounds(scenario);
    ASSERT_EQ(rounds.size(), 2u);
    EXPECT_EQ(rounds[0], (std::vector<int>{0, 1, 2}));
    EXPECT_EQ(rounds[1], (std::vector<int>{3, -1, -1}));
}

TEST(PushrPlanner, ImpossibleGoalEndsInfeasibleWithAReason)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    Scenario scenario = loadScenario(scenarioPath("ex1"));
    // A wall across the workspace between the robots and the blocks.
    scenario.boxObstacles.push_back({2.0, 1.5, 0.0, 2.5, 0.05});
    const Plan assigned = PushrPlanner().plan(scenario);
    EXPECT_EQ(assigned.status, PlanningStatus::Infeasible);
    EXPECT_NE(assigned.message.find("task assignment"), std::string::npos) << assigned.message;

    // With the file's assignment the first CL-CBS call is the one to fail, and says so.
    PushrPlannerParameters parameters;
    parameters.useGivenAssignment = true;
    const Plan given = PushrPlanner(parameters).plan(scenario);
    EXPECT_EQ(given.status, PlanningStatus::Infeasible);
    EXPECT_NE(given.message.find("round 1 approach: CL-CBS"), std::string::npos) << given.message;
    EXPECT_TRUE(given.segments.empty());
}

TEST(PushrPlanner, HonoursTheTimeLimitAndTheTerminationCondition)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    const Scenario scenario = loadScenario(scenarioPath("ex3"));
    PushrPlannerParameters parameters;
    parameters.totalTimeLimit = 1e-9;
    const Plan late = PushrPlanner(parameters).plan(scenario);
    EXPECT_EQ(late.status, PlanningStatus::Timeout);
    EXPECT_FALSE(late.message.empty());

    const Plan stopped = PushrPlanner().plan(scenario, ompl::base::plannerAlwaysTerminatingCondition());
    EXPECT_EQ(stopped.status, PlanningStatus::Timeout);
    EXPECT_TRUE(stopped.segments.empty());
}

TEST(PlanJson, FileRoundTripAndErrorsNameTheKey)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const Scenario scenario = loadScenario(scenarioPath("ex4"));
    const Plan plan = PushrPlanner().plan(scenario);
    ASSERT_TRUE(plan.solved()) << plan.message;
    const std::string path = ::testing::TempDir() + "/pipeline_test_plan.json";
    writePlanJson(path, plan);
    const Plan read = readPlanJson(path);
    EXPECT_EQ(read.makespan, plan.makespan);
    EXPECT_TRUE(validatePlan(scenario, read).valid);
    std::remove(path.c_str());

    nlohmann::json broken = toJson(plan);
    broken["segments"][1]["problem"]["robots"][0]["footprint"]["front"] = "long";
    try
    {
        planFromJson(broken, "broken.json");
        FAIL() << "a string footprint was accepted";
    }
    catch (const InputError &error)
    {
        EXPECT_EQ(error.file(), "broken.json");
        EXPECT_EQ(error.key(), "segments[1].problem.robots[0].footprint.front");
    }
    broken = toJson(plan);
    broken["robots"][0]["trajectory"][2]["direction"] = "sideways";
    EXPECT_THROW(planFromJson(broken, "broken.json"), InputError);
    broken = toJson(plan);
    broken["format"] = "something else";
    EXPECT_THROW(planFromJson(broken, "broken.json"), InputError);
    EXPECT_THROW(readPlanJson(::testing::TempDir() + "/no_such_plan.json"), InputError);
}

TEST(MonteCarloTrials, SummaryIsThePapersStatisticsOverSuccessfulTrials)
{
    std::vector<MonteCarloTrial> trials(3);
    trials[0].metrics.success = true;
    trials[0].metrics.makespan = 20.0;
    trials[0].metrics.minDistance = 0.5;
    trials[1].metrics.success = true;
    trials[1].metrics.makespan = 22.0;
    trials[1].metrics.minDistance = 0.7;
    trials[2].metrics.success = false;
    trials[2].metrics.collision = true;
    trials[2].metrics.makespan = 99.0;
    trials[2].metrics.minDistance = 0.01;
    const MonteCarloSummary summary = summarizeTrials(trials);
    EXPECT_EQ(summary.trials, 3u);
    EXPECT_EQ(summary.successes, 2u);
    EXPECT_EQ(summary.collisions, 1u);
    EXPECT_NEAR(summary.successRate, 2.0 / 3.0, 1e-12);
    EXPECT_NEAR(summary.makespanMean, 21.0, 1e-12);
    EXPECT_NEAR(summary.makespanStd, std::sqrt(2.0), 1e-12);
    EXPECT_NEAR(summary.minDistanceMean, 0.6, 1e-12);
}

TEST(MonteCarloTrials, ResultsDoNotDependOnTheNumberOfJobs)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const Scenario scenario = loadScenario(scenarioPath("ex4"));
    const Plan plan = PushrPlanner().plan(scenario);
    ASSERT_TRUE(plan.solved()) << plan.message;
    MonteCarloOptions options;
    options.trials = 4;
    options.seed = 7;
    options.jobs = 1;
    std::size_t calls = 0;
    options.progress = [&](std::size_t finished, std::size_t total)
    {
        ++calls;
        EXPECT_LE(finished, total);
    };
    const MonteCarloSummary sequential = runTrials(plan, scenario, options);
    EXPECT_EQ(calls, 4u);
    options.jobs = 2;
    options.progress = nullptr;
    const MonteCarloSummary parallel = runTrials(plan, scenario, options);
    ASSERT_EQ(sequential.results.size(), parallel.results.size());
    for (std::size_t k = 0; k < sequential.results.size(); ++k)
    {
        EXPECT_EQ(sequential.results[k].seed, parallel.results[k].seed);
        EXPECT_EQ(sequential.results[k].metrics.success, parallel.results[k].metrics.success);
        EXPECT_EQ(sequential.results[k].metrics.makespan, parallel.results[k].metrics.makespan);
        EXPECT_EQ(sequential.results[k].metrics.minDistance, parallel.results[k].metrics.minDistance);
        // The starts really are perturbed, within the radius.
        for (std::size_t i = 0; i < scenario.robotCount(); ++i)
        {
            const double moved = distanceXY(sequential.results[k].starts[i], scenario.robots[i].start);
            EXPECT_GT(moved, 0.0);
            EXPECT_LE(moved, options.perturbRadius + 1e-12);
        }
    }
    EXPECT_NE(trialSeed(7, 0), trialSeed(7, 1));
    EXPECT_NE(trialSeed(7, 0), trialSeed(8, 0));
}
