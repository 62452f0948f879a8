#ifndef OMPL_PUSHR_ABLATION_LOCAL_CONTROLLER_H
#define OMPL_PUSHR_ABLATION_LOCAL_CONTROLLER_H

#include <cstddef>
#include <string>
#include <vector>

#include "ompl_pushr/scenario/Scenario.h"
#include "ompl_pushr/sim/TrialController.h"
#include "ompl_pushr/state_spaces/PushingPhysics.h"
#include "ompl_pushr/validity/Environment.h"

namespace ompl_pushr
{
    /** \brief Every tunable of LocalController; the defaults are the original's NH-TTC configuration
        (`locl_sys.yaml`, docs/original-pushr.md §1.6) where it has one. */
    struct LocalControllerParameters
    {
        double speed{kPaperSpeedLimit};  ///< m/s, the fastest arcs (speed_lim 0.4)
        /** \brief Speeds sampled besides standing still, as fractions of speed. */
        std::vector<double> speedFractions{1.0, 0.5};
        unsigned steeringSamples{15};    ///< arcs per speed, evenly over [-limit, limit] (odd: straight)
        double freeSteeringLimit{0.4};   ///< rad, when not pushing (the original's 0.4)
        double goalHorizon{1.0};         ///< s, over which progress to the goal is scored
        double maxTimeToCollision{1.5};  ///< s, max_ttc: later collisions cost nothing
        double predictionStep{0.1};      ///< s, time step of the arc and collision predictions
        double robotRadius{0.25};        ///< m, a robot's disc about its body centre
        double safetyRadius{0.1};        ///< m, added to the sum of two robots' radii
        double collisionWeight{0.5};     ///< cost of a collision 1 s ahead (k / ttc - k / max_ttc), metres
        double timeWeight{0.05};         ///< m/s: reaching the goal one second later costs this much
        double headingWeight{0.5};       ///< weight of 1 - cos(heading error) at the goal, metres
        double headingRange{1.0};        ///< m, the heading term fades in over this distance from the goal
        double preGoalDistance{0.5};     ///< m, the waypoint behind the approach pose (the straight last stretch)
        double waypointTolerance{0.1};   ///< m, delivery_tolerance: the pre-goal counts as reached
        /** \brief The pre-goal also counts as reached once the car is on the pushing axis behind the block:
            within this lateral offset (m) and headingTolerance of the axis, at most preGoalDistance plus
            twice waypointTolerance behind the approach pose. */
        double corridorHalfWidth{0.15};
        double headingTolerance{0.5};  ///< rad
        double lateralWeight{2.0};     ///< driving in: weight of the lateral offset from the pushing axis
        /** \brief Reverse arcs at this fraction of speed (0: none), costing reverseWeight metres more: they
            only win when standing still would be hit, so a robot backs out of another's way. */
        double reverseFraction{0.5};
        double reverseWeight{0.2};
        /** \brief Dead-end recovery, at most this long (s; 0: none). A car whose waypoint lies inside its
            turning circle reaches it by no forward arc, and straight-line progress keeps it there. When, not
            pushing, standing still wins there even with the other robots ignored (it waits for nothing), the
            car backs out, each period along the free reverse arc (no predicted collision within goalHorizon)
            that brings the waypoint furthest out of the turning circle, until it lies waypointTolerance
            outside. */
        double recoveryTime{5.0};
        /** \brief Robot k weighs collisions (1 + yieldFactor k) times: a fixed order of courtesy that
            breaks the symmetric standoffs of identical reciprocal controllers (0: none). */
        double yieldFactor{1.0};
        /** \brief A robot that has stood still this long counts as finished (it has given up) until it moves
            again: once every robot stands still the trial is at a fixed point and ends. */
        double stallTime{3.0};
        double contactTolerance{0.03};  ///< m, the block counts as on the bumper
        double lostDistance{0.1};       ///< m, a block this far from the bumper is re-approached
        double goalTolerance{0.02};     ///< m, a block this close to its goal is delivered
        double releaseDistance{0.1};    ///< m, straight reverse away from a delivered block
    };

    /** \brief Where a LocalController is in its job. */
    enum class LocalPhase
    {
        ToPreGoal,  ///< driving to the waypoint behind the block's approach pose (preGoalDistance or farther)
        ToBlock,    ///< driving straight in until the block is on the bumper
        Push,       ///< pushing the block to its goal, steering inside the stable set
        Release,    ///< backing straight off the delivered block
        Done        ///< every block delivered: standing still
    };

    /** \brief "to-pre-goal", "to-block", "push", "release", "done". */
    const char *toString(LocalPhase phase);

