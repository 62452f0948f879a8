#ifndef OMPL_PUSHR_PLAN_PLAN_VALIDATOR_H
#define OMPL_PUSHR_PLAN_PLAN_VALIDATOR_H

#include <array>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "ompl_pushr/multirobot/MultiRobotProblem.h"
#include "ompl_pushr/plan/Trajectory.h"

namespace ompl_pushr
{
    /** \brief Options of validatePlan(). */
    struct PlanValidatorOptions
    {
        /** \brief Seconds between the instants checked along a motion and between robots. */
        double timeResolution{0.05};
        /** \brief Slack on every comparison, in metres, radians and seconds. */
        double tolerance{1e-6};
        /** \brief Whether every robot must end at its goal. */
        bool requireGoals{true};
        /** \brief How many violations are described in PlanValidationReport::violations (all are counted). */
        std::size_t maxReportedViolations{20};
    };

    /** \brief The kinds of defects validatePlan() recognises. */
    enum class PlanViolationKind
    {
        MalformedPlan,      ///< wrong trajectory count, an empty trajectory, a non-finite value
        WrongStart,         ///< the first point is not the robot's start at t = 0
        TimeOrder,          ///< times not strictly increasing
        NotACarMotion,      ///< the two poses are not joined by one straight or circular arc in the stated gear
        TooTightTurn,       ///< the arc's radius is below the robot's minimum turning radius
        ForbiddenReverse,   ///< reverse driving by a robot that may not reverse
        TooFast,            ///< a step longer than speed * duration (a teleport)
        MovingWait,         ///< a point flagged Stopped whose next pose differs
        ObstacleCollision,  ///< the footprint overlaps an obstacle
        OutOfBounds,        ///< the footprint (or reference point) leaves the workspace
        RobotOverlap,       ///< two footprints overlap at a common time
        GoalMissed          ///< a robot does not end at its goal
    };

    /** \brief Number of PlanViolationKind values. */
    constexpr std::size_t kPlanViolationKindCount = static_cast<std::size_t>(PlanViolationKind::GoalMissed) + 1;

    /** \brief A short lower-case name of a violation kind ("robot overlap"). */
    const char *toString(PlanViolationKind kind);

    /** \brief What validatePlan() found. */
    struct PlanValidationReport
    {
        /** \brief True when no violation was found. */
        bool valid{false};
        /** \brief The first few violations, human-readable ("robot 2, t = 3.50 s: ..."). */
        std::vector<std::string> violations;
        /** \brief Total number of violations found (violations lists at most maxReportedViolations). */
        std::size_t violationCount{0};
        /** \brief Violations counted by kind, indexed by PlanViolationKind. */
        std::array<std::size_t, kPlanViolationKindCount> countByKind{};
        /** \brief The least distance between two robots' reference points over all checked instants
            (infinity with fewer than two robots). */
        double minRobotDistance{std::numeric_limits<double>::infinity()};

        /** \brief Number of violations of one kind. */
        std::size_t count(PlanViolationKind kind) const { return countByKind[static_cast<std::size_t>(kind)]; }
    };

    /** \brief Re-checks a multi-robot plan independently of the planner that made it.

        The geometry is FCL's (boxes for footprints and box obstacles, cylinders for discs) and the
        motion model is rebuilt from the poses, so a bug in the planners' own 2-D collision code or
        motion primitives shows up here instead of being confirmed by it. Checked:
        - one trajectory per robot, starting at its start at t = 0, times strictly increasing;
        - every step one car motion: a wait (no movement), or a straight or a single circular arc
          reconstructed from the two poses, driven in the point's gear, with radius at least the
          robot's minimum turning radius, reverse only if the robot allows it, and arc length at
          most speed * duration;
        - no footprint overlap with an obstacle and no leaving the workspace (per the Environment's
          bounds policy and margin) at every point and every \e timeResolution seconds along each motion;
        - no footprint overlap between two robots at any checked common instant (all trajectory
          times plus a grid of \e timeResolution); a robot whose trajectory has ended waits at its
          last pose;
        - every robot's last pose within the problem's goal tolerances (if \e requireGoals).

        Checking is discrete in time: contacts shorter than \e timeResolution can slip through. */
    PlanValidationReport validatePlan(const MultiRobotProblem &problem, const std::vector<Trajectory> &trajectories,
                                      const PlanValidatorOptions &options = {});
}  // namespace ompl_pushr

#endif
