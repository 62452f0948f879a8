#include "RosTestSupport.h"

#include <unistd.h>

#include <chrono>
#include <fstream>
#include <thread>

#include <gtest/gtest.h>

#include "ompl_pushr/io/PlanJson.h"
#include "ompl_pushr/pipeline/PushrPlanner.h"

namespace ompl_pushr::test
{
    namespace
    {
        std::unique_ptr<ros_testing::RosMaster> theMaster;
        std::unique_ptr<ros::AsyncSpinner> theSpinner;

        std::filesystem::path processFolder()
        {
            static const std::filesystem::path folder = std::filesystem::path(OMPL_PUSHR_BINARY_DIR) / "test_scratch" /
                                                        ("hw_bridge_" + std::to_string(getpid()));
            return folder;
        }

        std::uint64_t key(const ros::Time &stamp)
        {
            return stamp.toNSec();
        }

        /** Ends ROS and stops the master after the last test of the process. */
        class RosEnvironment : public ::testing::Environment
        {
        public:
            void TearDown() override
            {
                if (theSpinner)
                    theSpinner->stop();
                if (ros::isStarted())
                    ros::shutdown();
                theMaster.reset();
            }
        };
        ::testing::Environment *const rosEnvironment = ::testing::AddGlobalTestEnvironment(new RosEnvironment);
    }  // namespace

    bool startRos(const std::string &nodeName, std::string *why)
    {
        if (theMaster)
            return true;
        if (!ros_testing::rosToolsAvailable(why))
            return false;
        std::filesystem::remove_all(processFolder());
        std::filesystem::create_directories(processFolder());
        theMaster = std::make_unique<ros_testing::RosMaster>(processFolder());
        theMaster->exportEnvironment();
        ros::init(ros::M_string{}, nodeName, ros::init_options::NoSigintHandler | ros::init_options::NoRosout);
        if (!ros::master::check())
        {
            *why = "the test's rosmaster at " + theMaster->uri() + " does not answer";
            return false;
        }
        ros::start();
        theSpinner = std::make_unique<ros::AsyncSpinner>(2);
        theSpinner->start();
        return true;
    }

    ros_testing::RosMaster &master()
    {
        return *theMaster;
    }

    std::filesystem::path scratchFolder(const std::string &name)
    {
        const std::filesystem::path folder = processFolder() / name;
        std::filesystem::remove_all(folder);
        std::filesystem::create_directories(folder);
        return folder;
    }

    std::string nodeProgram(const std::string &name)
    {
        return std::string(OMPL_PUSHR_BINARY_DIR) + "/bin/" + name;
    }

    Plan writePlan(const Scenario &scenario, const std::filesystem::path &path)
    {
        const Plan plan = PushrPlanner().plan(scenario);
        if (plan.solved())
            writePlanJson(path.string(), plan);
        return plan;
    }

    void writeText(const std::filesystem::path &path, const std::string &text)
    {
        std::ofstream(path) << text;
    }

    bool waitFor(const std::function<bool()> &done, double seconds)
    {
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
        while (!done())
        {
            if (std::chrono::steady_clock::now() > deadline)
                return false;
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
        }
        return true;
    }

    CommandRecorder::CommandRecorder(ros::NodeHandle &node, const std::vector<std::string> &topics)
        : commands_(topics.size())
    {
        for (std::size_t i = 0; i < topics.size(); ++i)
            subscribers_.push_back(node.subscribe<ackermann_msgs::AckermannDriveStamped>(
                topics[i], 100,
                [this, i](const ackermann_msgs::AckermannDriveStamped::ConstPtr &m)
                {
                    std::lock_guard<std::mutex> lock(mutex_);
                    commands_[i][key(m->header.stamp)] = ros_glue::carControl(*m);
                    changed_.notify_all();
                },
                ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay()));
    }

    std::optional<CarControl> CommandRecorder::at(std::size_t car, const ros::Time &stamp) const
    {
        std::lock_guard<std::mutex> lock(mutex_);
        const auto found = commands_[car].find(key(stamp));
        return found == commands_[car].end() ? std::nullopt : std::optional<CarControl>(found->second);
    }

    bool CommandRecorder::waitForAll(const ros::Time &stamp, double seconds) const
    {
        std::unique_lock<std::mutex> lock(mutex_);
        return changed_.wait_for(lock, std::chrono::duration<double>(seconds),
                                 [&]()
                                 {
                                     for (const auto &car : commands_)
                                         if (!car.count(key(stamp)))
                                             return false;
                                     return true;
                                 });
    }

    std::size_t CommandRecorder::total() const
    {
        std::lock_guard<std::mutex> lock(mutex_);
        std::size_t count = 0;
        for (const auto &car : commands_)
            count += car.size();
        return count;
    }

    StatusRecorder::StatusRecorder(ros::NodeHandle &node, const std::string &topic)
    {
        subscriber_ = node.subscribe<std_msgs::String>(
            topic, 100,
            [this](const std_msgs::String::ConstPtr &m)
            {
                nlohmann::json status = nlohmann::json::parse(m->data);
                const ros::Time stamp(status["stamp"][0].get<std::uint32_t>(), status["stamp"][1].get<std::uint32_t>());
                std::lock_guard<std::mutex> lock(mutex_);
                byStamp_[key(stamp)] = status;
                last_ = status;
                changed_.notify_all();
            },
            ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay());
    }

    std::optional<nlohmann::json> StatusRecorder::waitFor(const ros::Time &stamp, double seconds) const
    {
        std::unique_lock<std::mutex> lock(mutex_);
        if (!changed_.wait_for(lock, std::chrono::duration<double>(seconds),
                               [&]() { return byStamp_.count(key(stamp)) > 0; }))
            return std::nullopt;
        return byStamp_.at(key(stamp));
    }

    std::optional<nlohmann::json> StatusRecorder::waitForState(const std::string &state, double seconds) const
    {
        std::unique_lock<std::mutex> lock(mutex_);
        if (!changed_.wait_for(lock, std::chrono::duration<double>(seconds),
                               [&]() { return last_ && (*last_)["state"] == state; }))
            return std::nullopt;
        return last_;
    }

    std::optional<nlohmann::json> StatusRecorder::last() const
    {
        std::lock_guard<std::mutex> lock(mutex_);
        return last_;
    }

    PoseRecorder::PoseRecorder(ros::NodeHandle &node, const std::vector<std::string> &topics) : poses_(topics.size())
    {
        for (std::size_t i = 0; i < topics.size(); ++i)
            subscribers_.push_back(
                node.subscribe<geometry_msgs::PoseStamped>(topics[i], 10,
                                                           [this, i](const geometry_msgs::PoseStamped::ConstPtr &m)
                                                           {
                                                               std::lock_guard<std::mutex> lock(mutex_);
                                                               poses_[i] = ros_glue::planarPose(m->pose);
                                                           }));
    }

    std::optional<Pose2> PoseRecorder::latest(std::size_t index) const
    {
        std::lock_guard<std::mutex> lock(mutex_);
        return poses_[index];
    }
}  // namespace ompl_pushr::test
