#ifndef OMPL_PUSHR_PLAN_PLAN_VIOLATION_H
#define OMPL_PUSHR_PLAN_PLAN_VIOLATION_H

#include <array>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace ompl_pushr
{
    /** \brief The kinds of defects the plan checkers (checkPlan(), validatePlan()) recognise. */
    enum class PlanViolationKind
    {
        MalformedPlan,      ///< wrong counts, an empty trajectory, a non-finite value, an inconsistent assignment
        WrongStart,         ///< the first point is not the robot's start at t = 0
        TimeOrder,          ///< times not strictly increasing
        NotACarMotion,      ///< the two poses are not joined by one straight or circular arc in the stated gear
        TooTightTurn,       ///< the arc's radius is below the minimum turning radius of the robot's phase
        ForbiddenReverse,   ///< reverse driving where it is not allowed (while pushing, or by a forward-only robot)
        TooFast,            ///< a step longer than speed * duration (a teleport)
        MovingWait,         ///< a point flagged Stopped whose next pose differs
        ObstacleCollision,  ///< a car or a block overlaps a static obstacle
        OutOfBounds,        ///< a car or a carried block leaves the arena (workspace grown by its margin)
        RobotOverlap,       ///< two cars (with the blocks they carry) overlap
        GoalMissed,         ///< a robot does not end at its goal (multi-robot problems)
        PhysicsMismatch,    ///< the plan was made for another physics than the one it is checked against
        BlockCollision,     ///< a car or a block it carries overlaps a block that is not carried, or two blocks overlap
        PushOffBumper,      ///< a push starts without the block on the bumper (gap, centring, squareness)
        BlockGoalMissed     ///< a block does not end within the tolerance of its goal
    };

    /** \brief Number of PlanViolationKind values. */
    constexpr std::size_t kPlanViolationKindCount = static_cast<std::size_t>(PlanViolationKind::BlockGoalMissed) + 1;

    /** \brief A short lower-case name of a violation kind ("robot overlap"). */
    const char *toString(PlanViolationKind kind);

    /** \brief One defect: what, who and when. */
    struct PlanViolation
    {
        PlanViolationKind kind{PlanViolationKind::MalformedPlan};
        /** \brief The robot concerned, or -1 (a defect of the plan as a whole, or of blocks alone). */
        int robot{-1};
        /** \brief The second robot of a robot overlap, or -1. */
        int otherRobot{-1};
        /** \brief When it happens, seconds on the plan clock; NaN for defects that have no time. */
        double time{std::numeric_limits<double>::quiet_NaN()};
        /** \brief What happens, in words ("body overlaps box obstacle 2 at (1.000, 2.000)"). */
        std::string what;

        /** \brief "robot 2, t = 3.500 s: <what>", "robots 0 and 1, t = ...: <what>", "t = ...: <what>" or
            "<what>". */
        std::string describe() const;
    };

    /** \brief What a plan check found; violations come in time order, those without a time first. */
    struct PlanValidationReport
    {
        /** \brief True when no violation was found. */
        bool valid{false};
        /** \brief The first few violations, human-readable: violations[i] is details[i].describe(). */
        std::vector<std::string> violations;
        /** \brief The same violations as data. */
        std::vector<PlanViolation> details;
        /** \brief Total number of violations found (violations lists at most maxReportedViolations). */
        std::size_t violationCount{0};
        /** \brief Violations counted by kind, indexed by PlanViolationKind. */
        std::array<std::size_t, kPlanViolationKindCount> countByKind{};
        /** \brief The least distance between two robots' footprints (with what they carry) over the plan, to
            within PlanValidatorOptions::clearanceResolution; infinity with fewer than two robots or when no two
            came within PlanValidatorOptions::clearanceHorizon of each other. */
        double minRobotDistance{std::numeric_limits<double>::infinity()};

        /** \brief Number of violations of one kind. */
        std::size_t count(PlanViolationKind kind) const { return countByKind[static_cast<std::size_t>(kind)]; }
    };
}  // namespace ompl_pushr

#endif
