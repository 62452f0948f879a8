// The bridge's safety state machine and shared schedule, driven period by period without ROS.
#include <cmath>

#include <gtest/gtest.h>

#include "control/TestPlans.h"
#include "ompl_pushr/hw_bridge/BridgeCore.h"

namespace ompl_pushr
{
    namespace
    {
        constexpr double kPeriod = 0.02;  // 50 Hz

        BridgeConfig twoCars()
        {
            BridgeConfig config;
            config.cars = {{"car1", "/car1/car_pose", "/car1/cmd", 0.0}, {"car2", "/car2/car_pose", "/car2/cmd", 0.0}};
            return config;
        }

        Environment openArena()
        {
            Environment environment;
            environment.bounds = {-10.0, -10.0, 10.0, 10.0};
            return environment;
        }

        /** Two cars 2 m apart, each driving 4 m straight ahead along +x from t = 0. */
        std::vector<Trajectory> straightPlans()
        {
            const auto steps = test::repeat(test::forward(), 20);
            return {test::makePlan({0.0, 0.0, 0.0}, steps), test::makePlan({0.0, 2.0, 0.0}, steps)};
        }

        bool allZero(const std::vector<CarControl> &commands)
        {
            for (const CarControl &c : commands)
                if (c.speed != 0.0 || c.steering != 0.0)
                    return false;
            return !commands.empty();
        }

        /** A bridge whose cars are simulated here: each period the cars move by their last command and their
            poses are reported (unless muted), then the bridge ticks. */
        class BridgeHarness
        {
        public:
            explicit BridgeHarness(BridgeConfig config = twoCars())
                : config_(std::move(config)), core_(config_, config_.mpc, openArena())
            {
                for (const Trajectory &plan : straightPlans())
                    cars_.push_back(plan.front().pose);
                muted_.assign(cars_.size(), false);
                last_.assign(cars_.size(), CarControl{});
            }

            BridgeCore &core() { return core_; }
            std::vector<Pose2> &cars() { return cars_; }
            double now() const { return static_cast<double>(period_) * kPeriod; }
            long period() const { return period_; }

            void mute(std::size_t car, bool muted) { muted_[car] = muted; }

            /** The start trigger, after a first period has brought every pose if none has come yet. */
            void start()
            {
                if (core_.state() == BridgeState::WaitingForPoses)
                    step();
                core_.onStart();
            }

            /** One control period: the cars move, report, and the bridge ticks at the period's end. */
            const std::vector<CarControl> &step()
            {
                ++period_;
                for (std::size_t i = 0; i < cars_.size(); ++i)
                {
                    cars_[i] = integrateControl(cars_[i], last_[i], kPeriod, kMushrWheelbase);
                    if (!muted_[i])
                        core_.onPose(i, cars_[i], now(), now());
                }
                const std::vector<CarControl> &commands = core_.tick(now());
                for (std::size_t i = 0; i < cars_.size(); ++i)
                    last_[i] = i < commands.size() ? commands[i] : CarControl{};
                return commands;
            }

            void run(int periods)
            {
                for (int k = 0; k < periods; ++k)
                    step();
            }

        private:
            BridgeConfig config_;
            BridgeCore core_;
            std::vector<Pose2> cars_;
            std::vector<bool> muted_;
            std::vector<CarControl> last_;
            long period_{0};
        };
    }  // namespace

    TEST(BridgeCore, PublishesNothingBeforeEveryPoseHasArrived)
    {
        BridgeHarness bridge;
        bridge.core().setPlans(straightPlans());
        bridge.core().onStart();  // void: no pose has arrived
        EXPECT_TRUE(bridge.core().tick(0.0).empty());
        bridge.mute(1, true);
        for (int k = 0; k < 25; ++k)
        {
            EXPECT_TRUE(bridge.step().empty()) << "period " << k;
            EXPECT_EQ(bridge.core().state(), BridgeState::WaitingForPoses);
            EXPECT_EQ(bridge.core().staleCars(), std::vector<std::size_t>{1});
        }
        bridge.mute(1, false);
        // The first period with every pose: zero commands, and a start requested before then is void.
        EXPECT_TRUE(allZero(bridge.step()));
        EXPECT_EQ(bridge.core().state(), BridgeState::WaitingForStart);
        bridge.run(10);
        EXPECT_EQ(bridge.core().state(), BridgeState::WaitingForStart);
        EXPECT_TRUE(allZero(bridge.core().currentCommands()));
    }

