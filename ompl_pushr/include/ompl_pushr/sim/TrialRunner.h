#ifndef OMPL_PUSHR_SIM_TRIAL_RUNNER_H
#define OMPL_PUSHR_SIM_TRIAL_RUNNER_H

#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include <ompl/util/ClassForward.h>

#include "ompl_pushr/control/ControlLibrary.h"
#include "ompl_pushr/control/MPCParameters.h"
#include "ompl_pushr/plan/Trajectory.h"
#include "ompl_pushr/scenario/Scenario.h"
#include "ompl_pushr/sim/Simulator.h"
#include "ompl_pushr/sim/TrialController.h"
#include "ompl_pushr/validity/Environment.h"

namespace ompl_pushr
{
    OMPL_CLASS_FORWARD(TrialRunner);

    /** \brief How a trial is run. */
    struct TrialOptions
    {
        /** \brief The one physics of the trial: TrialRunner gives it to the simulator and to every MPC
            (their own physics members are overwritten), so the world pushes as the controllers assume. */
        PushingPhysics physics;
        SimulatorParameters simulator;
        MPCParameters mpc;
        /** \brief Actuation error per robot: empty = ideal actuators, one entry = the same for every robot. */
        std::vector<ActuationError> actuation;
        /** \brief Simulated seconds after which the trial stops; 0 = timeSlack after the plans' end on the
            schedule clock (which MPCParameters::holdScheduleForLaggards slows while a robot lags behind). */
        double timeLimit{0.0};
        /** \brief Seconds allowed beyond the plans' end when timeLimit is 0. */
        double timeSlack{30.0};
        /** \brief A block has arrived when its centre is this close to its goal, metres (paper Sec. V-A). */
        double goalTolerance{kBlockGoalTolerance};
        /** \brief Record the poses at every control period in TrialMetrics::trace. */
        bool recordTrace{false};
    };

    /** \brief Poses over a trial, one sample per control period (and one at t = 0). */
    struct TrialTrace
    {
        std::vector<double> times;
        std::vector<std::vector<Pose2>> carPoses;    ///< [sample][robot]
        std::vector<std::vector<Pose2>> blockPoses;  ///< [sample][block]
    };

    /** \brief The outcome of one trial, with the paper's metrics (Sec. V-A).

        Success, as judged here: every block ends within goalTolerance (0.1 m) of its goal, and no contact
        that fails a trial happened (car-car, car-wall, car-obstacle or block-block; failsTrial()). The
        paper's definition is the first half; the original's simulation had neither walls nor block
        physics, and its success test looked at the cars only (docs/original-pushr.md §7). */
    struct TrialMetrics
    {
        /** \brief Every block ends within goalTolerance of its goal, and no failing contact happened. */
        bool success{false};
        /** \brief A failing contact happened (two car bodies, a car and a wall or obstacle, two blocks); the
            trial ended there. */
        bool collision{false};
        /** \brief The time limit came before every robot finished its plan. */
        bool timeout{false};
        /** \brief Seconds from the plan's start until the last block reached its goal region for good (NaN
            if a block is not in it at the end; 0 without blocks). */
        double makespan{std::numeric_limits<double>::quiet_NaN()};
        /** \brief Least distance between two robots' reference points over the trial, metres (+inf with one
            robot). */
        double minDistance{std::numeric_limits<double>::infinity()};
        /** \brief Final distance of each block's centre from its goal, metres. */
        std::vector<double> blockErrors;
        /** \brief When each block entered its goal region for good (NaN if it is not in it at the end). */
        std::vector<double> blockArrivalTimes;
        /** \brief Largest distance of each robot from its plan (its MPC's progress point) while tracking. */
        std::vector<double> maxOffPlanDistance;
        std::vector<Pose2> finalCarPoses;
        std::vector<Pose2> finalBlockPoses;
        /** \brief Simulated seconds. */
        double duration{0.0};
        /** \brief Simulated seconds the shared schedule was held for a robot behind it
            (MPCParameters::holdScheduleForLaggards). */
        double scheduleHeld{0.0};
        /** \brief The first collision of a car (time NaN and robots -1 without one; carB -1 for an obstacle
            or a wall). */
        SimulatorCollision firstCollision;
        /** \brief Every contact episode of the trial (Simulator::contactEvents()). */
        std::vector<ContactEvent> contacts;
        /** \brief The first contact that failed the trial, when collision is set. */
        std::optional<ContactEvent> failingContact;
        /** \brief Physics steps with a numerically degenerate contact (should be 0). */
        std::size_t unresolvedContacts{0};
        /** \brief Filled when TrialOptions::recordTrace is set. */
        TrialTrace trace;
    };

