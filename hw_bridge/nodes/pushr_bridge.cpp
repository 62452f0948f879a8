// pushr_bridge: runs a PuSHR plan on MuSHR cars. Subscribes to every car's motion-capture pose, runs one
// TrackingMPC per car at the configured rate on the shared schedule, and publishes AckermannDriveStamped
// commands to every car's mux, under the safety rules of BridgeCore (hw_bridge/README.md).
#include <chrono>
#include <cmath>

#include <ros/ros.h>
#include <std_msgs/Bool.h>
#include <std_msgs/Empty.h>
#include <std_msgs/String.h>

#include <nlohmann/json.hpp>

#include "RosGlue.h"
#include "ompl_pushr/hw_bridge/BridgeCore.h"
#include "ompl_pushr/pipeline/PushrPlanner.h"
#include "ompl_pushr/plan/TimeLimit.h"

namespace
{
    using namespace ompl_pushr;

    const char *kUsage =
        "usage: pushr_bridge --config BRIDGE.yaml --scenario SCENARIO.yaml [--plan PLAN.json] [ROS remappings]\n"
        "Runs the plan (or, without --plan, a plan made at the start from the cars' poses) on the cars of\n"
        "BRIDGE.yaml; see hw_bridge/README.md";

    /** The ROS side of the bridge: subscriptions feed the core, the timer ticks it and publishes. */
    class BridgeNode
    {
    public:
        BridgeNode(ros::NodeHandle &node, ros_glue::RunFiles files)
            : files_(std::move(files)),
              core_(files_.config, files_.mpcParameters(), files_.scenario.staticEnvironment())
        {
            const BridgeConfig &config = files_.config;
            if (files_.plan)
                core_.setPlans(files_.plan->trajectories);
            else
                core_.setPlanner([this](const std::vector<Pose2> &starts) { return planFrom(starts); });
            for (std::size_t i = 0; i < config.carCount(); ++i)
            {
                const BridgeCar &car = config.cars[i];
                commands_.push_back(node.advertise<ackermann_msgs::AckermannDriveStamped>(car.commandTopic, 1));
                poses_.push_back(node.subscribe<geometry_msgs::PoseStamped>(
                    car.poseTopic, 10, [this, i](const geometry_msgs::PoseStamped::ConstPtr &m) { onPose(i, *m); },
                    ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay()));
            }
            status_ = node.advertise<std_msgs::String>(config.statusTopic, 10);
            estop_ = node.subscribe<std_msgs::Bool>(config.estopTopic, 10,
                                                    [this](const std_msgs::Bool::ConstPtr &m) { onEStop(m->data); });
            start_ = node.subscribe<std_msgs::Empty>(config.startTopic, 10,
                                                     [this](const std_msgs::Empty::ConstPtr &) { core_.onStart(); });
            timer_ = node.createTimer(ros::Duration(1.0 / config.rate), [this](const ros::TimerEvent &) { tick(); });
            ROS_INFO("pushr_bridge: %zu cars at %.0f Hz, %s", config.carCount(), config.rate,
                     files_.plan ? "plan from file" : "planning from the cars' poses at the start");
        }

        /** An explicit zero to every car (on shutdown), unless nothing may be published yet. */
        void publishFinalZero()
        {
            if (core_.state() == BridgeState::WaitingForPoses)
                return;
            publish(std::vector<CarControl>(core_.carCount()), ros::Time::now());
        }

    private:
        std::vector<Trajectory> planFrom(const std::vector<Pose2> &starts) const
        {
            Scenario scenario = files_.scenario;
            for (std::size_t i = 0; i < starts.size(); ++i)
                scenario.robots[i].start = starts[i];
            ROS_INFO("pushr_bridge: planning %s from the cars' poses", scenario.name.c_str());
            const Plan plan = PushrPlanner().plan(scenario, timeLimitCondition(files_.config.planningTimeLimit));
            if (!plan.solved())
                throw std::runtime_error(plan.message);
            ROS_INFO("pushr_bridge: planned in %.2f s, makespan %.2f s", plan.planningTime, plan.makespan);
            return plan.trajectories;
        }