    /** \brief The ablation study's LC baseline: a decentralised, NH-TTC-style local controller (Davis,
        Karamouzas, Guy, "NH-TTC: A gradient-based framework for generalized anticipatory collision avoidance",
        RSS 2020; the paper's Sec. V-A) for one robot, without any global plan.

        Every control period it samples constant-curvature arcs (steering evenly over [-limit, limit] at each
        sampled speed, and standing still) and takes the cheapest by
        - progress: the least over the goal horizon of (distance of the goal point to the goal + timeWeight *
          time), plus a heading term near the goal (and, driving in, the offset from the pushing axis);
        - time to collision: k / ttc - k / max_ttc, where ttc is the first predicted time at which the robot's
          disc comes within robotRadius * 2 + safetyRadius of another robot's (others move on at their current
          speed along their heading) while approaching it, its disc meets a block other than the one it
          carries or approaches, or its footprint leaves the arena or hits an obstacle.
        A car whose waypoint lies inside its turning circle and that waits for nothing backs out
        (recoveryTime). The goal is the robot's current waypoint: a pre-goal behind its next block on the
        block's pushing axis (preGoalDistance behind the approach pose, or farther for a car far off the axis:
        at least sqrt(4 R e - e^2) behind for a lateral offset e up to 2 R, R the turning radius, what a car
        merging onto the axis along two arcs needs), then the block itself (the approach pose,
        CarGeometry::standoffPose(), at the pushing steering limit), then, with the block on the bumper, the
        block's goal, scored at the block and with arcs inside the stable set only
        (PushingPhysics::stableSteeringLimit()). A delivered block is backed away from (the one reverse motion)
        and the next block of the robot's list follows. A block that falls off is approached again. The blocks
        are observed where they are (the simulator's poses), as the original's block marker. */
    class LocalController : public TrialController
    {
    public:
        /** \brief Robot controller for \e blocks (indices into \e allBlocks, in the order to push them), in
            \e environment with \e physics. Throws std::invalid_argument on unusable parameters. */
        LocalController(LocalControllerParameters parameters, PushingPhysics physics, Environment environment,
                        std::vector<Block> allBlocks, std::vector<int> blocks);

        /** \brief "LocalController", for log messages. */
        const std::string &getName() const { return name_; }

        /** \brief Plan-free: \e scheduleTime is ignored. */
        CarControl computeControl(const Simulator &world, std::size_t robot, double scheduleTime,
                                  const std::vector<OtherRobotState> &others) override;

        /** \brief Every block delivered, or standing still for stallTime (isStalled()). */
        bool isFinished() const override { return phase_ == LocalPhase::Done || isStalled(); }

        /** \brief Whether the robot has commanded no motion for stallTime seconds. */
        bool isStalled() const { return stillSince_ >= 0.0 && lastTime_ - stillSince_ >= parameters_.stallTime; }

        LocalPhase phase() const { return phase_; }

        /** \brief The block being approached or pushed (-1 when done). */
        int currentBlock() const { return next_ < blocks_.size() ? blocks_[next_] : -1; }

        const LocalControllerParameters &getParameters() const { return parameters_; }

    private:
        /** \brief Moves through the phases on what the robot sees. */
        void updatePhase(const Simulator &world, const Pose2 &pose);

        /** \brief The control of this period (computeControl() without the stall bookkeeping). */
        CarControl chooseControl(const Simulator &world, std::size_t robot, const std::vector<OtherRobotState> &others);

        /** \brief The sampled arcs: forward at every speed fraction and/or reverse, steering evenly over
            [-limit, limit]. */
        std::vector<CarControl> sampleControls(double limit, bool forward, bool reverse) const;

        /** \brief The cheapest of standing still and every sampled arc from \e pose. */
        CarControl bestControl(const Simulator &world, const Pose2 &pose, double limit,
                               const std::vector<OtherRobotState> &others, double collisionWeight) const;

        /** \brief How far the current waypoint lies outside the turning circle (of \e radius) on its side of
            \e pose, metres (negative inside: no forward arc reaches it). */
        double turningClearance(const Pose2 &pose, double radius) const;

        /** \brief The cost of holding \e control, from \e pose; any value >= \e bound once it is known to
            reach it. */
        double score(const Simulator &world, const Pose2 &pose, const CarControl &control,
                     const std::vector<OtherRobotState> &others, double collisionWeight, double bound) const;

        /** \brief Offset of \e pose from the current block's pushing axis: along it from the approach pose
            (negative = behind) and across it (m). */
        void axisOffsets(const Pose2 &pose, double &along, double &lateral) const;

        /** \brief The first predicted collision of \e control within maxTimeToCollision (+inf without). */
        double timeToCollision(const Simulator &world, const Pose2 &pose, const CarControl &control,
                               const std::vector<OtherRobotState> &others) const;

        std::string name_{"LocalController"};
        LocalControllerParameters parameters_;
        PushingPhysics physics_;
        Environment environment_;
        std::vector<Block> allBlocks_;
        std::vector<int> blocks_;
        std::size_t next_{0};
        LocalPhase phase_{LocalPhase::ToPreGoal};
        Pose2 goal_;                ///< the current waypoint (rear-axle pose, or the block's goal while pushing)
        Pose2 approach_;            ///< the current block's approach pose (its pushing axis)
        Pose2 releaseStart_;        ///< where the release began
        double pushSteering_{0.0};  ///< the stable-set limit of the current block
        double stillSince_{-1.0};   ///< when the robot last began to stand still (-1: it moves)
        double lastTime_{0.0};      ///< time of the last computeControl()
        double recoveryEnd_{-1.0};  ///< until when the car may back out of a dead end (-1: not recovering)
    };
}  // namespace ompl_pushr

#endif
