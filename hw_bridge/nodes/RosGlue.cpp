#include "RosGlue.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <csignal>
#include <iostream>

#include <ros/callback_queue.h>
#include <ros/ros.h>

#include "ompl_pushr/io/InputError.h"
#include "ompl_pushr/io/PlanJson.h"
#include "ompl_pushr/io/ScenarioLoader.h"

namespace ompl_pushr::ros_glue
{
    std::map<std::string, std::string> parseOptions(int argc, char **argv, const std::vector<std::string> &known,
                                                    const std::vector<std::string> &flags)
    {
        std::map<std::string, std::string> options;
        for (int i = 1; i < argc; ++i)
        {
            const std::string argument = argv[i];
            if (argument.rfind("--", 0) != 0)
                throw UsageError("unexpected argument '" + argument + "'");
            const std::string name = argument.substr(2);
            const bool isFlag = std::find(flags.begin(), flags.end(), name) != flags.end();
            if (!isFlag && std::find(known.begin(), known.end(), name) == known.end())
                throw UsageError("unknown option '" + argument + "'");
            if (options.count(name))
                throw UsageError("option '" + argument + "' given twice");
            if (isFlag)
            {
                options[name] = "true";
                continue;
            }
            if (i + 1 >= argc)
                throw UsageError("option '" + argument + "' needs a value");
            options[name] = argv[++i];
        }
        return options;
    }

    int runNode(int argc, char **argv, const char *name, const char *usage, const std::vector<std::string> &known,
                const std::function<void(std::map<std::string, std::string> &options)> &run)
    {
        ros::init(argc, argv, name, ros::init_options::NoSigintHandler);
        installStopHandler();
        std::map<std::string, std::string> options;
        try
        {
            options = parseOptions(argc, argv, known);
            if (!options.count("config") || !options.count("scenario"))
                throw UsageError("--config and --scenario are required");
        }
        catch (const UsageError &error)
        {
            std::cerr << name << ": " << error.what() << "\n" << usage << "\n";
            return kExitUsage;
        }
        try
        {
            run(options);
        }
        catch (const InputError &error)
        {
            std::cerr << name << ": " << error.what() << "\n";
            return kExitBadInput;
        }
        catch (const std::exception &error)
        {
            std::cerr << name << ": internal error: " << error.what() << "\n";
            return kExitInternal;
        }
        return kExitOk;
    }

    MPCParameters RunFiles::mpcParameters() const
    {
        MPCParameters mpc = config.mpc;
        mpc.physics = physics();
        // The carrying footprint and the push steering cap must hold for the largest block (as TrialRunner).
        if (!scenario.blocks.empty())
            mpc.blockSize = std::max_element(scenario.blocks.begin(), scenario.blocks.end(),
                                             [](const Block &a, const Block &b) { return a.size < b.size; })
                                ->size;
        return mpc;
    }

    RunFiles loadRunFiles(const std::string &configPath, const std::string &scenarioPath,
                          const std::optional<std::string> &planPath)
    {
        RunFiles files{loadBridgeConfig(configPath), loadScenario(scenarioPath), std::nullopt};
        const std::size_t cars = files.config.carCount();
        if (cars != files.scenario.robotCount())
            throw InputError(configPath, "cars",
                             "lists " + std::to_string(cars) + " cars but " + scenarioPath + " has " +
                                 std::to_string(files.scenario.robotCount()) + " robots",
                             std::to_string(cars));
        if (!planPath)
            return files;
        files.plan = readPlanJson(*planPath);
        const Plan &plan = *files.plan;
        if (!plan.solved())
            throw InputError(*planPath, "status", "is not a solved plan", toString(plan.status));
        if (plan.robotCount() != cars)
            throw InputError(*planPath, "trajectories",
                             "has " + std::to_string(plan.robotCount()) + " robots but " + configPath + " lists " +
                                 std::to_string(cars) + " cars",
                             std::to_string(plan.robotCount()));
        return files;
    }

    namespace
    {
        std::atomic<bool> stopRequested{false};

        void requestStop(int)
        {
            stopRequested = true;
        }
    }  // namespace

    void installStopHandler()
    {
        std::signal(SIGINT, requestStop);
        std::signal(SIGTERM, requestStop);
    }

    void spinUntilStopped()
    {
        while (ros::ok() && !stopRequested)
            ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(0.01));
    }

    void flushAndShutdown()
    {
        ros::WallDuration(0.2).sleep();
        ros::shutdown();
    }

    double seconds(const ros::Time &time)
    {
        return time.toSec();
    }

    std::optional<Pose2> planarPose(const geometry_msgs::Pose &pose)
    {
        const auto &q = pose.orientation;
        const double norm = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
        if (!std::isfinite(pose.position.x) || !std::isfinite(pose.position.y) || !(std::fabs(norm - 1.0) <= 1e-3))
            return std::nullopt;
        const double yaw = std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
        return Pose2{pose.position.x, pose.position.y, normalizeAngle(yaw)};
    }

    geometry_msgs::PoseStamped poseMessage(const Pose2 &pose, const std::string &frame, const ros::Time &stamp)
    {
        geometry_msgs::PoseStamped message;
        message.header.stamp = stamp;
        message.header.frame_id = frame;
        message.pose.position.x = pose.x;
        message.pose.position.y = pose.y;
        message.pose.orientation.z = std::sin(pose.yaw / 2.0);
        message.pose.orientation.w = std::cos(pose.yaw / 2.0);
        return message;
    }

    ackermann_msgs::AckermannDriveStamped driveMessage(const CarControl &control, const ros::Time &stamp)
    {
        ackermann_msgs::AckermannDriveStamped message;
        message.header.stamp = stamp;
        message.drive.speed = static_cast<float>(control.speed);
        message.drive.steering_angle = static_cast<float>(control.steering);
        return message;
    }

    CarControl carControl(const ackermann_msgs::AckermannDriveStamped &message)
    {
        return {message.drive.speed, message.drive.steering_angle};
    }
}  // namespace ompl_pushr::ros_glue