        void onPose(std::size_t car, const geometry_msgs::PoseStamped &message)
        {
            const std::optional<Pose2> pose = ros_glue::planarPose(message.pose);
            const std::string &frame = files_.config.frameId;
            if (!pose || (!frame.empty() && !message.header.frame_id.empty() && message.header.frame_id != frame))
            {
                ROS_WARN_THROTTLE(1.0, "pushr_bridge: ignoring a pose of %s (frame '%s', or not a planar unit pose)",
                                  files_.config.cars[car].name.c_str(), message.header.frame_id.c_str());
                return;
            }
            core_.onPose(car, *pose, ros_glue::seconds(message.header.stamp), ros_glue::seconds(ros::Time::now()));
        }

        void onEStop(bool engaged)
        {
            core_.onEStop(engaged);
            if (engaged && !core_.currentCommands().empty())
                publish(core_.currentCommands(), ros::Time::now());  // at once, not at the next period
            logMessage();
        }

        void tick()
        {
            const ros::Time now = ros::Time::now();
            const auto begin = std::chrono::steady_clock::now();
            const std::vector<CarControl> &commands = core_.tick(ros_glue::seconds(now));
            const double computeSeconds =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
            publish(commands, now);
            publishStatus(now, computeSeconds, commands.size());
            logMessage();
            if ((core_.state() == BridgeState::Finished || core_.state() == BridgeState::Aborted) && commands.empty())
                timer_.stop();
        }

        void publish(const std::vector<CarControl> &commands, const ros::Time &stamp)
        {
            for (std::size_t i = 0; i < commands.size(); ++i)
                commands_[i].publish(ros_glue::driveMessage(commands[i], stamp));
        }

        void publishStatus(const ros::Time &stamp, double computeSeconds, std::size_t published)
        {
            const double seconds = ros_glue::seconds(stamp);
            nlohmann::json status;
            status["stamp"] = {stamp.sec, stamp.nsec};
            status["state"] = toString(core_.state());
            status["schedule_time"] = core_.scheduleTime();
            status["compute_s"] = computeSeconds;
            status["published"] = published;
            nlohmann::json stale = nlohmann::json::array();
            for (std::size_t car : core_.staleCars())
                stale.push_back(files_.config.cars[car].name);
            status["stale"] = stale;
            nlohmann::json ages = nlohmann::json::array();
            for (double taken : core_.poseTimes())
                ages.push_back(std::isnan(taken) ? nlohmann::json(nullptr) : nlohmann::json(seconds - taken));
            status["pose_age"] = ages;
            std_msgs::String message;
            message.data = status.dump();
            status_.publish(message);
        }

        void logMessage()
        {
            if (core_.messageCount() == loggedMessages_)
                return;
            loggedMessages_ = core_.messageCount();
            const BridgeState state = core_.state();
            if (state == BridgeState::Holding || state == BridgeState::EStopped || state == BridgeState::Aborted ||
                core_.message().rfind("start refused", 0) == 0)
                ROS_WARN("pushr_bridge: %s", core_.message().c_str());
            else
                ROS_INFO("pushr_bridge: %s", core_.message().c_str());
        }

        ros_glue::RunFiles files_;
        BridgeCore core_;
        std::vector<ros::Publisher> commands_;
        std::vector<ros::Subscriber> poses_;
        ros::Publisher status_;
        ros::Subscriber estop_;
        ros::Subscriber start_;
        ros::Timer timer_;
        std::size_t loggedMessages_{0};
    };
}  // namespace

int main(int argc, char **argv)
{
    return ros_glue::runNode(argc, argv, "pushr_bridge", kUsage, {"config", "scenario", "plan"},
                             [](std::map<std::string, std::string> &options)
                             {
                                 const std::optional<std::string> plan =
                                     options.count("plan") ? std::optional<std::string>(options["plan"]) : std::nullopt;
                                 ros_glue::RunFiles files =
                                     ros_glue::loadRunFiles(options["config"], options["scenario"], plan);
                                 ros::NodeHandle node;
                                 BridgeNode bridge(node, std::move(files));
                                 ros_glue::spinUntilStopped();
                                 bridge.publishFinalZero();
                                 ros_glue::flushAndShutdown();
                             });
}
