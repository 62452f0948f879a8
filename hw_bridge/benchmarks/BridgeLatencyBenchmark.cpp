// Pose-message-to-command latency of pushr_bridge with 4 cars (not a test: it prints figures).
//
// Starts a rosmaster of its own on a free loopback port and pushr_bridge on ex3's plan (4 cars), plays motion
// capture for the 4 cars (poses along the plan, stamped with their publication time) and records every
// command. A command's latency is from the publication of the newest pose its tick used to the command's
// arrival: the wait for the next control period, the MPC step of every car, and the transport both ways. The
// bridge's status gives, per tick, each pose's age at the tick and the tick's compute time.
//
// usage: benchmark_bridge_latency [--seconds S] [--mocap-rate HZ] [--rate HZ]
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <mutex>
#include <thread>
#include <tuple>

#include <ros/ros.h>
#include <std_msgs/Empty.h>
#include <std_msgs/String.h>

#include <nlohmann/json.hpp>

#include "RosGlue.h"
#include "RosProcesses.h"
#include "ompl_pushr/io/PlanJson.h"
#include "ompl_pushr/io/ScenarioLoader.h"
#include "ompl_pushr/pipeline/PushrPlanner.h"

namespace
{
    using namespace ompl_pushr;

    double percentile(std::vector<double> values, double q)
    {
        if (values.empty())
            return std::nan("");
        std::sort(values.begin(), values.end());
        const double position = q * static_cast<double>(values.size() - 1);
        const std::size_t low = static_cast<std::size_t>(std::floor(position));
        const std::size_t high = std::min(values.size() - 1, low + 1);
        return values[low] + (position - static_cast<double>(low)) * (values[high] - values[low]);
    }

    void printFigure(const std::string &name, const std::vector<double> &seconds)
    {
        std::cout << "  " << std::left << std::setw(34) << name << std::right << std::fixed << std::setprecision(2)
                  << "median " << std::setw(6) << 1e3 * percentile(seconds, 0.5) << " ms   p99 " << std::setw(6)
                  << 1e3 * percentile(seconds, 0.99) << " ms   max " << std::setw(6)
                  << 1e3 * *std::max_element(seconds.begin(), seconds.end()) << " ms   (" << seconds.size()
                  << " samples)\n";
    }

    struct Recorded
    {
        std::mutex mutex;
        /** Per tick stamp (ns): the status. */
        std::map<std::uint64_t, nlohmann::json> status;
        /** (car, tick stamp, arrival wall time). */
        std::vector<std::tuple<std::size_t, std::uint64_t, double>> commands;
    };
}  // namespace

