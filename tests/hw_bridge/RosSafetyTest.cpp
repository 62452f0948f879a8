// The bridge's safety rules through ROS, on simulated time: the test owns /clock (with /use_sim_time set) and
// steps it one control period at a time, playing the motion capture itself, so every assertion counts periods,
// never wall-clock milliseconds. Each test has its own rosmaster and pushr_bridge.
#include <gtest/gtest.h>

#include <rosgraph_msgs/Clock.h>
#include <std_msgs/Bool.h>
#include <std_msgs/Empty.h>

#include "RosTestSupport.h"
#include "ompl_pushr/io/ScenarioLoader.h"
#include "support/TestData.h"

namespace ompl_pushr
{
    namespace
    {
        const ros::Duration kPeriod(0.02);  // 50 Hz
        constexpr double kWait = 5.0;       // wall seconds allowed for one message to come

        class RosSafety : public ::testing::Test
        {
        protected:
            void SetUp() override
            {
                std::string why;
                if (!test::startRos("pushr_safety_test", &why))
                    GTEST_SKIP() << "ROS 1 is not available: " << why;
                node_ = std::make_unique<ros::NodeHandle>();
                ros::param::set("/use_sim_time", true);
                folder_ = test::scratchFolder(::testing::UnitTest::GetInstance()->current_test_info()->name());
                scenario_ = loadScenario(test::scenarioFile("ex1"));
                const Plan plan = test::writePlan(scenario_, folder_ / "plan.json");
                ASSERT_TRUE(plan.solved()) << plan.message;
                for (const Trajectory &trajectory : plan.trajectories)
                    poses_.push_back(trajectory.front().pose);
                test::writeText(folder_ / "bridge.yaml", "cars: [{name: car1}, {name: car2}]\nrate: 50\n");

                clock_ = node_->advertise<rosgraph_msgs::Clock>("/clock", 10);
                estop_ = node_->advertise<std_msgs::Bool>("/pushr/estop", 10);
                start_ = node_->advertise<std_msgs::Empty>("/pushr/start", 10);
                for (const char *car : {"car1", "car2"})
                    posePublishers_.push_back(
                        node_->advertise<geometry_msgs::PoseStamped>(std::string("/") + car + "/car_pose", 10));
                commands_ = std::make_unique<test::CommandRecorder>(
                    *node_, std::vector<std::string>{"/car1/mux/ackermann_cmd_mux/input/navigation",
                                                     "/car2/mux/ackermann_cmd_mux/input/navigation"});
                status_ = std::make_unique<test::StatusRecorder>(*node_, "/pushr/bridge_status");

                bridge_ =
                    test::master().startNode("bridge", test::nodeProgram("pushr_bridge"),
                                             {"--config", (folder_ / "bridge.yaml").string(), "--scenario",
                                              test::scenarioFile("ex1"), "--plan", (folder_ / "plan.json").string()});
                ASSERT_TRUE(test::waitFor(
                    [&]()
                    {
                        bool connected = clock_.getNumSubscribers() > 0 && estop_.getNumSubscribers() > 0 &&
                                         start_.getNumSubscribers() > 0;
                        for (const ros::Publisher &p : posePublishers_)
                            connected = connected && p.getNumSubscribers() > 0;
                        for (const ros::Subscriber &s : commands_->subscribers())
                            connected = connected && s.getNumPublishers() > 0;
                        return connected || !bridge_->running();
                    },
                    20.0));
                ASSERT_TRUE(bridge_->running()) << bridge_->log();
                // The bridge's timer starts with the first /clock it receives, which under load can be a period
                // or two after ours: tick until its first status comes, so that every test counts the periods of
                // a bridge that is already ticking.
                bool ticking = false;
                for (int k = 0; k < 50 && !ticking; ++k)
                {
                    now_ += kPeriod;
                    rosgraph_msgs::Clock clock;
                    clock.clock = now_;
                    clock_.publish(clock);
                    ticking = status_->waitFor(now_, 0.5).has_value();
                }
                ASSERT_TRUE(ticking) << "the bridge never reported a period\n" << bridge_->log();
            }

            void TearDown() override
            {
                if (bridge_)
                    bridge_->stop();
                if (HasFailure() && bridge_)
                    std::cerr << "pushr_bridge log:\n" << bridge_->log();
            }

            /** One control period: /clock moves on by one period and the bridge's status of that period comes
                back, with every command it says it published. */
            nlohmann::json advance()
            {
                now_ += kPeriod;
                rosgraph_msgs::Clock clock;
                clock.clock = now_;
                clock_.publish(clock);
                const std::optional<nlohmann::json> status = status_->waitFor(now_, kWait);
                if (!status)
                {
                    ADD_FAILURE() << "no bridge status at " << now_;
                    return {{"state", "none"}, {"published", 0}};
                }
                if ((*status)["published"].get<std::size_t>() > 0)
                    EXPECT_TRUE(commands_->waitForAll(now_, kWait)) << "commands announced at " << now_;
                return *status;
            }

            /** Motion capture: the poses of the cars not muted, stamped now. */
            void publishPoses()
            {
                for (std::size_t i = 0; i < posePublishers_.size(); ++i)
                    if (!muted_[i])
                        posePublishers_[i].publish(ros_glue::poseMessage(poses_[i], "map", now_));
                ros::WallDuration(0.003).sleep();  // let them reach the bridge before the next /clock
            }

            /** advance() then publishPoses(). */
            nlohmann::json period()
            {
                const nlohmann::json status = advance();
                publishPoses();
                return status;
            }

