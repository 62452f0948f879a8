// pushr_fake_car: simulated MuSHR cars and their blocks behind the real cars' topics, so that pushr_bridge runs
// without hardware. One process simulates every car of the configuration in one Simulator (the project's car
// and pushing models, the scenario's physics, arena and obstacles), so that cars, blocks and walls touch as in
// the pushr simulate trials. Commands come in on each car's mux navigation topic and are dropped after the
// mux's timeout; each car's pose goes out on its pose topic as motion capture would publish it (at the
// configured rear-axle offset), and each block's on /BLOCK/block_pose, at fake_car.pose_rate.

#include <cmath>

#include <ros/ros.h>
#include <std_msgs/String.h>

#include <nlohmann/json.hpp>

#include "RosGlue.h"
#include "ompl_pushr/hw_bridge/FakeFleet.h"

namespace
{
    using namespace ompl_pushr;

    const char *kUsage =
        "usage: pushr_fake_car --config BRIDGE.yaml --scenario SCENARIO.yaml [ROS remappings]\n"
        "Simulates the cars of BRIDGE.yaml (at the scenario's starts) and the scenario's blocks behind the\n"
        "cars' topics; see hw_bridge/README.md";

    class FakeCarNode
    {
    public:
        FakeCarNode(ros::NodeHandle &node, ros_glue::RunFiles files)
            : files_(std::move(files)),
              fleet_(files_.scenario, fakeFleetStarts(files_.scenario, files_.config.fake), files_.scenario.physics,
                     files_.config.fake)
        {
            const BridgeConfig &config = files_.config;
            for (std::size_t i = 0; i < config.carCount(); ++i)
            {
                const BridgeCar &car = config.cars[i];
                carPoses_.push_back(node.advertise<geometry_msgs::PoseStamped>(car.poseTopic, 10));
                commands_.push_back(node.subscribe<ackermann_msgs::AckermannDriveStamped>(
                    car.commandTopic, 10,
                    [this, i](const ackermann_msgs::AckermannDriveStamped::ConstPtr &m)
                    { fleet_.command(i, ros_glue::carControl(*m), ros_glue::seconds(ros::Time::now())); },
                    ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay()));
            }
            for (const Block &block : fleet_.blocks())
                blockPoses_.push_back(node.advertise<geometry_msgs::PoseStamped>("/" + block.name + "/block_pose", 10));
            status_ = node.advertise<std_msgs::String>("/pushr_fake_car/status", 1, true);
            physics_ = node.createTimer(ros::Duration(1.0 / config.fake.physicsRate),
                                        [this](const ros::TimerEvent &) { step(); });
            publisher_ = node.createTimer(ros::Duration(1.0 / config.fake.poseRate),
                                          [this](const ros::TimerEvent &) { publishPoses(); });
            ROS_INFO("pushr_fake_car: %zu cars and %zu blocks of %s", config.carCount(), fleet_.blocks().size(),
                     files_.scenario.name.c_str());
        }

    private:
        void step()
        {
            const double now = ros_glue::seconds(ros::Time::now());
            if (!fleet_.started())
                fleet_.start(now);
            fleet_.advanceTo(now);
            const std::size_t contacts = fleet_.simulator().contactEvents().size();
            if (contacts != reportedContacts_)
            {
                for (std::size_t k = reportedContacts_; k < contacts; ++k)
                {
                    const ContactEvent &event = fleet_.simulator().contactEvents()[k];
                    if (failsTrial(event.kind))
                        ROS_WARN("pushr_fake_car: %s contact (%d, %d) at %.2f s", toString(event.kind), event.first,
                                 event.second, event.time);
                }
                reportedContacts_ = contacts;
                publishStatus();
            }
        }

        void publishPoses()
        {
            if (!fleet_.started())
                return;
            if (!statusPublished_)
                publishStatus();
            const ros::Time stamp = ros::Time::now();
            const Simulator &simulator = fleet_.simulator();
            const std::string &frame = files_.config.frameId;
            for (std::size_t i = 0; i < carPoses_.size(); ++i)
            {
                // Motion capture sees its rigid body's origin, rearAxleOffset ahead of the rear axle.
                Pose2 pose = simulator.carPose(i);
                const double offset = files_.config.cars[i].rearAxleOffset;
                pose.x += offset * std::cos(pose.yaw);
                pose.y += offset * std::sin(pose.yaw);
                carPoses_[i].publish(ros_glue::poseMessage(pose, frame, stamp));
            }
            for (std::size_t j = 0; j < blockPoses_.size(); ++j)
                blockPoses_[j].publish(ros_glue::poseMessage(simulator.blockPose(j), frame, stamp));
        }

        /** Latched: whether a contact that fails a trial happened, and every contact so far. */
        void publishStatus()
        {
            const Simulator &simulator = fleet_.simulator();
            nlohmann::json status;
            status["failed"] = simulator.hasCollision();
            nlohmann::json contacts = nlohmann::json::array();
            for (const ContactEvent &event : simulator.contactEvents())
                contacts.push_back({{"kind", toString(event.kind)},
                                    {"first", event.first},
                                    {"second", event.second},
                                    {"time", event.time}});
            status["contacts"] = contacts;
            std_msgs::String message;
            message.data = status.dump();
            status_.publish(message);
            statusPublished_ = true;
        }

        ros_glue::RunFiles files_;
        FakeFleet fleet_;
        std::vector<ros::Publisher> carPoses_;
        std::vector<ros::Publisher> blockPoses_;
        std::vector<ros::Subscriber> commands_;
        ros::Publisher status_;
        ros::Timer physics_;
        ros::Timer publisher_;
        std::size_t reportedContacts_{0};
        bool statusPublished_{false};
    };
}  // namespace

int main(int argc, char **argv)
{
    return ros_glue::runNode(argc, argv, "pushr_fake_car", kUsage, {"config", "scenario"},
                             [](std::map<std::string, std::string> &options)
                             {
                                 ros_glue::RunFiles files =
                                     ros_glue::loadRunFiles(options["config"], options["scenario"], std::nullopt);
                                 ros::NodeHandle node;
                                 FakeCarNode fake(node, std::move(files));
                                 ros_glue::spinUntilStopped();
                                 ros_glue::flushAndShutdown();
                             });
}
