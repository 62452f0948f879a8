#ifndef OMPL_PUSHR_HW_BRIDGE_ROS_GLUE_H
#define OMPL_PUSHR_HW_BRIDGE_ROS_GLUE_H

// What pushr_bridge and pushr_fake_car share: loading their files, their command line, and the conversions
// between ROS messages and ompl_pushr's plain values.
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <stdexcept>

#include <ackermann_msgs/AckermannDriveStamped.h>
#include <geometry_msgs/PoseStamped.h>

#include "ompl_pushr/hw_bridge/BridgeConfig.h"
#include "ompl_pushr/plan/Plan.h"
#include "ompl_pushr/scenario/Scenario.h"

namespace ompl_pushr::ros_glue
{
    /** \brief Exit codes, as the pushr CLI's. */
    enum ExitCode
    {
        kExitOk = 0,
        kExitBadInput = 1,
        kExitUsage = 2,
        kExitInternal = 4
    };

    /** \brief A bad command line: the message to print with the usage. */
    struct UsageError : std::runtime_error
    {
        using std::runtime_error::runtime_error;
    };

    /** \brief The main() of a node: ros::init() as \e name with the stop handler, the options (\e known; --config
        and --scenario are required), then \e run with them, which builds the node and spins. Prints a bad command
        line with \e usage (exit 2), bad input in one line (exit 1), any other failure as internal (exit 4). */
    int runNode(int argc, char **argv, const char *name, const char *usage, const std::vector<std::string> &known,
                const std::function<void(std::map<std::string, std::string> &options)> &run);

    /** \brief "--name value" options after ros::init() removed the ROS remappings; \e known lists the names
        (without "--") that are allowed, \e flags those that take no value. Throws UsageError. */
    std::map<std::string, std::string> parseOptions(int argc, char **argv, const std::vector<std::string> &known,
                                                    const std::vector<std::string> &flags = {});

    /** \brief The files a node runs on: the configuration, the scenario (the world: arena, obstacles, blocks,
        physics) and, for the bridge, the plan if one is given. Checks that they fit together (one car of the
        configuration per robot of the scenario and the plan; a solved plan). Throws InputError. */
    struct RunFiles
    {
        BridgeConfig config;
        Scenario scenario;
        std::optional<Plan> plan;

        /** \brief The plan's physics when a plan is given, else the scenario's. */
        const PushingPhysics &physics() const { return plan ? plan->physics : scenario.physics; }

        /** \brief config.mpc with the physics and the scenario's largest block size. */
        MPCParameters mpcParameters() const;
    };

    RunFiles loadRunFiles(const std::string &configPath, const std::string &scenarioPath,
                          const std::optional<std::string> &planPath);

    /** \brief SIGINT and SIGTERM end spinUntilStopped() (instead of roscpp's handler, which shuts ROS down at
        once, so that a node can still send its last messages). Call after ros::init(..., NoSigintHandler). */
    void installStopHandler();

    /** \brief Serves the callbacks until a stop signal arrives or ROS shuts down. */
    void spinUntilStopped();

    /** \brief Gives the last published messages a moment to leave, then shuts ROS down. */
    void flushAndShutdown();

    /** \brief Seconds of a ros::Time. */
    double seconds(const ros::Time &time);

    /** \brief The planar pose (x, y, yaw about z) of a pose message; nothing if it is not finite or its
        quaternion is not a unit one (within 1e-3). */
    std::optional<Pose2> planarPose(const geometry_msgs::Pose &pose);

    /** \brief A pose message in \e frame at \e stamp. */
    geometry_msgs::PoseStamped poseMessage(const Pose2 &pose, const std::string &frame, const ros::Time &stamp);

    /** \brief A drive command at \e stamp (steering_angle_velocity, acceleration, jerk 0: as fast as possible). */
    ackermann_msgs::AckermannDriveStamped driveMessage(const CarControl &control, const ros::Time &stamp);

    /** \brief The command a drive message carries. */
    CarControl carControl(const ackermann_msgs::AckermannDriveStamped &message);
}  // namespace ompl_pushr::ros_glue

#endif
