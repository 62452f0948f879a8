// The bridge's YAML configuration: defaults, every section, and clear errors naming the key.
#include <gtest/gtest.h>

#include "ompl_pushr/hw_bridge/BridgeConfig.h"
#include "ompl_pushr/io/InputError.h"
#include "support/TestData.h"

namespace ompl_pushr
{
    namespace
    {
        /** The InputError's key and problem for \e text, or "" when it parses. */
        std::string errorOf(const std::string &text)
        {
            try
            {
                parseBridgeConfig(text, "bridge.yaml");
            }
            catch (const InputError &error)
            {
                EXPECT_EQ(error.file(), "bridge.yaml");
                return error.key() + ": " + error.problem();
            }
            return "";
        }
    }  // namespace

    TEST(BridgeConfig, DefaultsFollowTheCarNames)
    {
        const BridgeConfig config = parseBridgeConfig("cars: [{name: car30}, {name: car31}]", "bridge.yaml");
        ASSERT_EQ(config.carCount(), 2u);
        EXPECT_EQ(config.cars[0].poseTopic, "/car30/car_pose");
        EXPECT_EQ(config.cars[1].commandTopic, "/car31/mux/ackermann_cmd_mux/input/navigation");
        EXPECT_DOUBLE_EQ(config.rate, 50.0);
        EXPECT_DOUBLE_EQ(config.safety.poseTimeout, 0.2);
        EXPECT_EQ(config.safety.poseAgeFrom, PoseAgeSource::Stamp);
        EXPECT_TRUE(config.safety.waitForStart);
        EXPECT_DOUBLE_EQ(config.mpc.crossTrackWeight, MPCParameters{}.crossTrackWeight);
        EXPECT_DOUBLE_EQ(config.fake.poseRate, 20.0);
    }

