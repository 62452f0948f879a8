// The ablation study's baselines, registry and aggregation (paper Sec. V-A).
#include <cmath>
#include <numeric>
#include <stdexcept>

#include <gtest/gtest.h>
#include <ompl/util/Console.h>

#include "ompl_pushr/ablation/AblationStudy.h"
#include "ompl_pushr/ablation/AlgorithmRegistry.h"
#include "ompl_pushr/ablation/LocalControlAlgorithm.h"
#include "ompl_pushr/ablation/ManualAssignment.h"
#include "ompl_pushr/ablation/PlanAndTrackAlgorithm.h"
#include "ompl_pushr/assignment/AssignmentRanking.h"
#include "ompl_pushr/io/ScenarioLoader.h"
#include "support/TestData.h"

using namespace ompl_pushr;

namespace
{
    Scenario scenario(const std::string &stem)
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        return loadScenario(test::scenarioFile(stem));
    }

    /** A controller that throws: what a crashing trial looks like to the study. */
    class ThrowingController : public TrialController
    {
    public:
        CarControl computeControl(const Simulator &, std::size_t, double, const std::vector<OtherRobotState> &) override
        {
            throw std::runtime_error("boom");
        }
        bool isFinished() const override { return false; }
    };

    /** A sixth algorithm, as a user adds one: one class, one registration line. */
    class CrashingAlgorithm : public AblationAlgorithm
    {
    public:
        std::string name() const override { return "crash"; }
        std::string label() const override { return "Crash"; }
        std::string description() const override { return "throws in every control period"; }
        PreparedAlgorithm prepare(const Scenario &s, const AlgorithmContext &context) const override
        {
            PreparedAlgorithm prepared;
            std::vector<Pose2> starts;
            for (const Robot &robot : s.robots)
                starts.push_back(robot.start);
            TrialOptions options = context.trial;
            options.timeLimit = 5.0;
            prepared.runner = std::make_shared<const TrialRunner>(
                starts, [](std::size_t) { return std::make_unique<ThrowingController>(); }, s.blocks,
                s.staticEnvironment(), options);
            return prepared;
        }
    };
}  // namespace

TEST(ManualAssignment, IsTheMedianRankedAssignment)
{
    for (const auto &[stem, count] :
         std::vector<std::pair<std::string, std::size_t>>{{"ex1", 2}, {"ex3", 24}, {"ex9", 72}})
    {
        const Scenario s = scenario(stem);
        const std::vector<RankedAssignment> ranking = rankAssignments(s);
        ASSERT_EQ(ranking.size(), count) << stem;
        // Of k assignments the (floor(k/2)+1)-th.
        EXPECT_EQ(manualAssignment(s, ManualAssignment::Median), ranking[count / 2].blocksOfRobot) << stem;
        std::size_t cheaper = 0;
        for (const RankedAssignment &entry : ranking)
            cheaper += entry.cost < ranking[count / 2].cost ? 1 : 0;
        EXPECT_LE(cheaper, count / 2) << stem;
    }
    // ex1's two assignments: the median is the dearer, crossing one; file order is car k -> block k.
    const Scenario ex1 = scenario("ex1");
    EXPECT_EQ(manualAssignment(ex1, ManualAssignment::Median), (std::vector<std::vector<int>>{{1}, {0}}));
    EXPECT_EQ(manualAssignment(ex1, ManualAssignment::FileOrder), (std::vector<std::vector<int>>{{0}, {1}}));
}

TEST(AlgorithmRegistry, HoldsThePapersFiveAndTakesASixth)
{
    AlgorithmRegistry registry = AlgorithmRegistry::standard();
    EXPECT_EQ(registry.names(), (std::vector<std::string>{"lc", "ta-lc", "gp", "gp-ca", "pushr"}));
    registry.add(std::make_shared<CrashingAlgorithm>());
    EXPECT_NE(registry.find("crash"), nullptr);
    EXPECT_THROW(registry.add(std::make_shared<CrashingAlgorithm>()), std::invalid_argument);
    EXPECT_EQ(registry.find("nope"), nullptr);
}

