// The fake cars alone, and the bridge's core driving them through ex1 without ROS: the same loop the ROS
// integration test runs, with the message rates of the real system (poses at 20 Hz, MPC at 50 Hz).
#include <cmath>

#include <gtest/gtest.h>

#include "ompl_pushr/hw_bridge/BridgeCore.h"
#include "ompl_pushr/hw_bridge/FakeFleet.h"
#include "ompl_pushr/io/ScenarioLoader.h"
#include "ompl_pushr/pipeline/PushrPlanner.h"
#include "support/TestData.h"

namespace ompl_pushr
{
    namespace
    {
        Scenario oneCar()
        {
            Scenario scenario;
            scenario.name = "one-car";
            scenario.bounds = {0.0, 0.0, 4.0, 4.0};
            scenario.robots = {{"car1", {1.0, 1.0, 0.0}}};
            return scenario;
        }

        /** Whether the perturbed starts of \e settings lie inside the scenario's workspace. */
        bool startsInside(const Scenario &scenario, const FakeFleetSettings &settings)
        {
            for (const Pose2 &start : fakeFleetStarts(scenario, settings))
                if (!scenario.bounds.contains(start.x, start.y))
                    return false;
            return true;
        }
    }  // namespace

    TEST(FakeFleet, DropsACommandAfterTheMuxTimeout)
    {
        const Scenario scenario = oneCar();
        FakeFleetSettings settings;
        FakeFleet fleet(scenario, fakeFleetStarts(scenario, settings), scenario.physics, settings);
        fleet.start(100.0);
        fleet.command(0, {0.4, 0.0}, 100.0);
        fleet.advanceTo(100.1);
        EXPECT_NEAR(fleet.time(), 100.1, 1e-9);
        EXPECT_NEAR(fleet.simulator().carPose(0).x, 1.04, 1e-6);
        // No new command: the car goes on until the command is 0.2 s old, then stops.
        fleet.advanceTo(101.0);
        EXPECT_NEAR(fleet.simulator().carPose(0).x, 1.0 + 0.4 * 0.21, 1e-6);
        EXPECT_EQ(fleet.simulator().appliedControl(0).speed, 0.0);
    }

    TEST(FakeFleet, AdvancesInWholePeriodsOnly)
    {
        const Scenario scenario = oneCar();
        FakeFleetSettings settings;
        FakeFleet fleet(scenario, fakeFleetStarts(scenario, settings), scenario.physics, settings);
        fleet.advanceTo(5.0);
        EXPECT_FALSE(fleet.started());
        fleet.start(0.0);
        fleet.command(0, {0.4, 0.0}, 0.0);
        fleet.advanceTo(0.025);
        EXPECT_NEAR(fleet.time(), 0.02, 1e-12);
        fleet.command(0, {std::nan(""), 0.0}, 0.02);  // a broken command counts as zero
        fleet.advanceTo(0.1);
        EXPECT_NEAR(fleet.simulator().carPose(0).x, 1.008, 1e-9);
    }

    TEST(FakeFleet, StartsArePerturbedWithinTheRadius)
    {
        const Scenario scenario = loadScenario(test::scenarioFile("ex1"));
        FakeFleetSettings settings;
        settings.startPerturbation = 0.05;
        settings.seed = 7;
        const std::vector<Pose2> starts = fakeFleetStarts(scenario, settings);
        ASSERT_EQ(starts.size(), 2u);
        for (std::size_t i = 0; i < starts.size(); ++i)
        {
            EXPECT_LE(distanceXY(starts[i], scenario.robots[i].start), 0.05);
            EXPECT_GT(distanceXY(starts[i], scenario.robots[i].start), 0.0);
        }
        EXPECT_EQ(starts[0].x, fakeFleetStarts(scenario, settings)[0].x) << "seeded";
    }

    /** The bridge core and the fake fleet, coupled as the ROS nodes couple them, at the real rates. */
    struct ClosedLoop
    {
        BridgeConfig config;
        Scenario scenario;
        std::unique_ptr<BridgeCore> core;
        std::unique_ptr<FakeFleet> fleet;