    TEST(BridgeConfig, ReadsEverySection)
    {
        const BridgeConfig config = parseBridgeConfig(R"(
cars:
  - name: car1
    pose_topic: /optitrack/car1/pose
    command_topic: /car1/nav
    rear_axle_offset: 0.12
rate: 40
frame_id: world
topics: {estop: /lab/estop, start: /lab/go, status: /lab/status}
safety: {pose_timeout: 0.1, pose_age_from: arrival, max_speed: 0.6, max_steering: 0.4, wait_for_start: false,
         start_position_tolerance: 0.2, start_yaw_tolerance: 0.3, time_slack: 10, final_zero_duration: 1}
mpc: {cross_track_weight: 150, timing_weight: 25, collision_weight: 10}
planning_time_limit: 5
fake_car: {pose_rate: 30, command_timeout: 0.25, physics_rate: 200, substeps: 2, seed: 9,
           start_perturbation: 0.05, speed_gain: 0.9, steering_offset: 0.01}
)",
                                                      "bridge.yaml");
        EXPECT_EQ(config.cars[0].poseTopic, "/optitrack/car1/pose");
        EXPECT_EQ(config.cars[0].commandTopic, "/car1/nav");
        EXPECT_DOUBLE_EQ(config.cars[0].rearAxleOffset, 0.12);
        EXPECT_DOUBLE_EQ(config.rate, 40.0);
        EXPECT_EQ(config.frameId, "world");
        EXPECT_EQ(config.estopTopic, "/lab/estop");
        EXPECT_EQ(config.startTopic, "/lab/go");
        EXPECT_EQ(config.statusTopic, "/lab/status");
        EXPECT_DOUBLE_EQ(config.safety.poseTimeout, 0.1);
        EXPECT_EQ(config.safety.poseAgeFrom, PoseAgeSource::Arrival);
        EXPECT_DOUBLE_EQ(config.safety.maxSpeed, 0.6);
        EXPECT_DOUBLE_EQ(config.safety.maxSteering, 0.4);
        EXPECT_FALSE(config.safety.waitForStart);
        EXPECT_DOUBLE_EQ(config.safety.startPositionTolerance, 0.2);
        EXPECT_DOUBLE_EQ(config.safety.startYawTolerance, 0.3);
        EXPECT_DOUBLE_EQ(config.safety.timeSlack, 10.0);
        EXPECT_DOUBLE_EQ(config.safety.finalZeroDuration, 1.0);
        EXPECT_DOUBLE_EQ(config.mpc.crossTrackWeight, 150.0);
        EXPECT_DOUBLE_EQ(config.mpc.timingWeight, 25.0);
        EXPECT_DOUBLE_EQ(config.mpc.collisionWeight, 10.0);
        EXPECT_DOUBLE_EQ(config.planningTimeLimit, 5.0);
        EXPECT_DOUBLE_EQ(config.fake.poseRate, 30.0);
        EXPECT_DOUBLE_EQ(config.fake.commandTimeout, 0.25);
        EXPECT_DOUBLE_EQ(config.fake.physicsRate, 200.0);
        EXPECT_EQ(config.fake.substeps, 2u);
        EXPECT_EQ(config.fake.seed, 9u);
        EXPECT_DOUBLE_EQ(config.fake.startPerturbation, 0.05);
        EXPECT_DOUBLE_EQ(config.fake.actuation.speedGain, 0.9);
        EXPECT_DOUBLE_EQ(config.fake.actuation.steeringOffset, 0.01);
    }

    TEST(BridgeConfig, TheBundledConfigurationsLoad)
    {
        for (const char *name : {"ex1_sim.yaml", "lab_4cars.yaml"})
        {
            const BridgeConfig config = loadBridgeConfig(test::sourceDir() + "/hw_bridge/config/" + name);
            EXPECT_GE(config.carCount(), 2u) << name;
        }
    }

    TEST(BridgeConfig, ErrorsNameTheKey)
    {
        EXPECT_EQ(errorOf("rate: 50"), "cars: must list at least one car");
        EXPECT_EQ(errorOf("cars: []"), "cars: must list at least one car");
        EXPECT_EQ(errorOf("cars: [{pose_topic: /a}]"), "cars[0].name: is required");
        EXPECT_EQ(errorOf("cars: [{name: car1, colour: red}]"), "cars[0].colour: is not a known key");
        EXPECT_EQ(errorOf("cars: [{name: car1}]\nrat: 50"), "rat: is not a known key");
        EXPECT_EQ(errorOf("cars: [{name: car1}]\nrate: fast"), "rate: must be a number");
        EXPECT_EQ(errorOf("cars: [{name: car1}]\nrate: .nan"), "rate: must lie in [1, 1000]");
        EXPECT_EQ(errorOf("cars: [{name: car1}]\nsafety: {pose_timeout: 0}"),
                  "safety.pose_timeout: must lie in (0, 10]");
        EXPECT_EQ(errorOf("cars: [{name: car1}]\nsafety: {pose_age_from: mocap}"),
                  "safety.pose_age_from: must be stamp or arrival");
        EXPECT_EQ(errorOf("cars: [{name: car1}]\nsafety: {wait_for_start: maybe}"),
                  "safety.wait_for_start: must be true or false");
        EXPECT_EQ(errorOf("cars: [{name: car1}, {name: car1}]"), "cars[1].name: names a car twice");
        EXPECT_EQ(errorOf("cars: [{name: car1}, {name: car2, pose_topic: /car1/car_pose}]"),
                  "cars[1].pose_topic: is used twice");
        EXPECT_EQ(errorOf("cars: [{name: 'car 1'}]").substr(0, 22), "cars[0].name: must be ");
        EXPECT_EQ(errorOf("cars: [{name: car1}]\nfake_car: {substeps: 0}"),
                  "fake_car.substeps: must be an integer in [1, 1000]");
        EXPECT_EQ(errorOf("cars: [{name: car1}]\ncars: [{name: car2}]"), "cars: is given twice");
        EXPECT_EQ(errorOf("cars: [{name: car1}\n").substr(0, 5), "line ");
    }

    TEST(BridgeConfig, ClampsBelowTheMpcAreRefused)
    {
        EXPECT_EQ(errorOf("cars: [{name: car1}]\nsafety: {max_speed: 0.3}"),
                  "safety.max_speed: is below mpc.speed 0.400000: every command would be clipped");
        EXPECT_EQ(errorOf("cars: [{name: car1}]\nsafety: {max_steering: 0.3}").substr(0, 39),
                  "safety.max_steering: is below mpc.free_");
        EXPECT_EQ(errorOf("cars: [{name: car1}]\nsafety: {max_speed: 0.3}\nmpc: {speed: 0.3}"), "");
    }

    TEST(BridgeConfig, MpcErrorsComeFromTheMpcLoader)
    {
        try
        {
            parseBridgeConfig("cars: [{name: car1}]\nmpc: {cross_track_wieght: 1}", "bridge.yaml");
            FAIL() << "accepted a typo in mpc";
        }
        catch (const InputError &error)
        {
            EXPECT_EQ(error.file(), "bridge.yaml (mpc)");
            EXPECT_NE(error.key().find("cross_track_wieght"), std::string::npos);
        }
    }

    TEST(BridgeConfig, LoadingAMissingFileNamesIt)
    {
        try
        {
            loadBridgeConfig("/nonexistent/bridge.yaml");
            FAIL();
        }
        catch (const InputError &error)
        {
            EXPECT_EQ(error.file(), "/nonexistent/bridge.yaml");
        }
    }
}  // namespace ompl_pushr
