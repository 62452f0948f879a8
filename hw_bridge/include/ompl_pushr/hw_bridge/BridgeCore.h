#ifndef OMPL_PUSHR_HW_BRIDGE_BRIDGE_CORE_H
#define OMPL_PUSHR_HW_BRIDGE_BRIDGE_CORE_H

#include <cstddef>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include <ompl/util/ClassForward.h>

#include "ompl_pushr/control/TrackingMPC.h"
#include "ompl_pushr/hw_bridge/BridgeConfig.h"
#include "ompl_pushr/plan/Trajectory.h"
#include "ompl_pushr/validity/Environment.h"

namespace ompl_pushr
{
    OMPL_CLASS_FORWARD(BridgeCore);

    /** \brief Where the bridge stands. */
    enum class BridgeState
    {
        WaitingForPoses,  ///< not every car's pose has arrived yet: nothing is published
        WaitingForStart,  ///< every pose has arrived; zero commands until a start is accepted
        Running,          ///< the MPCs drive the cars along the shared schedule
        Holding,          ///< a pose is stale: zero commands, the schedule holds until every pose is fresh
        EStopped,         ///< the e-stop is engaged: zero commands until it is released and a start comes
        Finished,         ///< every car reached its plan's end: zero commands, then silence
        Aborted           ///< the schedule ran past the plan's end plus the slack: zero commands, then silence
    };

    /** \brief "waiting-for-poses", "waiting-for-start", "running", "holding", "e-stopped", "finished", "aborted". */
    const char *toString(BridgeState state);

    /** \brief Makes the plans from the cars' rear-axle poses (one per car, in car order) when no plan file is
        given; returns one trajectory per car, or throws std::runtime_error saying why there is none. */
    using BridgePlanner = std::function<std::vector<Trajectory>(const std::vector<Pose2> &starts)>;

    /** \brief The ROS-free heart of pushr_bridge: the safety state machine, the shared schedule and one
        TrackingMPC per car. The node feeds it messages and calls tick() once per control period with the
        ROS time (simulated or wall), and publishes what tick() returns; tests drive it with plain numbers.

        Safety rules (hw_bridge/README.md):
        - nothing is published before every car's pose has arrived once;
        - a pose older than BridgeSafety::poseTimeout (or stamped that far in the future) at a tick makes that
          tick's commands zero for every car, and holds the shared schedule; once every pose is fresh the
          schedule resumes from where it held (re-timed: the plan's clock only runs while the cars are driven);
        - the e-stop zeros every car at once and stops the schedule; after its release the cars stay at zero
          until a start message (the schedule then resumes where it stopped);
        - every command is clamped to BridgeSafety::maxSpeed and maxSteering, non-finite ones become zero;
        - at the end (every MPC finished, or the schedule past the plan's end plus timeSlack) zero commands
          go on for finalZeroDuration, then the bridge falls silent;
        - the first start is refused unless every pose is fresh and every car stands within the start
          tolerances of its plan's start.

        The MPCs see each other as the original's do: the others' poses and the speeds last commanded to them
        (docs/original-pushr.md §7). Not thread-safe: the node calls it from one thread. */
    class BridgeCore
    {
    public:
        /** \brief Cars, safety rules and MPC weights from \e config; \e mpc is config.mpc with the plan's physics
            and the scenario's largest block size filled in; \e environment is the scenario's static world
            (arena and obstacles). Throws std::invalid_argument on unusable parameters. */
        BridgeCore(const BridgeConfig &config, const MPCParameters &mpc, Environment environment);

        /** \brief Fixed plans, one per car on the common clock (times from 0). Throws std::invalid_argument if
            the count does not match or a plan is malformed. */
        void setPlans(const std::vector<Trajectory> &plans);

        /** \brief Plans made at the first start from the cars' poses then (instead of setPlans()). */
        void setPlanner(BridgePlanner planner);

        /** \brief A pose message of car \e car: its frame's pose (the motion-capture origin, moved to the rear
            axle here), its stamp (0 = none) and when it arrived, seconds of ROS time. A non-finite pose is
            ignored. */
        void onPose(std::size_t car, const Pose2 &pose, double stamp, double arrival);