TEST(PlanAndTrackAlgorithm, GpTurnsInterRobotAvoidanceOffAndUsesTheManualAssignment)
{
    const Scenario s = scenario("ex1");
    AlgorithmContext context;
    context.plans = std::make_shared<PlanCache>();
    const AlgorithmRegistry registry = AlgorithmRegistry::standard();
    const PreparedAlgorithm gp = registry.find("gp")->prepare(s, context);
    const PreparedAlgorithm gpca = registry.find("gp-ca")->prepare(s, context);
    const PreparedAlgorithm pushr = registry.find("pushr")->prepare(s, context);
    ASSERT_TRUE(gp.runner && gpca.runner && pushr.runner) << gp.failure << gpca.failure << pushr.failure;
    EXPECT_EQ(gp.runner->getOptions().mpc.collisionWeight, 0.0);
    EXPECT_EQ(gpca.runner->getOptions().mpc.collisionWeight, MPCParameters{}.collisionWeight);
    EXPECT_GT(gpca.runner->getOptions().mpc.collisionWeight, 0.0);
    // GP and GP-CA track one plan of the median assignment; PuSHR ECBS-TA's.
    EXPECT_EQ(gp.plan, gpca.plan);
    EXPECT_EQ(gp.plan->blocksOfRobot, manualAssignment(s, ManualAssignment::Median));
    EXPECT_EQ(pushr.plan->blocksOfRobot,
              optimalAssignment(s, context.planner.assignment, ompl::base::plannerNonTerminatingCondition()));
    EXPECT_NE(pushr.plan->blocksOfRobot, gp.plan->blocksOfRobot);
    const TrialMetrics gpRun = gp.runner->run(1), gpcaRun = gpca.runner->run(1);
    EXPECT_TRUE(gpRun.success);
    EXPECT_TRUE(gpcaRun.success);
}

TEST(PlanAndTrackAlgorithm, EveryAlgorithmHasTheSameTimeBudgetPerRound)
{
    // The original autotest's rule for every system: a trial may take 50 s per assignment round. A plan
    // longer than the budget fails as a timeout; with no common budget the plan's own makespan rules.
    const Scenario s = scenario("ex1");
    const AlgorithmRegistry registry = AlgorithmRegistry::standard();
    AlgorithmContext context;
    context.plans = std::make_shared<PlanCache>();
    for (const char *name : {"pushr", "gp-ca", "gp", "ta-lc", "lc"})
    {
        const PreparedAlgorithm prepared = registry.find(name)->prepare(s, context);
        ASSERT_TRUE(prepared.runner) << name << ": " << prepared.failure;
        EXPECT_DOUBLE_EQ(prepared.runner->getOptions().timeLimit, 50.0) << name;
    }
    const PreparedAlgorithm pushr = registry.find("pushr")->prepare(s, context);
    ASSERT_GT(pushr.plan->makespan, 15.0);
    EXPECT_TRUE(pushr.runner->run(1).success);

    context.timePerRound = 15.0;
    const PreparedAlgorithm hurried = registry.find("pushr")->prepare(s, context);
    const TrialMetrics late = hurried.runner->run(1);
    EXPECT_FALSE(late.success);
    EXPECT_TRUE(late.timeout);

    context.timePerRound = 0.0;
    const PreparedAlgorithm own = registry.find("pushr")->prepare(s, context);
    EXPECT_DOUBLE_EQ(own.runner->getOptions().timeLimit, 0.0);  // the plan's makespan plus slack
    EXPECT_TRUE(own.runner->run(1).success);
    EXPECT_DOUBLE_EQ(registry.find("lc")->prepare(s, context).runner->getOptions().timeLimit, 50.0);
}

TEST(AblationStudy, ATrialThatRunsOutOfTimeFailsEvenWithTheBlocksDelivered)
{
    // PuSHR on S2.a delivers its last block about half a second before its plan ends; a budget between
    // the two leaves a car driving when the time is up. The simulator calls the trial a success with a
    // timeout; the study counts it as failed, as the protocol says.
    const Scenario s = scenario("ex1");
    AblationOptions options;
    options.trials = 1;
    options.perturbRadius = 0.0;
    options.context.plans = std::make_shared<PlanCache>();
    const AblationAlgorithmPtr pushr = AlgorithmRegistry::standard().find("pushr");
    const AblationRun relaxed = runAblation({s}, {pushr}, options);
    ASSERT_EQ(relaxed.trials.size(), 1u);
    ASSERT_TRUE(relaxed.trials[0].success) << relaxed.trials[0].message;
    const double lastBlock = relaxed.trials[0].makespan;
    const double planEnd = relaxed.prepared.at({s.name, "pushr"}).plan->makespan;
    ASSERT_LT(lastBlock + 0.2, planEnd);

    options.context.timePerRound = 0.5 * (lastBlock + planEnd);
    const AblationRun hurried = runAblation({s}, {pushr}, options);
    const AblationTrial &trial = hurried.trials.at(0);
    EXPECT_TRUE(trial.timeout);
    EXPECT_FALSE(trial.success);
    EXPECT_LE(trial.worstBlockError, kBlockGoalTolerance);  // the blocks were in place
    EXPECT_EQ(summarizeAblation(hurried.trials, {s.name}, {"pushr"}).front().summary.successes, 0u);
}

