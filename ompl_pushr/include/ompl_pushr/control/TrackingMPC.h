#ifndef OMPL_PUSHR_CONTROL_TRACKING_MPC_H
#define OMPL_PUSHR_CONTROL_TRACKING_MPC_H

#include <cstddef>
#include <string>
#include <vector>

#include <ompl/util/ClassForward.h>

#include "ompl_pushr/control/ControlLibrary.h"
#include "ompl_pushr/control/MPCParameters.h"
#include "ompl_pushr/control/ReferencePath.h"
#include "ompl_pushr/plan/Trajectory.h"
#include "ompl_pushr/state_spaces/CarKinematics.h"
#include "ompl_pushr/validity/Collision2D.h"
#include "ompl_pushr/validity/Environment.h"

namespace ompl_pushr
{
    OMPL_CLASS_FORWARD(TrackingMPC);

    /** \brief What one robot knows of another: its reference-point pose and its current signed speed.
        The MPC predicts it straight along its heading at that speed. */
    struct OtherRobotState
    {
        Pose2 pose;
        double speed{0.0};  ///< m/s, negative when reversing
    };

    /** \brief Where a TrackingMPC stands with its plan. */
    enum class TrackingState
    {
        NoPlan,    ///< no plan set: the MPC commands a stop
        Tracking,  ///< following the plan (moving or waiting on schedule)
        Finished   ///< the final pose is reached: the MPC commands a stop from now on
    };

    /** \brief "no-plan", "tracking" or "finished". */
    const char *toString(TrackingState state);

    /** \brief The outcome of the last TrackingMPC::computeControl() call. */
    struct TrackingStatus
    {
        TrackingState state{TrackingState::NoPlan};
        /** \brief Arc length of the progress point along the plan, metres. */
        double progress{0.0};
        /** \brief Total arc length of the plan, metres. */
        double planLength{0.0};
        /** \brief Distance from the robot to its progress point on the plan, metres. */
        double offPlanDistance{0.0};
        /** \brief How far the robot is behind the plan's schedule, metres of arc length (negative: ahead). */
        double scheduleLag{0.0};
        /** \brief The reference point: d_thr ahead of the progress point, or the cusp or goal if nearer. */
        Pose2 reference;
        /** \brief +1 forward, -1 reverse: the gear of the plan stretch being tracked. */
        int gear{1};
        /** \brief Whether the push profile (steering limit, footprint) is in force. */
        bool pushing{false};
        /** \brief Index of the chosen sequence in the library in force. */
        std::size_t rollout{ControlLibrary::stopIndex()};
        /** \brief Its cost (eq. 1). */
        double cost{0.0};
        /** \brief Whether it stays in the workspace (false only when no sequence does). */
        bool feasible{true};
    };

    /** \brief The decentralised sampling MPC of PuSHR that tracks one robot's timed plan and keeps clear of
        the other robots (Talia et al., Sec. IV-D; docs/original-pushr.md §5).

        @par Short description
        Every call scores each sequence of a fixed ControlLibrary, rolled out from the robot's pose over
        N steps of dt, by a_cte J_cte + a_time J_time + a_col J_col (eq. 1) and returns the first control
        of the cheapest:
        - J_cte: sum over the steps of the lateral offset from the plan (MPCParameters::crossTrackModel:
          at the plan sample nearest to each rollout pose, or the original's line through the reference
          point);
        - J_time: sum over the steps of (v * lateness)^2, where lateness is the step's time (minus
          MPCParameters::timingOffset) minus the time the plan's schedule is where the rollout is (zero
          anywhere inside a wait there, negative when early). With a plan at constant speed v this is the
          original's v (t_r - j dt - t_now) - ate_j, the paper's eq. 2 (reference along-track error "as a
          function of time resulting from the robot's planned path" minus the rollout's), and unlike a
          distance it keeps growing for a robot that is stuck behind: no deadlock after the plan ends;
        - J_col: sum over the steps and the other robots (predicted at constant velocity along their
          heading) of 2 - d / scale within the cutoff (eq. 3 in the original's form).
        A moving rollout stops where the plan next stops (a wait the plan has not left when the step
        begins, a cusp, the goal) instead of overshooting it: the receding horizon starts it again once the
        schedule moves on. So a robot drives onto its wait point and its goal instead of stalling short of
        them, and leaves a wait exactly when its plan does.
        Sequences whose footprint leaves the workspace (or, optionally, hits a static obstacle) at any step
        are infeasible, and so (MPCParameters::yieldToOthers) are moving sequences whose footprint meets
        another robot's body, predicted as for J_col, in the first yieldSteps steps: the robot stops for a
        robot in its way instead of counting on a_col alone; only if all are, the one that stays feasible longest is
       taken.

        The progress point is the plan sample nearest to the robot within a window ahead of the previous
        one (monotone), restricted to the current gear run; the reference point lies d_thr further, clipped
        at the run's end, and bounds the stretch of plan the rollouts are scored against. At the end of a
        run (a cusp) the gear changes once the robot is within gearSwitchTolerance of it or has passed it;
        at the end of the last run the robot has finished and stops for good. Moving sequences drive at
        +-v in the run's gear (reverse rollouts are the forward ones mirrored); the stop sequence lets a
        robot that is ahead of its schedule wait. While the plan up to the reference point pushes a block,
        the push library (MPCParameters::pushSteeringLimit) and the push footprint are used.

        I/O-free and allocation-free per call (buffers grow only when more robots are reported than ever
        before), so it runs unchanged in the simulator and on the cars (hw_bridge). Not thread-safe: one
        instance per robot.

        @par External documentation
        E. Talia, N. Thareja, C. Mavrogiannis, M. Schmittle, S. S. Srinivasa, PuSHR: A Multirobot System
        for Nonprehensile Rearrangement, IEEE/RSJ IROS 2023, Sec. IV-D. */
    class TrackingMPC
    {
    public:
        /** \brief Builds the two control libraries (free and push) from \e parameters. Throws
            std::invalid_argument on unusable parameters. */
        explicit TrackingMPC(const MPCParameters &parameters = {}, Environment environment = {});