        /** \brief The e-stop topic: true engages it (zero at once: call currentCommands()), false releases it. */
        void onEStop(bool engaged);

        /** \brief The start topic: the next tick starts the plan (or resumes it after an e-stop) if it may. */
        void onStart();

        /** \brief One control period at ROS time \e now: advances the state and the schedule, runs the MPCs and
            returns the command of every car (empty when nothing must be published). */
        const std::vector<CarControl> &tick(double now);

        /** \brief What the last tick returned, or zero commands after onEStop(true) (empty before every pose has
            arrived). */
        const std::vector<CarControl> &currentCommands() const { return output_; }

        BridgeState state() const { return state_; }

        /** \brief Seconds of the shared schedule: the plan's clock, which runs only while Running. */
        double scheduleTime() const { return scheduleTime_; }

        /** \brief The cars whose pose was stale at the last tick (or has never arrived). */
        const std::vector<std::size_t> &staleCars() const { return staleCars_; }

        /** \brief The last notable event in one line (a refused start, a hold, the end, ...), for the log. */
        const std::string &message() const { return message_; }

        /** \brief Increments each time message() changes (an event repeated at once is counted once). */
        std::size_t messageCount() const { return messageCount_; }

        /** \brief When each car's last pose was taken (its stamp, or its arrival: BridgeSafety::poseAgeFrom), NaN
            before its first; a pose's age at a tick is the tick's time minus this. */
        const std::vector<double> &poseTimes() const { return poseTimes_; }

        /** \brief The rear-axle pose of each car (from its last pose message). */
        const std::vector<Pose2> &carPoses() const { return poses_; }

        /** \brief The MPC of car \e car (its status after the last tick). */
        const TrackingMPC &controller(std::size_t car) const { return controllers_[car]; }

        std::size_t carCount() const { return cars_.size(); }
        const BridgeSafety &getSafety() const { return safety_; }

    private:
        /** tick() without the bookkeeping of the speeds commanded. */
        void step(double now);
        /** Whether car \e car's pose is fresh at \e now. */
        bool isFresh(std::size_t car, double now) const;
        /** Starts (or resumes) the schedule if a start is due and allowed. */
        bool startIfRequested();
        /** Advances the schedule to \e now (if it ran during the last period), drives the cars, detects the end. */
        void runSchedule(double now, bool scheduleRan);
        /** Tries to start (or resume) the schedule; on refusal says why in message_. */
        bool tryStart();
        /** The MPC commands of every car at the current schedule time, clamped. */
        void drive();
        void setZero();
        void note(const std::string &message);

        std::vector<BridgeCar> cars_;
        BridgeSafety safety_;
        MPCParameters mpc_;
        Environment environment_;
        ControlLibraryPtr freeLibrary_;
        ControlLibraryPtr pushLibrary_;
        std::vector<TrackingMPC> controllers_;
        std::vector<Trajectory> plans_;
        BridgePlanner planner_;
        double planEnd_{0.0};

        std::vector<Pose2> poses_;
        std::vector<double> poseTimes_;  ///< the time each pose's age is measured from; NaN = never arrived
        std::vector<std::size_t> staleCars_;
        std::vector<CarControl> output_;
        std::vector<OtherRobotState> others_;
        /** The speed commanded to each car at the last tick: how the other MPCs predict it. */
        std::vector<double> lastSpeeds_;

        BridgeState state_{BridgeState::WaitingForPoses};
        bool allArrived_{false};
        bool started_{false};  ///< the plan has been started once (plans fixed, MPCs set)
        bool running_{false};  ///< started and not stopped by the e-stop since
        bool startRequested_{false};
        bool estop_{false};
        bool scheduleRan_{false};  ///< the schedule ran during the last tick (so it runs on from lastTick_)
        double lastTick_{0.0};
        double scheduleTime_{0.0};
        double endTime_{std::numeric_limits<double>::quiet_NaN()};
        std::string message_;
        std::size_t messageCount_{0};
    };
}  // namespace ompl_pushr

#endif
