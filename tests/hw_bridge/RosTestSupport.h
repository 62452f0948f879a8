#ifndef OMPL_PUSHR_TESTS_HW_BRIDGE_ROS_TEST_SUPPORT_H
#define OMPL_PUSHR_TESTS_HW_BRIDGE_ROS_TEST_SUPPORT_H

// The ROS side of the bridge's tests: one rosmaster per test process (each CTest test runs in its own
// process, so tests never share a master), the test's own ROS node, and recorders of what the bridge
// publishes.
#include <condition_variable>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <ros/ros.h>
#include <std_msgs/String.h>

#include <nlohmann/json.hpp>

#include "RosGlue.h"
#include "RosProcesses.h"
#include "ompl_pushr/plan/Plan.h"
#include "ompl_pushr/scenario/Scenario.h"

namespace ompl_pushr::test
{
    /** \brief Starts the process's rosmaster and ROS node once; \e why is set (and false returned) when ROS 1
        is not installed, so that the tests skip with that message. */
    bool startRos(const std::string &nodeName, std::string *why);

    /** \brief The process's master (after startRos()). */
    ros_testing::RosMaster &master();

    /** \brief A fresh scratch folder for one test. */
    std::filesystem::path scratchFolder(const std::string &name);

    /** \brief The bridge's node programs in the build tree. */
    std::string nodeProgram(const std::string &name);

    /** \brief Plans \e scenario with the library and writes the plan to \e path. */
    Plan writePlan(const Scenario &scenario, const std::filesystem::path &path);

    /** \brief Writes \e text to \e path. */
    void writeText(const std::filesystem::path &path, const std::string &text);

    /** \brief Waits (wall clock) until \e done holds, or \e seconds pass; returns done(). */
    bool waitFor(const std::function<bool()> &done, double seconds);

    /** \brief Every drive command of every car, keyed by (car, stamp in ns), the last one of each kept. */
    class CommandRecorder
    {
    public:
        CommandRecorder(ros::NodeHandle &node, const std::vector<std::string> &topics);

        /** \brief The command of \e car stamped \e stamp, if one came. */
        std::optional<CarControl> at(std::size_t car, const ros::Time &stamp) const;

        /** \brief Waits until every car has a command stamped \e stamp. */
        bool waitForAll(const ros::Time &stamp, double seconds) const;

        std::size_t total() const;

        /** \brief Whether every car's publisher is connected to the bridge... as subscriber counts. */
        const std::vector<ros::Subscriber> &subscribers() const { return subscribers_; }

    private:
        mutable std::mutex mutex_;
        mutable std::condition_variable changed_;
        std::vector<std::map<std::uint64_t, CarControl>> commands_;
        std::vector<ros::Subscriber> subscribers_;
    };

    /** \brief The bridge's status messages (one JSON object per control period), keyed by stamp. */
    class StatusRecorder
    {
    public:
        StatusRecorder(ros::NodeHandle &node, const std::string &topic);

        /** \brief Waits for the status of the period stamped \e stamp. */
        std::optional<nlohmann::json> waitFor(const ros::Time &stamp, double seconds) const;

        /** \brief Waits for any status whose state is \e state. */
        std::optional<nlohmann::json> waitForState(const std::string &state, double seconds) const;

        /** \brief The last status received. */
        std::optional<nlohmann::json> last() const;

    private:
        mutable std::mutex mutex_;
        mutable std::condition_variable changed_;
        std::map<std::uint64_t, nlohmann::json> byStamp_;
        std::optional<nlohmann::json> last_;
        ros::Subscriber subscriber_;
    };

    /** \brief The latest pose on each of \e topics. */
    class PoseRecorder
    {
    public:
        PoseRecorder(ros::NodeHandle &node, const std::vector<std::string> &topics);
        std::optional<Pose2> latest(std::size_t index) const;

    private:
        mutable std::mutex mutex_;
        std::vector<std::optional<Pose2>> poses_;
        std::vector<ros::Subscriber> subscribers_;
    };
}  // namespace ompl_pushr::test

#endif