    TEST(BridgeCore, DrivesOnlyAfterTheStartAndThenAlongThePlan)
    {
        BridgeHarness bridge;
        bridge.core().setPlans(straightPlans());
        bridge.run(5);
        EXPECT_EQ(bridge.core().state(), BridgeState::WaitingForStart);
        EXPECT_DOUBLE_EQ(bridge.core().scheduleTime(), 0.0);
        bridge.core().onStart();
        const std::vector<CarControl> first = bridge.step();
        EXPECT_EQ(bridge.core().state(), BridgeState::Running);
        ASSERT_EQ(first.size(), 2u);
        EXPECT_NEAR(first[0].speed, 0.4, 1e-12);
        EXPECT_NEAR(first[1].speed, 0.4, 1e-12);
        // The schedule counts the periods it ran, from the start on.
        bridge.run(50);
        EXPECT_NEAR(bridge.core().scheduleTime(), 50 * kPeriod, 1e-9);
        EXPECT_NEAR(bridge.cars()[0].x, 0.4 * 51 * kPeriod, 0.03);
        EXPECT_NEAR(bridge.cars()[0].y, 0.0, 0.01);
    }

    TEST(BridgeCore, StalePoseZerosEveryCarAtTheNextPeriodAndHoldsTheSchedule)
    {
        BridgeHarness bridge;
        bridge.core().setPlans(straightPlans());
        bridge.start();
        bridge.run(50);
        ASSERT_EQ(bridge.core().state(), BridgeState::Running);
        bridge.mute(1, true);
        const double lastStamp = bridge.now();
        const double scheduleAtLastFresh = bridge.core().scheduleTime();
        // A pose is stale once it is more than 0.2 s old: the first period ending after lastStamp + 0.2.
        long periodsFresh = 0;
        while (true)
        {
            const std::vector<CarControl> commands = bridge.step();
            if (bridge.now() - lastStamp > 0.2 + 1e-9)
            {
                EXPECT_TRUE(allZero(commands)) << "every car stops in the first stale period";
                EXPECT_EQ(bridge.core().state(), BridgeState::Holding);
                EXPECT_EQ(bridge.core().staleCars(), std::vector<std::size_t>{1});
                break;
            }
            EXPECT_GT(commands[0].speed, 0.3) << "still fresh " << bridge.now() - lastStamp << " s after";
            EXPECT_GT(commands[1].speed, 0.3);
            ++periodsFresh;
        }
        EXPECT_EQ(periodsFresh, 10);  // 0.02 .. 0.20 s old: fresh; 0.22 s: stale
        const double held = bridge.core().scheduleTime();
        EXPECT_NEAR(held, scheduleAtLastFresh + periodsFresh * kPeriod, 1e-9);
        for (int k = 0; k < 30; ++k)
        {
            EXPECT_TRUE(allZero(bridge.step()));
            EXPECT_DOUBLE_EQ(bridge.core().scheduleTime(), held);
        }
        // Fresh again: the schedule resumes where it held, re-timed (no jump over the hold).
        bridge.mute(1, false);
        const std::vector<CarControl> resumed = bridge.step();
        EXPECT_EQ(bridge.core().state(), BridgeState::Running);
        EXPECT_DOUBLE_EQ(bridge.core().scheduleTime(), held);
        EXPECT_GT(resumed[0].speed, 0.3);
        bridge.step();
        EXPECT_NEAR(bridge.core().scheduleTime(), held + kPeriod, 1e-9);
    }

    TEST(BridgeCore, PoseStampedInTheFutureIsStale)
    {
        BridgeHarness bridge;
        bridge.core().setPlans(straightPlans());
        bridge.start();
        bridge.run(5);
        bridge.mute(0, true);
        bridge.core().onPose(0, bridge.cars()[0], bridge.now() + 10.0, bridge.now());
        EXPECT_TRUE(allZero(bridge.step()));
        EXPECT_EQ(bridge.core().state(), BridgeState::Holding);
    }

    TEST(BridgeCore, ArrivalTimeMeasuresTheAgeWhenConfigured)
    {
        BridgeConfig config = twoCars();
        config.safety.poseAgeFrom = PoseAgeSource::Arrival;
        BridgeHarness bridge(config);
        bridge.core().setPlans(straightPlans());
        bridge.start();
        bridge.run(5);
        // Stamps from an unsynchronised capture clock, 100 s off: the arrival time decides.
        bridge.mute(0, true);
        for (int k = 0; k < 5; ++k)
        {
            bridge.core().onPose(0, bridge.cars()[0], bridge.now() - 100.0, bridge.now() + kPeriod);
            bridge.step();
            EXPECT_EQ(bridge.core().state(), BridgeState::Running);
        }
    }

