// The whole loop through ROS on wall-clock time: a rosmaster of the test's own on a free loopback port,
// pushr_fake_car simulating ex1's two cars and blocks behind the cars' topics, and pushr_bridge driving them
// with the MPC; both blocks must reach their goals, with no failing contact.
#include <gtest/gtest.h>

#include <std_msgs/Empty.h>

#include "RosTestSupport.h"
#include "ompl_pushr/hw_bridge/FakeFleet.h"
#include "ompl_pushr/io/ScenarioLoader.h"
#include "support/TestData.h"

namespace ompl_pushr
{
    namespace
    {
        class RosEndToEnd : public ::testing::Test
        {
        protected:
            void SetUp() override
            {
                std::string why;
                if (!test::startRos("pushr_e2e_test", &why))
                    GTEST_SKIP() << "ROS 1 is not available: " << why;
                node_ = std::make_unique<ros::NodeHandle>();
                folder_ = test::scratchFolder(::testing::UnitTest::GetInstance()->current_test_info()->name());
                scenario_ = loadScenario(test::scenarioFile("ex1"));
                start_ = node_->advertise<std_msgs::Empty>("/pushr/start", 1, true);
                status_ = std::make_unique<test::StatusRecorder>(*node_, "/pushr/bridge_status");
                std::vector<std::string> blockTopics;
                for (const Block &block : scenario_.blocks)
                    blockTopics.push_back("/" + block.name + "/block_pose");
                blocks_ = std::make_unique<test::PoseRecorder>(*node_, blockTopics);
                fakeStatus_ = node_->subscribe<std_msgs::String>("/pushr_fake_car/status", 1,
                                                                 [this](const std_msgs::String::ConstPtr &m)
                                                                 {
                                                                     std::lock_guard<std::mutex> lock(mutex_);
                                                                     fakeStatus_json_ = nlohmann::json::parse(m->data);
                                                                 });
            }

            void TearDown() override
            {
                for (auto *process : {&bridge_, &fake_})
                    if (*process)
                    {
                        (*process)->stop();
                        if (HasFailure())
                            std::cerr << "--- log:\n" << (*process)->log();
                    }
            }

            /** Runs the loop with \e bridgeArguments after the config and scenario; returns the bridge's last
                state. */
            std::string run(const std::string &config, const std::vector<std::string> &bridgeArguments, double seconds)
            {
                test::writeText(folder_ / "bridge.yaml", config);
                const std::vector<std::string> files{"--config", (folder_ / "bridge.yaml").string(), "--scenario",
                                                     test::scenarioFile("ex1")};
                fake_ = test::master().startNode("fake_car", test::nodeProgram("pushr_fake_car"), files);
                std::vector<std::string> arguments = files;
                arguments.insert(arguments.end(), bridgeArguments.begin(), bridgeArguments.end());
                bridge_ = test::master().startNode("bridge", test::nodeProgram("pushr_bridge"), arguments);
                if (!status_->waitForState("waiting-for-start", 30.0))
                {
                    ADD_FAILURE() << "the bridge never had every pose";
                    return "none";
                }
                start_.publish(std_msgs::Empty());
                test::waitFor(
                    [&]()
                    {
                        const std::optional<nlohmann::json> last = status_->last();
                        return !bridge_->running() ||
                               (last && ((*last)["state"] == "finished" || (*last)["state"] == "aborted"));
                    },
                    seconds);
                ros::WallDuration(0.3).sleep();  // the blocks' last poses
                const std::optional<nlohmann::json> last = status_->last();
                return last ? (*last)["state"].get<std::string>() : "none";
            }

            void expectBlocksDelivered()
            {
                for (std::size_t j = 0; j < scenario_.blockCount(); ++j)
                {
                    const std::optional<Pose2> pose = blocks_->latest(j);
                    ASSERT_TRUE(pose) << "no pose of " << scenario_.blocks[j].name;
                    EXPECT_LE(distanceXY(*pose, scenario_.blocks[j].goal), kBlockGoalTolerance)
                        << scenario_.blocks[j].name << " at (" << pose->x << ", " << pose->y << ")";
                }
                std::lock_guard<std::mutex> lock(mutex_);
                ASSERT_FALSE(fakeStatus_json_.is_null()) << "no status from pushr_fake_car";
                EXPECT_FALSE(fakeStatus_json_["failed"].get<bool>()) << fakeStatus_json_.dump();
            }

            std::unique_ptr<ros::NodeHandle> node_;
            std::filesystem::path folder_;
            Scenario scenario_;
            ros::Publisher start_;
            std::unique_ptr<test::StatusRecorder> status_;
            std::unique_ptr<test::PoseRecorder> blocks_;
            ros::Subscriber fakeStatus_;
            std::mutex mutex_;
            nlohmann::json fakeStatus_json_;
            std::unique_ptr<ros_testing::ChildProcess> fake_, bridge_;
        };

        const char *kConfig = "cars: [{name: car1}, {name: car2}]\nrate: 50\n";
    }  // namespace

    TEST_F(RosEndToEnd, Ex1PlanFileBothBlocksReachTheirGoals)
    {
        const Plan plan = test::writePlan(scenario_, folder_ / "plan.json");
        ASSERT_TRUE(plan.solved()) << plan.message;
        EXPECT_EQ(run(kConfig, {"--plan", (folder_ / "plan.json").string()}, plan.makespan + 40.0), "finished");
        expectBlocksDelivered();
        EXPECT_EQ(bridge_->stop(), 0);
        EXPECT_EQ(fake_->stop(), 0);
    }

    TEST_F(RosEndToEnd, Ex1PlannedFromTheCarsPosesBothBlocksReachTheirGoals)
    {
        // The fake cars start up to 5 cm off the scenario's starts; ex1's lie on the workspace's border, and the
        // planner takes no start outside it: the first seed whose starts stay inside.
        FakeFleetSettings fake;
        fake.startPerturbation = 0.05;
        const auto inside = [&]()
        {
            for (const Pose2 &start : fakeFleetStarts(scenario_, fake))
                if (!scenario_.bounds.contains(start.x, start.y))
                    return false;
            return true;
        };
        for (fake.seed = 1; !inside(); ++fake.seed)
            ASSERT_LT(fake.seed, 100u);
        const std::string config =
            std::string(kConfig) + "fake_car: {start_perturbation: 0.05, seed: " + std::to_string(fake.seed) + "}\n";
        EXPECT_EQ(run(config, {}, 120.0), "finished");
        expectBlocksDelivered();
    }
}  // namespace ompl_pushr