TEST(LocalControlAlgorithm, TaLcDeliversATwoRobotScenarioWithoutAPlan)
{
    const Scenario s = scenario("ex1");
    AlgorithmContext context;
    const PreparedAlgorithm talc = AlgorithmRegistry::standard().find("ta-lc")->prepare(s, context);
    const PreparedAlgorithm lc = AlgorithmRegistry::standard().find("lc")->prepare(s, context);
    ASSERT_TRUE(talc.runner && lc.runner) << talc.failure << lc.failure;
    // No global plan anywhere: the runner drives the robots with local controllers only.
    EXPECT_EQ(talc.plan, nullptr);
    EXPECT_TRUE(talc.runner->getPlans().empty());
    EXPECT_EQ(lc.plan, nullptr);
    EXPECT_EQ(talc.blocksOfRobot, (std::vector<std::vector<int>>{{0}, {1}}));
    EXPECT_EQ(lc.blocksOfRobot, (std::vector<std::vector<int>>{{1}, {0}}));
    EXPECT_DOUBLE_EQ(talc.runner->getOptions().timeLimit, context.timePerRound);
    const TrialMetrics metrics = talc.runner->run(perturbStarts(talc.runner->planStarts(), 0.05, 0.0, 7), 7);
    EXPECT_TRUE(metrics.success) << "collision " << metrics.collision << ", timeout " << metrics.timeout;
    EXPECT_FALSE(metrics.timeout);
    EXPECT_LT(metrics.makespan, context.timePerRound);
    for (double error : metrics.blockErrors)
        EXPECT_LE(error, kBlockGoalTolerance);
}

TEST(LocalController, PushesOnlyInsideTheStableSet)
{
    const Scenario s = scenario("ex1");
    AlgorithmContext context;
    LocalController controller(context.local, s.physics, s.staticEnvironment(), s.blocks, {0});
    Simulator world(SimulatorParameters{}, 0);
    // The car stands with block 0 on its bumper: it pushes, and never steers beyond the stable limit.
    const Pose2 car = s.physics.car.contactPose(s.blocks[0].start, s.blocks[0].size);
    world.addCar(car);
    for (const Block &block : s.blocks)
        world.addBlock(block.start, block.size);
    const double limit = s.physics.stableSteeringLimit(s.blocks[0].size);
    bool pushed = false;
    for (int step = 0; step < 1200 && !controller.isFinished(); ++step)
    {
        const CarControl control = controller.computeControl(world, 0, world.time(), {});
        if (controller.phase() == LocalPhase::Push)
        {
            pushed = true;
            EXPECT_LE(std::fabs(control.steering), limit + 1e-12);
            EXPECT_GE(control.speed, 0.0);
        }
        world.step({control});
    }
    EXPECT_TRUE(pushed);
    EXPECT_TRUE(controller.isFinished());
    EXPECT_LE(distanceXY(world.blockPose(0), s.blocks[0].goal), kBlockGoalTolerance);
    EXPECT_EQ(distanceXY(world.blockPose(1), s.blocks[1].start), 0.0);  // the other block untouched
}

TEST(LocalController, ReachesABlockWhoseAxisLiesFarToTheSide)
{
    // S2.a's median assignment sends the car starting at (4, 0) to block 0 at (1, 4), whose pushing axis lies
    // 3 m to its side. Alone, with no other robot, the controller used to arrive beside the pre-goal at the
    // wrong heading, with the pre-goal inside its turning circle, and stand there for good (LC: 0.00 on S2.a).
    const Scenario s = scenario("ex1");
    AlgorithmContext context;
    LocalController controller(context.local, s.physics, s.staticEnvironment(), s.blocks, {0});
    Simulator world(SimulatorParameters{}, 0);
    world.addCar(Pose2{4.0, 0.0, M_PI_2});
    for (const Block &block : s.blocks)
        world.addBlock(block.start, block.size);
    bool pushed = false;
    while (world.time() < 50.0 && !controller.isFinished())
    {
        const CarControl control = controller.computeControl(world, 0, world.time(), {});
        pushed = pushed || controller.phase() == LocalPhase::Push;
        world.step({control});
    }
    EXPECT_TRUE(pushed);
    EXPECT_EQ(controller.phase(), LocalPhase::Done);
    EXPECT_FALSE(controller.isStalled());
    EXPECT_LE(distanceXY(world.blockPose(0), s.blocks[0].goal), kBlockGoalTolerance);
    EXPECT_EQ(distanceXY(world.blockPose(1), s.blocks[1].start), 0.0);  // the other block untouched
}

