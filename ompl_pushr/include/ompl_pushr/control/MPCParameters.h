#ifndef OMPL_PUSHR_CONTROL_MPC_PARAMETERS_H
#define OMPL_PUSHR_CONTROL_MPC_PARAMETERS_H

#include <optional>
#include <string>

#include "ompl_pushr/state_spaces/CarKinematics.h"
#include "ompl_pushr/state_spaces/PushingPhysics.h"
#include "ompl_pushr/validity/Footprint.h"

namespace ompl_pushr
{
    /** \brief What the cross-track term J_cte measures a rollout pose against. */
    enum class CrossTrackModel
    {
        /** The lateral offset from the plan itself, at the plan sample nearest to each rollout pose: the
            paper's J_cte(p_k, r_k) with a reference r_k per step (eq. 1). Exact on curves. */
        Path,
        /** The lateral offset from the line through the single reference point with its heading, as the
            original code (docs/original-pushr.md §5.5). On an arc this line departs from the plan by up to
            R (1 - cos(d_thr / R)), about 0.19 m for the free profile. */
        ReferenceLine
    };

    /** \brief "path" or "reference_line". */
    const char *toString(CrossTrackModel model);

    /** \brief An unusable parameter value: the member's YAML key (see io/MPCParametersYaml.h), what is
        wrong and the value. */
    struct MPCParameterProblem
    {
        std::string key;
        std::string problem;
        std::string value;
    };

    /** \brief The one explicit parameter set of TrackingMPC. The defaults are the paper's (Sec. IV-F, V)
        and the original code's where the paper is silent (docs/original-pushr.md §5.1), with the deliberate
        departures documented on each member. Loaded from YAML by io/MPCParametersYaml.h
        (data/config/mpc.yaml is the bundled copy of these defaults). */
    struct MPCParameters
    {
        /** \name Car and physics
            Not read from the MPC's YAML: they are the scenario's (Scenario::physics), set by whoever runs the
            MPC (TrialRunner, the hardware bridge), so that the MPC controls the car the plan was made for. */
        ///@{
        /** \brief The car (its wheelbase is the model the rollouts integrate, its padded footprints the
            feasibility boxes) and the contact (whose stable-pushing limit caps the push steering). */
        PushingPhysics physics;
        /** \brief Side of the blocks pushed, metres: sets the carrying footprint and the stable limit. */
        double blockSize{0.1};
        /** \brief v: speed of every moving rollout, m/s. The plans are made at this speed, so the MPC
            cannot catch up a delay, only wait when ahead (as the original). */
        double speed{kPaperSpeedLimit};
        ///@}

        /** \name Control library (ControlLibrary.h) */
        ///@{
        /** \brief K: sequences in each library, the stop sequence included (29 moving + 1 stop, as the
            original). */
        unsigned rolloutCount{30};
        /** \brief N: steps of one rollout. */
        unsigned horizonSteps{12};
        /** \brief dt: seconds per rollout step. N dt v = 0.6 m = d_thr, as the original's time horizon
            d_thr / v split into N steps. */
        double stepDuration{0.125};
        /** \brief Steering values of the mother set, evenly spread over [-limit, limit]; odd, so that
            straight is one of them. */
        unsigned steeringLevels{9};
        /** \brief Constant-steering blocks per sequence (the original's branching factor 3: 3 x 4 steps). */
        unsigned steeringBlocks{3};
        /** \brief Steering limit while not pushing, rad. 0.38 is the original MPC's range: it leaves
            0.066 rad of authority beyond the plans' 0.314 to correct errors on the tightest arcs, and the
            MuSHR servo reaches it (docs/original-pushr.md §6.2). */
        double freeSteeringLimit{0.38};
        /** \brief The car's steering range while pushing, rad (the servo's, as freeSteeringLimit). The MPC
            never steers beyond the physics' stable-pushing limit (physics.stableSteeringLimit(blockSize), 0.17
            rad by default) whatever this says: pushSteering() is the smaller of the two. The planner pushes
            at the stable limit minus a control margin, so that a robot that drifts to the outside of a push
            arc keeps the authority to come back (see
            TrackingMPCTest.SteeringAuthorityBeyondThePlanLetsAPushArcBeReachedFromInside). */
        double pushSteeringLimit{0.38};
        ///@}

        /** \name Reference */
        ///@{
        /** \brief d_thr: how far ahead of the progress point the reference point lies, metres (along the
            plan; clipped at gear changes and at the goal). The plan up to it is what the rollouts are
            scored against. */
        double lookAheadDistance{0.6};
        /** \brief The push library (steering within the stable-pushing limit) takes over this far before the
            plan's push begins, metres. The block touches the bumper only where the push begins; before that the
            car needs its full steering to finish the approach curve, and a push-limited car entering a short
            final straight meets its block askew and loses it. */
        double pushSteeringLead{0.15};
        /** \brief Arc length searched ahead of the current progress point for the next one, metres. */
        double progressWindow{1.0};
        /** \brief Spacing of the samples the plan is resampled into, metres. */
        double sampleSpacing{0.02};
        /** \brief What J_cte measures against. */
        CrossTrackModel crossTrackModel{CrossTrackModel::Path};
        ///@}

