#ifndef OMPL_PUSHR_HW_BRIDGE_BRIDGE_CONFIG_H
#define OMPL_PUSHR_HW_BRIDGE_BRIDGE_CONFIG_H

#include <cstdint>
#include <string>
#include <vector>

#include "ompl_pushr/control/MPCParameters.h"
#include "ompl_pushr/sim/Simulator.h"

namespace ompl_pushr
{
    /** \brief One MuSHR car of the bridge. The k-th car of the configuration drives the k-th robot of the
        scenario (and of the plan), whatever its name. */
    struct BridgeCar
    {
        /** \brief The car's ROS name, e.g. "car30" (docs/original-pushr.md §6.3). */
        std::string name;
        /** \brief geometry_msgs/PoseStamped from motion capture; default /NAME/car_pose. */
        std::string poseTopic;
        /** \brief ackermann_msgs/AckermannDriveStamped to the car's mux; default
            /NAME/mux/ackermann_cmd_mux/input/navigation (priority 1, docs/original-pushr.md §6.1). */
        std::string commandTopic;
        /** \brief How far ahead of the rear axle, along the car's heading, the motion-capture frame's origin
            lies, metres (0 when the rigid body is calibrated to the rear axle, as it should be). Everything in
            ompl_pushr (plans, MPC, simulator) refers to the rear axle. */
        double rearAxleOffset{0.0};
    };

    /** \brief Which time a pose's age is measured from. */
    enum class PoseAgeSource
    {
        Stamp,   ///< the message's header.stamp (the capture time; arrival time if the stamp is zero)
        Arrival  ///< when the bridge received it (for a capture PC whose clock is not synchronised)
    };

    /** \brief "stamp" or "arrival". */
    const char *toString(PoseAgeSource source);

    /** \brief The bridge's safety rules (BridgeCore). */
    struct BridgeSafety
    {
        /** \brief A pose older than this (or stamped this far in the future) is stale: every car gets a zero
            command and the shared schedule holds until every pose is fresh again, seconds (the mux's own
            input timeout, docs/original-pushr.md §6.1). */
        double poseTimeout{0.2};
        PoseAgeSource poseAgeFrom{PoseAgeSource::Stamp};
        /** \brief Commanded |speed| never exceeds this, m/s (at least the MPC's speed). */
        double maxSpeed{0.5};
        /** \brief Commanded |steering| never exceeds this, rad (at least the MPC's free steering limit; the
            car's servo range must reach it: see hw_bridge/README.md). */
        double maxSteering{0.38};
        /** \brief Whether the plan starts only on a message on the start topic (otherwise as soon as every
            pose is fresh). */
        bool waitForStart{true};
        /** \brief A start is refused while a car is farther than this from its plan's start, metres. */
        double startPositionTolerance{0.3};
        /** \brief ... or turned more than this from it, rad. */
        double startYawTolerance{0.5};
        /** \brief The run is aborted (zero commands) when the schedule passes the plan's end by this much and a
            car has not finished, seconds. */
        double timeSlack{30.0};
        /** \brief After the end (finished or aborted) zero commands go on this long before the bridge falls
            silent, seconds. */
        double finalZeroDuration{0.5};
    };

    /** \brief The fake cars (FakeFleet, pushr_fake_car). */
    struct FakeFleetSettings
    {
        /** \brief Poses published per second (the MuSHR simulator's racecar_state rate). */
        double poseRate{20.0};
        /** \brief A command older than this is dropped (the car stops), seconds: the mux's timeout. */
        double commandTimeout{0.2};
        /** \brief Simulator control periods per second: commands are sampled at this rate. */
        double physicsRate{100.0};
        /** \brief Simulator physics steps per control period. */
        unsigned substeps{1};
        /** \brief The simulated actuators' deviation from the commands. */
        ActuationError actuation;
        /** \brief Seeds the actuation noise and the start perturbation. */
        std::uint64_t seed{0};
        /** \brief The fake cars start within this distance of the scenario's starts, metres (uniform over the
            disc; 0 = exactly there). */
        double startPerturbation{0.0};
    };

    /** \brief Everything the bridge and the fake cars read from their one YAML file. */
    struct BridgeConfig
    {
        std::vector<BridgeCar> cars;
        /** \brief Control periods per second: one MPC step for every car each period. */
        double rate{50.0};
        /** \brief std_msgs/Bool: true zeros every car at once and stops the schedule (latched until false and
            a new start). */
        std::string estopTopic{"/pushr/estop"};
        /** \brief std_msgs/Empty: starts (or, after an e-stop, resumes) the plan. */
        std::string startTopic{"/pushr/start"};
        /** \brief std_msgs/String: one JSON object per control period (state, schedule time, stale cars). */
        std::string statusTopic{"/pushr/bridge_status"};
        /** \brief The frame the poses are in (checked against the pose messages' frame_id unless empty). */
        std::string frameId{"map"};
        BridgeSafety safety;
        /** \brief The one MPC weight set of every car (the original read car1's for all, docs/original-pushr.md
            §5.1). Its physics and block size are the plan's and the scenario's, not read here. */
        MPCParameters mpc;
        /** \brief Wall-clock seconds allowed to plan from the cars' poses when no plan file is given. */
        double planningTimeLimit{30.0};
        FakeFleetSettings fake;

        std::size_t carCount() const { return cars.size(); }
    };

    /** \brief Reads a bridge configuration (see parseBridgeConfig()); throws InputError naming the file. */
    BridgeConfig loadBridgeConfig(const std::string &path);

    /** \brief Parses a bridge configuration:
        \code
        cars:                       # required, in the scenario's robot order
          - name: car30             # required
            pose_topic: /car30/car_pose                                 # optional (this default)
            command_topic: /car30/mux/ackermann_cmd_mux/input/navigation # optional (this default)
            rear_axle_offset: 0.0   # optional, metres
        rate: 50                    # Hz
        frame_id: map
        topics: {estop: /pushr/estop, start: /pushr/start, status: /pushr/bridge_status}
        safety: {pose_timeout: 0.2, pose_age_from: stamp, max_speed: 0.5, max_steering: 0.38,
                 wait_for_start: true, start_position_tolerance: 0.3, start_yaw_tolerance: 0.5,
                 time_slack: 30, final_zero_duration: 0.5}
        mpc: {...}                  # the keys of data/config/mpc.yaml (io/MPCParametersYaml.h)
        planning_time_limit: 30     # s
        fake_car: {pose_rate: 20, command_timeout: 0.2, physics_rate: 100, substeps: 1, seed: 0,
                   start_perturbation: 0.0, speed_gain: 1.0, steering_offset: 0.0}
        \endcode
        Every key but cars is optional. Unknown keys, wrong types, non-finite or out-of-range numbers, duplicate
        car names or topics, and clamps below what the MPC commands throw InputError with the key path. */
    BridgeConfig parseBridgeConfig(const std::string &yamlText, const std::string &sourceName);
}  // namespace ompl_pushr

#endif