    /** \brief Runs PuSHR's execution stage on given plans: one TrackingMPC per robot (decentralised: each
        sees only its own plan and the others' current poses and speeds) driving a Simulator with the blocks,
        from given (possibly perturbed) starts, until every robot has finished, two collide, or time runs
        out. Thread-safe: run() keeps no state, so trials of a Monte-Carlo study can run in parallel on one
        runner (the control libraries are built once and shared). */
    class TrialRunner
    {
    public:
        /** \brief One plan per robot (times from 0), the blocks (start = where they are, goal = where they
            must go), and the static environment the MPCs keep to (bounds and obstacles; the blocks are
            simulated, not obstacles). Throws std::invalid_argument on unusable input. */
        TrialRunner(std::vector<Trajectory> plans, std::vector<Block> blocks, Environment environment,
                    TrialOptions options = {});

        /** \brief Robots without plans, each driven by the controller \e controllers makes for it, from
            \e starts (one per robot); the trial ends at options.timeLimit, which must be positive. The
            world, the physics, the contacts and the metrics are those of the plan-tracking trials. Throws
            std::invalid_argument on unusable input. */
        TrialRunner(std::vector<Pose2> starts, TrialControllerFactory controllers, std::vector<Block> blocks,
                    Environment environment, TrialOptions options);

        /** \brief A trial from the plans' own start poses. */
        TrialMetrics run(std::uint64_t seed = 0) const;

        /** \brief A trial with the robots starting at \e starts (one per plan); \e seed drives the actuation
            noise. */
        TrialMetrics run(const std::vector<Pose2> &starts, std::uint64_t seed) const;

        const TrialOptions &getOptions() const { return options_; }
        const std::vector<Trajectory> &getPlans() const { return plans_; }

        /** \brief The plans' start poses (the given starts without plans). */
        std::vector<Pose2> planStarts() const;

        /** \brief The latest time of any plan's last point, s (0 without plans). */
        double planEndTime() const;

    private:
        /** Whether a robot tracking its plan is too far behind for the shared clock to go on. */
        bool holdsSchedule(const std::vector<std::unique_ptr<TrialController>> &controllers) const;
        /** \brief OMPL_WARN if an actuation offset lets the applied push steering exceed the stable-pushing
            limit (the MPC itself never commands beyond it): such trials lose blocks by construction. */
        void warnIfPushesCannotHold() const;

        /** \brief Checks the options and sets the physics, the MPC's block size and the libraries. */
        void setUp();

        /** \brief The controllers of one trial: the factory's, or one TrackingMPC per plan. */
        std::vector<std::unique_ptr<TrialController>> makeControllers() const;

        std::vector<Trajectory> plans_;
        std::vector<Pose2> starts_;
        TrialControllerFactory controllerFactory_;
        std::vector<Block> blocks_;
        Environment environment_;
        TrialOptions options_;
        ControlLibraryPtr freeLibrary_;
        ControlLibraryPtr pushLibrary_;
    };

    /** \brief Starts moved uniformly within a disc of \e radius metres and turned uniformly within
        +-\e yawRange radians (the paper's Monte-Carlo perturbation, Sec. V-A: radius 0.05 m), from \e seed. */
    std::vector<Pose2> perturbStarts(const std::vector<Pose2> &starts, double radius, double yawRange,
                                     std::uint64_t seed);
}  // namespace ompl_pushr

#endif