        /** \name Cost (paper eq. 1-3) */
        ///@{
        /** \brief a_cte: weight of the cross-track error (sum over steps of |lateral offset|, metres). */
        double crossTrackWeight{200.0};
        /** \brief a_time: weight of the timing error (sum over steps of the squared lateness, in metres of
            plan at speed v, of the rollout against the plan's schedule). */
        double timingWeight{20.0};
        /** \brief a_col: weight of the proximity to the other robots. */
        double collisionWeight{15.0};
        /** \brief Proximity cost of one other robot at distance d at one step: 2 - d / collisionScale while
            d <= collisionCutoff, else 0 (the original's form, docs/original-pushr.md §5.5; the paper's eq. 3 writes
            the hinge max(d_thr - d, 0)). Metres. */
        double collisionScale{0.5};
        /** \brief Distance beyond which another robot costs nothing, metres. */
        double collisionCutoff{0.75};
        /** \brief How many seconds behind its schedule the robot aims to be, s. The original's timing term
            v (t_r + 1.5 - j dt - t_now) amounts to 1.5 s (its horizon) of deliberate lag, which makes an
            on-schedule robot pause (docs/original-pushr.md §5.5); 0 tracks the schedule itself. */
        double timingOffset{0.0};
        ///@}

        /** \name Termination and gears */
        ///@{
        /** \brief The robot has finished once it is this close to the final pose (or has passed it), metres. */
        double goalTolerance{0.02};
        /** \brief The gear changes at a cusp of the plan once the robot is this close to it (or has passed
            it), metres (the original: 0.07 m). */
        double gearSwitchTolerance{0.05};
        /** \brief A car that no feasible moving rollout takes any closer to a cusp changes gear there anyway once
            it is this close, metres: a cusp the plan puts near a wall can be out of reach by a few centimetres
            for a car slightly off its plan, which would otherwise stand before it for good. */
        double blockedCuspTolerance{0.15};
        ///@}

        /** \name Feasibility */
        ///@{
        /** \brief Whether rollouts that hit the Environment's static obstacles are infeasible too (not only
            those that leave the workspace). */
        bool avoidObstacles{true};
        /** \brief How far the body (with the block while pushing) keeps from walls and obstacles in every
            rollout, m. The plans keep the padded planning footprint clear: the padding is the room for tracking
            error, and a controller held to it too would find no feasible move at all for a car a few
            centimetres off its plan in a tight passage, and stand there for good. */
        double obstacleClearance{0.01};
        ///@}

        /** \name Inter-robot avoidance beside a_col
            The plans keep the robots apart only when they are followed on schedule; these keep them apart
            when a perturbed start, the actuators or a block make one fall behind or stray. */
        ///@{
        /** \brief Yield: a moving rollout whose car body comes within yieldClearance of another robot's body
            (predicted at constant velocity along its heading) during the first yieldSteps steps is
            infeasible, so the robot stops rather than drive into it. The plans keep the padded footprints
            apart (at least 4 cm between bodies), so a robot on its plan never yields. */
        bool yieldToOthers{true};
        /** \brief Metres between two car bodies below which a rollout yields. */
        double yieldClearance{0.02};
        /** \brief Steps of the rollout the yield looks at (4 x 0.125 s = 0.5 s, 0.2 m at v). */
        unsigned yieldSteps{4};
        /** \brief Shared schedule: the plan clock every robot tracks slows to scheduleHoldRate while any
            robot is more than scheduleHoldLag seconds behind its schedule, and runs on at full rate once it has
            caught up (the plan re-timed by the hold), so that the robots keep the relative timing the plan was
            checked with. Applied by whoever runs the robots together (TrialRunner, the hardware bridge). */
        bool holdScheduleForLaggards{true};
        /** \brief Seconds behind schedule beyond which a robot holds the shared schedule. */
        double scheduleHoldLag{0.5};
        /** \brief Rate of the shared clock while held (plan seconds per second). Never 0: a robot that stands
            just behind its schedule, where waiting costs it less than moving, would wait for ever on a
            stopped clock. */
        double scheduleHoldRate{0.25};
        ///@}

        /** \brief Turns off every way the controller reacts to the other robots (the proximity term a_col,
            the yield and the shared schedule's hold), so that tracking alone is left: the ablation study's
            GP baseline. */
        void disableInterRobotAvoidance();

        /** \brief The steering while pushing: pushSteeringLimit, never above the stable-pushing limit. */
        double pushSteering() const;

        /** \brief The steering limit of a phase: pushSteering() when pushing, else freeSteeringLimit. */
        double steeringLimit(bool pushing) const { return pushing ? pushSteering() : freeSteeringLimit; }

        /** \brief The box a rollout keeps inside the arena (and clear of obstacles) in a phase: the car's body,
            or its body with the block while pushing, grown by obstacleClearance. */
        Footprint footprint(bool pushing) const
        {
            return (pushing ? Footprint::carryingBody(blockSize, physics.car) : Footprint::body(physics.car))
                .inflated(obstacleClearance);
        }

        /** \brief The first unusable value, or nothing when all are usable. */
        std::optional<MPCParameterProblem> findProblem() const;

        /** \brief Throws std::invalid_argument describing findProblem() unless there is none. */
        void validate() const;
    };
}  // namespace ompl_pushr

#endif