int main(int argc, char **argv)
{
    double seconds = 20.0, mocapRate = 120.0, rate = 50.0;
    for (int i = 1; i + 1 < argc; i += 2)
    {
        const std::string name = argv[i];
        const double value = std::stod(argv[i + 1]);
        if (name == "--seconds")
            seconds = value;
        else if (name == "--mocap-rate")
            mocapRate = value;
        else if (name == "--rate")
            rate = value;
        else
        {
            std::cerr << "usage: benchmark_bridge_latency [--seconds S] [--mocap-rate HZ] [--rate HZ]\n";
            return 2;
        }
    }
    std::string why;
    if (!ros_testing::rosToolsAvailable(&why))
    {
        std::cerr << "benchmark_bridge_latency: " << why << "\n";
        return 1;
    }
    const std::filesystem::path folder = std::filesystem::path(OMPL_PUSHR_BINARY_DIR) / "benchmark_bridge_latency";
    std::filesystem::remove_all(folder);
    std::filesystem::create_directories(folder);
    const std::string scenarioPath = std::string(OMPL_PUSHR_SOURCE_DIR) + "/data/scenarios/ex3.yaml";
    const Scenario scenario = loadScenario(scenarioPath);
    const Plan plan = PushrPlanner().plan(scenario);
    if (!plan.solved() || plan.robotCount() != 4)
    {
        std::cerr << "benchmark_bridge_latency: ex3 did not plan for 4 cars: " << plan.message << "\n";
        return 1;
    }
    writePlanJson((folder / "plan.json").string(), plan);
    std::ofstream(folder / "bridge.yaml")
        << "cars: [{name: car1}, {name: car2}, {name: car3}, {name: car4}]\nrate: " << rate << "\n";

    ros_testing::RosMaster master(folder);
    master.exportEnvironment();
    ros::init(ros::M_string{}, "bridge_latency_benchmark", ros::init_options::NoSigintHandler);
    ros::start();
    ros::NodeHandle node;
    Recorded recorded;
    std::vector<ros::Publisher> poses;
    std::vector<ros::Subscriber> commands;
    for (std::size_t i = 0; i < 4; ++i)
    {
        const std::string car = "/car" + std::to_string(i + 1);
        poses.push_back(node.advertise<geometry_msgs::PoseStamped>(car + "/car_pose", 10));
        commands.push_back(node.subscribe<ackermann_msgs::AckermannDriveStamped>(
            car + "/mux/ackermann_cmd_mux/input/navigation", 100,
            [&recorded, i](const ackermann_msgs::AckermannDriveStamped::ConstPtr &m)
            {
                const double arrival = ros::WallTime::now().toSec();
                std::lock_guard<std::mutex> lock(recorded.mutex);
                recorded.commands.emplace_back(i, m->header.stamp.toNSec(), arrival);
            },
            ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay()));
    }
    ros::Subscriber status = node.subscribe<std_msgs::String>(
        "/pushr/bridge_status", 100,
        [&recorded](const std_msgs::String::ConstPtr &m)
        {
            nlohmann::json s = nlohmann::json::parse(m->data);
            const ros::Time stamp(s["stamp"][0].get<std::uint32_t>(), s["stamp"][1].get<std::uint32_t>());
            std::lock_guard<std::mutex> lock(recorded.mutex);
            recorded.status[stamp.toNSec()] = s;
        },
        ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay());
    ros::Publisher start = node.advertise<std_msgs::Empty>("/pushr/start", 1, true);
    ros::AsyncSpinner spinner(2);
    spinner.start();

    auto bridge = master.startNode("bridge", std::string(OMPL_PUSHR_BINARY_DIR) + "/bin/pushr_bridge",
                                   {"--config", (folder / "bridge.yaml").string(), "--scenario", scenarioPath, "--plan",
                                    (folder / "plan.json").string()});
    ros::WallDuration(2.0).sleep();  // the bridge connects
    std::cerr << "benchmark_bridge_latency: 4 cars, motion capture at " << mocapRate << " Hz, bridge at " << rate
              << " Hz, " << seconds << " s...\n";
    const ros::WallTime begin = ros::WallTime::now();
    bool started = false;
    for (long k = 0;; ++k)
    {
        const ros::WallTime due = begin + ros::WallDuration(static_cast<double>(k) / mocapRate);
        // Only forward: a late tick's negative WallDuration::sleep() sleeps for an unsigned-wrapped eternity.
        if (const ros::WallDuration ahead = due - ros::WallTime::now(); ahead > ros::WallDuration(0.0))
            ahead.sleep();
        const double elapsed = (due - begin).toSec();
        if (elapsed > seconds + 1.0)
            break;
        if (!started && elapsed > 1.0)
        {
            start.publish(std_msgs::Empty());
            started = true;
        }
        const ros::Time stamp = ros::Time::now();
        const double planTime = std::max(0.0, elapsed - 1.0);
        for (std::size_t i = 0; i < 4; ++i)
            poses[i].publish(ros_glue::poseMessage(poseAtTime(plan.trajectories[i], planTime), "map", stamp));
    }
    bridge->stop();
    spinner.stop();

    std::vector<double> latency, wait, compute, transport;
    {
        std::lock_guard<std::mutex> lock(recorded.mutex);
        for (const auto &[car, tick, arrival] : recorded.commands)
        {
            const auto found = recorded.status.find(tick);
            if (found == recorded.status.end() || found->second["state"] != "running")
                continue;
            const double tickTime = static_cast<double>(tick) * 1e-9;
            const double age = found->second["pose_age"][car].get<double>();
            latency.push_back(arrival - (tickTime - age));
            wait.push_back(age);
            transport.push_back(arrival - tickTime);
        }
        for (const auto &[tick, s] : recorded.status)
            if (s["state"] == "running")
                compute.push_back(s["compute_s"].get<double>());
    }
    if (latency.empty())
    {
        std::cerr << "benchmark_bridge_latency: no command while running; bridge log:\n" << bridge->log();
        return 1;
    }
    std::cout << "pushr_bridge latency, 4 cars (ex3), motion capture " << mocapRate << " Hz, control " << rate
              << " Hz, " << seconds << " s on " << std::thread::hardware_concurrency() << " cores:\n";
    printFigure("pose message -> command arrival", latency);
    printFigure("  pose age at the tick", wait);
    printFigure("  tick (4 MPC steps) compute", compute);
    printFigure("  tick -> command arrival", transport);
    ros::shutdown();
    return 0;
}
