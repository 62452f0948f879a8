#ifndef OMPL_PUSHR_PLAN_PLAN_H
#define OMPL_PUSHR_PLAN_PLAN_H

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "ompl_pushr/multirobot/MultiRobotProblem.h"
#include "ompl_pushr/plan/PlanValidator.h"
#include "ompl_pushr/plan/Trajectory.h"
#include "ompl_pushr/state_spaces/PushingPhysics.h"

namespace ompl_pushr
{
    /** \brief What a plan segment does. Every round of PuSHR is five segments: Approach (from the last
        round's poses, with a back-off in later rounds), FinalApproach (the straight last stretch to the
        block), Push, FinalPush (the straight last stretch of the push) and Release (the pushing cars back
        straight away from the blocks they delivered). */
    enum class SegmentKind
    {
        Approach,       ///< CL-CBS from the robots' poses to the pre-goals behind their blocks
        FinalApproach,  ///< straight from the pre-goal until the bumper meets the block
        Push,           ///< CL-CBS pushing the blocks to the pre-goals before their goals
        FinalPush,      ///< straight push onto the goal
        Release         ///< straight reverse away from the delivered block
    };

    /** \brief "approach", "final-approach", "push", "final-push" or "release". */
    const char *toString(SegmentKind kind);

    /** \brief One synchronised piece of a plan. Every robot starts it at \e startTime (no robot begins
        before the previous segment is over) and ends it at startTime + duration, so the robots'
        trajectories restricted to this window, shifted to start at 0, solve \e problem: that is what
        the multi-robot planner (or the straight-line construction) verified. */
    struct PlanSegment
    {
        SegmentKind kind{SegmentKind::Approach};
        unsigned round{0};      ///< 0-based assignment round
        double startTime{0.0};  ///< s since the plan starts
        double duration{0.0};   ///< s, the segment's makespan
        /** \brief Who made it: "CL-CBS", "prioritized" or "straight". */
        std::string planner;
        /** \brief The problem this segment solves, for re-validation: every robot (idle ones too), its
            profile (steering limit, reverse, footprint), the static obstacles and the blocks that are
            not carried, the starts and goals. */
        MultiRobotProblem problem;

        double endTime() const { return startTime + duration; }
    };

    /** \brief A complete PuSHR plan: the task assignment and, per robot, one timed trajectory of rear-axle
        poses whose points carry gear and phase, made of synchronised segments. Plain values; written
        and read as JSON by io/PlanJson.h. */
    struct Plan
    {
        std::string scenarioName;
        PlanningStatus status{PlanningStatus::Timeout};
        /** \brief Why it is not solved, or a one-line summary. */
        std::string message;

        /** \brief "ecbs-ta" or "given". */
        std::string assignmentSource;
        /** \brief rounds[r][i]: the block robot i pushes in round r, -1 if it is idle. */
        std::vector<std::vector<int>> rounds;
        /** \brief blocksOfRobot[i]: the blocks robot i pushes, in order. */
        std::vector<std::vector<int>> blocksOfRobot;

        /** \brief The physics the plan was made for (the scenario's, possibly overridden on the command line). */
        PushingPhysics physics;
        /** \brief pushSteering[b]: the steering limit (rad) block b is pushed with: the stable-pushing limit of
            \e physics for its size, minus the planner's control margin. */
        std::vector<double> pushSteering;

        /** \brief One trajectory per robot on the common clock, from t = 0 to the makespan. */
        std::vector<Trajectory> trajectories;
        std::vector<PlanSegment> segments;

        double makespan{0.0};        ///< s, end of the last segment
        double planningTime{0.0};    ///< s of wall-clock planning (assignment included)
        double assignmentTime{0.0};  ///< s of it spent on the task assignment

        /** \brief Whether the plan passed checkPlan() against its scenario (filled by the planner). */
        bool valid{false};
        /** \brief The first findings of checkPlan(), in time order. */
        std::vector<std::string> violations;
        /** \brief Least distance between two robots' bodies over the plan (PlanValidationReport). */
        double minRobotDistance{std::numeric_limits<double>::infinity()};

        bool solved() const { return status == PlanningStatus::Solved; }
        std::size_t robotCount() const { return trajectories.size(); }

        /** \brief The robots' trajectories inside segment \e index, shifted to start at t = 0: the input
            validatePlan() needs together with segments[index].problem. */
        std::vector<Trajectory> segmentTrajectories(std::size_t index) const;
    };

    /** \brief The trajectory's pose at time \e time: interpolated along the arc (or straight) joining the
        two surrounding points, held at the ends. */
    Pose2 poseAtTime(const Trajectory &trajectory, double time);
}  // namespace ompl_pushr

#endif