    TEST(BridgeCore, EStopZerosEveryCarAtOnceUntilReleasedAndRestarted)
    {
        BridgeHarness bridge;
        bridge.core().setPlans(straightPlans());
        bridge.start();
        bridge.run(40);
        ASSERT_GT(bridge.core().currentCommands()[0].speed, 0.3);
        bridge.core().onEStop(true);
        EXPECT_EQ(bridge.core().state(), BridgeState::EStopped);
        EXPECT_TRUE(allZero(bridge.core().currentCommands())) << "zero at once, before the next period";
        const double stopped = bridge.core().scheduleTime();
        bridge.core().onStart();  // ignored while engaged
        for (int k = 0; k < 20; ++k)
        {
            EXPECT_TRUE(allZero(bridge.step()));
            EXPECT_EQ(bridge.core().state(), BridgeState::EStopped);
        }
        bridge.core().onEStop(false);
        bridge.run(10);
        EXPECT_EQ(bridge.core().state(), BridgeState::WaitingForStart);
        EXPECT_TRUE(allZero(bridge.core().currentCommands()));
        EXPECT_DOUBLE_EQ(bridge.core().scheduleTime(), stopped);
        bridge.core().onStart();
        EXPECT_GT(bridge.step()[0].speed, 0.3);
        EXPECT_EQ(bridge.core().state(), BridgeState::Running);
        EXPECT_DOUBLE_EQ(bridge.core().scheduleTime(), stopped);
    }

    TEST(BridgeCore, EStopBeforeThePosesStillPublishesNothing)
    {
        BridgeHarness bridge;
        bridge.core().setPlans(straightPlans());
        bridge.core().onEStop(true);
        EXPECT_TRUE(bridge.core().currentCommands().empty());
        EXPECT_TRUE(bridge.core().tick(0.0).empty());
        EXPECT_TRUE(allZero(bridge.step()));
        EXPECT_EQ(bridge.core().state(), BridgeState::EStopped);
    }

    TEST(BridgeCore, ClampsSpeedAndSteering)
    {
        BridgeConfig config = twoCars();
        config.safety.maxSpeed = 0.25;
        config.safety.maxSteering = 0.05;
        BridgeHarness bridge(config);
        // Plans that turn hard left, so the MPC steers at its limit.
        const auto steps = test::repeat(test::forward(0.3), 20);
        bridge.core().setPlans({test::makePlan({0.0, 0.0, 0.0}, steps), test::makePlan({0.0, 2.0, 0.0}, steps)});
        bridge.start();
        double largestSteering = 0.0;
        for (int k = 0; k < 100; ++k)
            for (const CarControl &c : bridge.step())
            {
                EXPECT_LE(std::fabs(c.speed), 0.25);
                EXPECT_LE(std::fabs(c.steering), 0.05);
                largestSteering = std::max(largestSteering, std::fabs(c.steering));
            }
        EXPECT_DOUBLE_EQ(largestSteering, 0.05) << "the clamp acted";
    }

    TEST(BridgeCore, FinishesWithZeroCommandsThenFallsSilent)
    {
        BridgeHarness bridge;
        bridge.core().setPlans(straightPlans());
        bridge.start();
        int periods = 0;
        while (bridge.core().state() != BridgeState::Finished && periods < 2000)
        {
            bridge.step();
            ++periods;
        }
        ASSERT_EQ(bridge.core().state(), BridgeState::Finished) << bridge.core().message();
        const Pose2 goal = straightPlans()[0].back().pose;
        EXPECT_LT(distanceXY(bridge.cars()[0], goal), 0.05);
        EXPECT_TRUE(allZero(bridge.core().currentCommands()));
        // Zeros for finalZeroDuration (0.5 s = 25 periods), then nothing.
        for (int k = 0; k < 25; ++k)
            EXPECT_TRUE(allZero(bridge.step())) << k;
        EXPECT_TRUE(bridge.step().empty());
        EXPECT_EQ(bridge.core().state(), BridgeState::Finished);
    }