            std::optional<CarControl> command(std::size_t car) const { return commands_->at(car, now_); }

            bool everyCarZero() const
            {
                for (std::size_t i = 0; i < 2; ++i)
                {
                    const std::optional<CarControl> c = command(i);
                    if (!c || c->speed != 0.0 || c->steering != 0.0)
                        return false;
                }
                return true;
            }

            bool everyCarDriven() const
            {
                for (std::size_t i = 0; i < 2; ++i)
                {
                    const std::optional<CarControl> c = command(i);
                    if (!c || std::fabs(c->speed) < 0.1)
                        return false;
                }
                return true;
            }

            /** Every pose flowing, a start, and the bridge running. */
            void startRunning()
            {
                for (int k = 0; k < 3; ++k)
                    period();
                start_.publish(std_msgs::Empty());
                ros::WallDuration(0.05).sleep();
                for (int k = 0; k < 5 && period()["state"] != "running"; ++k)
                {
                }
                ASSERT_EQ(status_->last().value()["state"], "running");
                period();
                ASSERT_TRUE(everyCarDriven());
            }

            std::unique_ptr<ros::NodeHandle> node_;
            std::filesystem::path folder_;
            Scenario scenario_;
            std::vector<Pose2> poses_;
            std::vector<bool> muted_{false, false};
            ros::Time now_{1000, 0};
            ros::Publisher clock_, estop_, start_;
            std::vector<ros::Publisher> posePublishers_;
            std::unique_ptr<test::CommandRecorder> commands_;
            std::unique_ptr<test::StatusRecorder> status_;
            std::unique_ptr<ros_testing::ChildProcess> bridge_;
        };
    }  // namespace

    TEST_F(RosSafety, NothingIsPublishedBeforeEveryPoseHasArrived)
    {
        muted_[1] = true;
        start_.publish(std_msgs::Empty());  // a start before the poses changes nothing
        for (int k = 0; k < 15; ++k)
        {
            const nlohmann::json status = period();
            EXPECT_EQ(status["state"], "waiting-for-poses") << "period " << k;
            EXPECT_EQ(status["published"], 0);
        }
        ros::WallDuration(0.1).sleep();
        EXPECT_EQ(commands_->total(), 0u) << "a command came before every pose had arrived";
        muted_[1] = false;
        publishPoses();
        const nlohmann::json status = advance();
        EXPECT_EQ(status["state"], "waiting-for-start");
        EXPECT_TRUE(everyCarZero()) << "the first commands are zeros";
    }

    TEST_F(RosSafety, StalePoseZerosEveryCarAtTheNextPeriod)
    {
        startRunning();
        for (int k = 0; k < 10; ++k)
        {
            period();
            ASSERT_TRUE(everyCarDriven());
        }
        muted_[1] = true;
        const ros::Time lastStamp = now_;
        int freshPeriods = 0;
        while (true)
        {
            const nlohmann::json status = period();
            if ((now_ - lastStamp).toSec() > 0.2 + 1e-9)
            {
                EXPECT_EQ(status["state"], "holding");
                EXPECT_EQ(status["stale"], nlohmann::json::array({"car2"}));
                EXPECT_TRUE(everyCarZero()) << "every car stops in the first period the pose is stale";
                break;
            }
            EXPECT_EQ(status["state"], "running");
            EXPECT_TRUE(everyCarDriven()) << (now_ - lastStamp).toSec() << " s after car2's last pose";
            ++freshPeriods;
        }
        EXPECT_EQ(freshPeriods, 10);
        const double held = status_->last().value()["schedule_time"];
        for (int k = 0; k < 10; ++k)
        {
            const nlohmann::json status = period();
            EXPECT_TRUE(everyCarZero());
            EXPECT_DOUBLE_EQ(status["schedule_time"].get<double>(), held);
        }
        muted_[1] = false;
        publishPoses();
        const nlohmann::json resumed = advance();
        EXPECT_EQ(resumed["state"], "running");
        EXPECT_DOUBLE_EQ(resumed["schedule_time"].get<double>(), held) << "the schedule resumes where it held";
        EXPECT_TRUE(everyCarDriven());
    }

    TEST_F(RosSafety, EStopZerosEveryCar)
    {
        startRunning();
        std_msgs::Bool engaged;
        engaged.data = true;
        estop_.publish(engaged);
        ros::WallDuration(0.1).sleep();
        for (int k = 0; k < 10; ++k)
        {
            const nlohmann::json status = period();
            EXPECT_EQ(status["state"], "e-stopped");
            EXPECT_TRUE(everyCarZero()) << "period " << k << " after the e-stop";
        }
        // Released: still zero until a start.
        std_msgs::Bool released;
        released.data = false;
        estop_.publish(released);
        ros::WallDuration(0.1).sleep();
        for (int k = 0; k < 5; ++k)
        {
            EXPECT_EQ(period()["state"], "waiting-for-start");
            EXPECT_TRUE(everyCarZero());
        }
        start_.publish(std_msgs::Empty());
        ros::WallDuration(0.1).sleep();
        EXPECT_EQ(period()["state"], "running");
        EXPECT_TRUE(everyCarDriven());
    }

    TEST_F(RosSafety, WaitsForTheStartTrigger)
    {
        for (int k = 0; k < 20; ++k)
        {
            const nlohmann::json status = period();
            if (k > 0)
            {
                EXPECT_EQ(status["state"], "waiting-for-start");
                EXPECT_TRUE(everyCarZero());
            }
        }
        startRunning();
    }
}  // namespace ompl_pushr