        /** \brief Uses prebuilt libraries (shared between the robots of a trial), which must have been made
            by makeLibrary() from the same parameters. */
        TrackingMPC(const MPCParameters &parameters, Environment environment, ControlLibraryPtr freeLibrary,
                    ControlLibraryPtr pushLibrary);

        /** \brief The library TrackingMPC builds for a phase from \e parameters. */
        static ControlLibraryPtr makeLibrary(const MPCParameters &parameters, bool pushing);

        /** \brief What makeLibrary() builds the library of a phase from. */
        static ControlLibrary::Parameters libraryParameters(const MPCParameters &parameters, bool pushing);

        /** \brief "TrackingMPC", for log messages. */
        const std::string &getName() const { return name_; }

        /** \brief Replaces the plan to track (times in seconds since the plan starts) and restarts progress
            at its beginning. Throws std::invalid_argument on an empty or malformed trajectory. */
        void setPlan(const Trajectory &plan);

        /** \brief Drops the plan: computeControl() commands a stop. */
        void clearPlan();

        /** \brief The control for the robot at \e pose at \e time (seconds since the plan starts), given
            the other robots' current states. */
        CarControl computeControl(const Pose2 &pose, double time, const std::vector<OtherRobotState> &others);

        /** \brief The status after the last computeControl(). */
        const TrackingStatus &getStatus() const { return status_; }

        /** \brief Whether the final pose has been reached. */
        bool isFinished() const { return status_.state == TrackingState::Finished; }

        const MPCParameters &getParameters() const { return parameters_; }
        const Environment &getEnvironment() const { return environment_; }
        const ReferencePath &getReferencePath() const { return path_; }

        /** \brief The library of a phase. */
        const ControlLibrary &getLibrary(bool pushing) const { return pushing ? *pushLibrary_ : *freeLibrary_; }

        /** \brief World pose after step \e step + 1 of sequence \e sequence in the last call (for tests and
            drawings). */
        Pose2 lastRolloutPose(std::size_t sequence, unsigned step) const
        {
            Pose2 pose = rolloutPoses_[sequence * parameters_.horizonSteps + step];
            pose.yaw = normalizeAngle(pose.yaw);
            return pose;
        }

        /** \brief Cost of every sequence in the last call. */
        const std::vector<double> &lastCosts() const { return costs_; }

        /** \brief Steps each sequence stayed feasible in the last call (horizonSteps = feasible throughout). */
        const std::vector<unsigned> &lastFeasibleSteps() const { return feasibleSteps_; }

    private:
        /** \brief Moves the progress point, changes gear at cusps, detects the goal. */
        void updateProgress(const Pose2 &pose);

        /** \brief Whether the box lies in the workspace (bounds policy) and, if asked, clear of obstacles. */
        bool isFeasible(const BoxFrame &box, const Pose2 &pose) const;
        /** Whether a rollout box at \e step meets another robot's predicted body. */
        bool meetsOther(const BoxFrame &box, unsigned step, unsigned yieldSteps, std::size_t otherCount) const;
        /** After a stop was chosen: when no moving rollout is feasible and the cusp ending the current run is
            within MPCParameters::blockedCuspTolerance, moves on to the next run and returns true. */
        bool changesGearBeforeBlockedCusp(const Pose2 &pose);

        std::string name_{"TrackingMPC"};
        MPCParameters parameters_;
        Environment environment_;
        std::vector<BoxFrame> obstacleFrames_;
        ControlLibraryPtr freeLibrary_;
        ControlLibraryPtr pushLibrary_;

        ReferencePath path_;
        std::size_t run_{0};
        std::size_t progress_{0};
        TrackingStatus status_;

        // Per-call buffers, sized once.
        std::vector<Pose2> rolloutPoses_;
        std::vector<double> costs_;
        std::vector<unsigned> feasibleSteps_;
        std::vector<double> stopArcLength_;
        std::vector<double> predictedX_;
        std::vector<double> predictedY_;
        /** \brief The others' bodies at the first yieldSteps steps, [other * yieldSteps + step]. */
        std::vector<BoxFrame> predictedBodies_;
    };
}  // namespace ompl_pushr

#endif