        explicit ClosedLoop(const std::string &stem)
        {
            scenario = loadScenario(test::scenarioFile(stem));
            for (const Robot &robot : scenario.robots)
                config.cars.push_back({robot.name, "/" + robot.name + "/car_pose", "/" + robot.name + "/cmd", 0.0});
            MPCParameters mpc = config.mpc;
            mpc.physics = scenario.physics;
            for (const Block &block : scenario.blocks)
                mpc.blockSize = block.size;
            core = std::make_unique<BridgeCore>(config, mpc, scenario.staticEnvironment());
            fleet = std::make_unique<FakeFleet>(scenario, fakeFleetStarts(scenario, config.fake), scenario.physics,
                                                config.fake);
        }

        /** Runs until the bridge ends (or \e limit seconds); poses at 20 Hz, ticks at 50 Hz, in integer ms; the
            start trigger comes once the bridge waits for it. */
        void run(double limit)
        {
            fleet->start(0.0);
            bool triggered = false;
            for (long ms = 0; ms <= static_cast<long>(limit * 1000.0); ++ms)
            {
                const double now = ms / 1000.0;
                fleet->advanceTo(now);
                if (ms % 50 == 0)
                    for (std::size_t i = 0; i < scenario.robotCount(); ++i)
                        core->onPose(i, fleet->simulator().carPose(i), now, now);
                if (ms % 20 == 0)
                {
                    const std::vector<CarControl> &commands = core->tick(now);
                    for (std::size_t i = 0; i < commands.size(); ++i)
                        fleet->command(i, commands[i], now);
                    if (core->state() == BridgeState::Finished || core->state() == BridgeState::Aborted)
                        return;
                    if (core->state() == BridgeState::WaitingForStart && !triggered)
                    {
                        core->onStart();
                        triggered = true;
                    }
                }
            }
        }
    };

    TEST(BridgeLoop, Ex1PlanFromFileDeliversBothBlocks)
    {
        ClosedLoop loop("ex1");
        const Plan plan = PushrPlanner().plan(loop.scenario);
        ASSERT_TRUE(plan.solved()) << plan.message;
        loop.core->setPlans(plan.trajectories);
        loop.run(plan.makespan + 30.0);
        ASSERT_EQ(loop.core->state(), BridgeState::Finished) << loop.core->message();
        for (double error : loop.fleet->blockErrors())
            EXPECT_LE(error, kBlockGoalTolerance);
        EXPECT_FALSE(loop.fleet->simulator().hasCollision());
        EXPECT_LT(loop.core->scheduleTime(), plan.makespan + 5.0);
    }

    TEST(BridgeLoop, Ex1PlannedFromPerturbedPosesDeliversBothBlocks)
    {
        ClosedLoop loop("ex1");
        loop.config.fake.startPerturbation = 0.05;
        // ex1's cars start on the workspace's border, and the planner takes no start outside it: the first seed
        // whose perturbed starts stay inside.
        for (loop.config.fake.seed = 1; !startsInside(loop.scenario, loop.config.fake); ++loop.config.fake.seed)
            ASSERT_LT(loop.config.fake.seed, 100u);
        loop.fleet = std::make_unique<FakeFleet>(loop.scenario, fakeFleetStarts(loop.scenario, loop.config.fake),
                                                 loop.scenario.physics, loop.config.fake);
        std::vector<Pose2> plannedFrom;
        loop.core->setPlanner(
            [&](const std::vector<Pose2> &starts)
            {
                plannedFrom = starts;
                Scenario scenario = loop.scenario;
                for (std::size_t i = 0; i < starts.size(); ++i)
                    scenario.robots[i].start = starts[i];
                const Plan plan = PushrPlanner().plan(scenario);
                if (!plan.solved())
                    throw std::runtime_error(plan.message);
                return plan.trajectories;
            });
        loop.run(120.0);
        ASSERT_EQ(loop.core->state(), BridgeState::Finished) << loop.core->message();
        ASSERT_EQ(plannedFrom.size(), 2u);
        EXPECT_DOUBLE_EQ(plannedFrom[0].x, fakeFleetStarts(loop.scenario, loop.config.fake)[0].x);
        for (double error : loop.fleet->blockErrors())
            EXPECT_LE(error, kBlockGoalTolerance);
        EXPECT_FALSE(loop.fleet->simulator().hasCollision());
    }
}  // namespace ompl_pushr