    TEST(BridgeCore, AbortsWhenTheScheduleRunsPastThePlanAndSlack)
    {
        BridgeConfig config = twoCars();
        config.safety.timeSlack = 1.0;
        BridgeHarness bridge(config);
        bridge.core().setPlans(straightPlans());
        bridge.start();
        // The cars never move: poses reported where they stand, commands ignored.
        const std::vector<Pose2> parked = bridge.cars();
        int periods = 0;
        while (bridge.core().state() == BridgeState::Running || periods == 0)
        {
            ++periods;
            for (std::size_t i = 0; i < parked.size(); ++i)
                bridge.core().onPose(i, parked[i], periods * kPeriod, periods * kPeriod);
            bridge.core().tick(periods * kPeriod);
            ASSERT_LT(periods, 1000);
        }
        EXPECT_EQ(bridge.core().state(), BridgeState::Aborted);
        EXPECT_NEAR(bridge.core().scheduleTime(), straightPlans()[0].back().time + 1.0, kPeriod + 1e-9);
        EXPECT_TRUE(allZero(bridge.core().currentCommands()));
    }

    TEST(BridgeCore, RefusesToStartFarFromThePlansStart)
    {
        BridgeHarness bridge;
        bridge.core().setPlans(straightPlans());
        bridge.cars()[1].x += 0.5;
        bridge.start();
        bridge.step();
        EXPECT_EQ(bridge.core().state(), BridgeState::WaitingForStart);
        EXPECT_NE(bridge.core().message().find("car2 is 0.50 m"), std::string::npos) << bridge.core().message();
        bridge.cars()[1].x -= 0.4;
        bridge.core().onStart();
        bridge.step();
        EXPECT_EQ(bridge.core().state(), BridgeState::Running);
    }

    TEST(BridgeCore, PlansFromTheCarsPosesAtTheStart)
    {
        BridgeHarness bridge;
        std::vector<Pose2> seen;
        bridge.core().setPlanner(
            [&](const std::vector<Pose2> &starts)
            {
                seen = starts;
                const auto steps = test::repeat(test::forward(), 5);
                return std::vector<Trajectory>{test::makePlan(starts[0], steps), test::makePlan(starts[1], steps)};
            });
        bridge.cars()[0] = {0.3, -0.2, 0.1};
        bridge.run(3);
        EXPECT_TRUE(seen.empty()) << "no planning before the start";
        bridge.core().onStart();
        bridge.step();
        ASSERT_EQ(seen.size(), 2u);
        EXPECT_DOUBLE_EQ(seen[0].x, 0.3);
        EXPECT_DOUBLE_EQ(seen[0].yaw, 0.1);
        EXPECT_EQ(bridge.core().state(), BridgeState::Running);
    }

    TEST(BridgeCore, AFailedPlanningRefusesTheStart)
    {
        BridgeHarness bridge;
        bridge.core().setPlanner([](const std::vector<Pose2> &) -> std::vector<Trajectory>
                                 { throw std::runtime_error("no path"); });
        bridge.start();
        bridge.step();
        EXPECT_EQ(bridge.core().state(), BridgeState::WaitingForStart);
        EXPECT_NE(bridge.core().message().find("no path"), std::string::npos);
        EXPECT_TRUE(allZero(bridge.core().currentCommands()));
    }

    TEST(BridgeCore, AutomaticStartWhenConfigured)
    {
        BridgeConfig config = twoCars();
        config.safety.waitForStart = false;
        BridgeHarness bridge(config);
        bridge.core().setPlans(straightPlans());
        bridge.step();
        EXPECT_EQ(bridge.core().state(), BridgeState::Running);
    }

    TEST(BridgeCore, MovesTheMotionCaptureOriginToTheRearAxle)
    {
        BridgeConfig config = twoCars();
        config.cars[0].rearAxleOffset = 0.15;
        BridgeCore core(config, config.mpc, openArena());
        core.onPose(0, {1.0, 2.0, M_PI / 2.0}, 1.0, 1.0);
        EXPECT_NEAR(core.carPoses()[0].x, 1.0, 1e-12);
        EXPECT_NEAR(core.carPoses()[0].y, 1.85, 1e-12);
    }

    TEST(BridgeCore, RejectsPlansThatDoNotFitTheCars)
    {
        BridgeConfig config = twoCars();
        BridgeCore core(config, config.mpc, openArena());
        EXPECT_THROW(core.setPlans({straightPlans()[0]}), std::invalid_argument);
        EXPECT_THROW(core.setPlans({straightPlans()[0], Trajectory{}}), std::invalid_argument);
    }
}  // namespace ompl_pushr