TEST(AblationStudy, AggregatesTheTrialsItRanAndDoesNotDependOnJobsOrShards)
{
    const std::vector<Scenario> scenarios = {scenario("ex1")};
    AlgorithmRegistry registry = AlgorithmRegistry::standard();
    registry.add(std::make_shared<CrashingAlgorithm>());
    const std::vector<AblationAlgorithmPtr> algorithms = {registry.find("gp"), registry.find("ta-lc"),
                                                          registry.find("crash")};
    AblationOptions options;
    options.trials = 3;
    options.seed = 11;
    options.context.plans = std::make_shared<PlanCache>();
    const AblationRun single = runAblation(scenarios, algorithms, options);
    ASSERT_EQ(single.trials.size(), 9u);

    const std::vector<AblationCell> cells = summarizeAblation(single.trials, {"ex1"}, {"gp", "ta-lc", "crash"});
    ASSERT_EQ(cells.size(), 3u);
    for (std::size_t a = 0; a < 3; ++a)
    {
        // Recomputed by hand from the trials of the cell.
        std::vector<double> makespans, distances;
        std::size_t successes = 0, crashes = 0;
        for (std::size_t k = 0; k < 3; ++k)
        {
            const AblationTrial &t = single.trials[a * 3 + k];
            EXPECT_EQ(t.trial, k);
            EXPECT_EQ(t.seed, ablationTrialSeed(11, "ex1", cells[a].algorithm, k));
            crashes += t.crashed ? 1 : 0;
            if (t.success)
            {
                ++successes;
                makespans.push_back(t.makespan);
                distances.push_back(t.minDistance);
            }
        }
        const MonteCarloSummary &summary = cells[a].summary;
        EXPECT_EQ(summary.trials, 3u);
        EXPECT_EQ(summary.successes, successes);
        EXPECT_DOUBLE_EQ(summary.successRate, successes / 3.0);
        EXPECT_EQ(cells[a].crashes, crashes);
        if (successes >= 2)
        {
            const double mean = std::accumulate(makespans.begin(), makespans.end(), 0.0) / successes;
            double squares = 0.0;
            for (double m : makespans)
                squares += (m - mean) * (m - mean);
            EXPECT_NEAR(summary.makespanMean, mean, 1e-12);
            EXPECT_NEAR(summary.makespanStd, std::sqrt(squares / (successes - 1)), 1e-12);
            EXPECT_NEAR(summary.minDistanceMean, std::accumulate(distances.begin(), distances.end(), 0.0) / successes,
                        1e-12);
        }
    }
    EXPECT_EQ(cells[0].summary.successes, 3u);  // GP on S2.a
    EXPECT_EQ(cells[2].crashes, 3u);            // every crashing trial failed, and the study went on
    EXPECT_EQ(cells[2].summary.successes, 0u);

    // The same trials with two threads, and as two shards.
    options.jobs = 2;
    const AblationRun parallel = runAblation(scenarios, algorithms, options);
    options.jobs = 1;
    options.shardCount = 2;
    std::vector<AblationTrial> merged;
    for (std::size_t shard = 0; shard < 2; ++shard)
    {
        options.shardIndex = shard;
        for (const AblationTrial &t : runAblation(scenarios, algorithms, options).trials)
            merged.push_back(t);
    }
    ASSERT_EQ(merged.size(), 9u);
    const std::vector<const std::vector<AblationTrial> *> reruns = {&parallel.trials, &merged};
    for (const std::vector<AblationTrial> *other : reruns)
    {
        const std::vector<AblationCell> again = summarizeAblation(*other, {"ex1"}, {"gp", "ta-lc", "crash"});
        for (std::size_t a = 0; a < 3; ++a)
        {
            EXPECT_EQ(again[a].summary.successes, cells[a].summary.successes);
            EXPECT_EQ(std::isnan(again[a].summary.makespanMean), std::isnan(cells[a].summary.makespanMean));
            if (!std::isnan(cells[a].summary.makespanMean))
            {
                EXPECT_EQ(again[a].summary.makespanMean, cells[a].summary.makespanMean);
                EXPECT_EQ(again[a].summary.minDistanceStd, cells[a].summary.minDistanceStd);
            }
        }
    }
    options.shardIndex = 2;
    EXPECT_THROW(runAblation(scenarios, algorithms, options), std::invalid_argument);
}
