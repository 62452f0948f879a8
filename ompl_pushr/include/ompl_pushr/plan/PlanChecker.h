#ifndef OMPL_PUSHR_PLAN_PLAN_CHECKER_H
#define OMPL_PUSHR_PLAN_PLAN_CHECKER_H

#include <optional>

#include "ompl_pushr/plan/Plan.h"
#include "ompl_pushr/plan/PlanValidator.h"
#include "ompl_pushr/scenario/Scenario.h"
#include "ompl_pushr/state_spaces/CarKinematics.h"
#include "ompl_pushr/state_spaces/PushingPhysics.h"

namespace ompl_pushr
{
    /** \brief The MuSHR car's physical steering range, radians: its servo turns the front wheels up to about
        0.38 rad either way (docs/original-pushr.md §6.2); planners keep below it. */
    constexpr double kMushrSteeringLimit = 0.38;

    /** \brief Options of checkPlan(): the continuous check's options plus the physical limits a PuSHR plan is
        judged by. */
    struct PlanCheckerOptions : PlanValidatorOptions
    {
        /** \brief The continuous check's options \e common with the defaults below (implicit, so that a
            PlanValidatorOptions value serves where PlanCheckerOptions are expected). */
        PlanCheckerOptions(const PlanValidatorOptions &common = {}) : PlanValidatorOptions(common) {}

        /** \brief The physics to check against instead of the scenario's (a command-line override). */
        std::optional<PushingPhysics> physics;
        /** \brief The car's steering limit while not pushing, radians: its physical range, not a planner's
            choice. */
        double freeSteeringLimit{kMushrSteeringLimit};
        /** \brief The car's top speed, m/s. */
        double maxSpeed{kPaperSpeedLimit};
        /** \brief Relative slack on the minimum turning radius, for radii read back from rounded poses. */
        double radiusTolerance{1e-6};
        /** \brief The largest gap between bumper face and block face when a push starts, metres (the planner
            leaves CarGeometry::pushStandoff(), 0.03 m): the block is on the bumper within it. */
        double maxPushGap{0.05};
        /** \brief How far the block's centre may lie off the bumper's centre line when a push starts, metres:
            the stable-pushing limit assumes a centred block. */
        double pushCentringTolerance{0.01};
        /** \brief How far the block's sides may be turned from square to the bumper when a push starts, rad. */
        double pushSquareTolerance{0.05};
        /** \brief How close every block must end to its goal, metres (the paper's success criterion). */
        double blockGoalTolerance{0.1};
    };

    /** \brief Checks a PuSHR plan against its scenario, independently of the planner that made it: from the
        scenario and the robots' timed trajectories alone, continuously in time. It reads from the plan only
        what the plan states, and checks that too: the physics it was planned for (which must equal the
        scenario's, or options.physics) and who pushes which block (rounds and blocksOfRobot, each block
        exactly once); robot i's k-th push is its k-th run of Push-phase points (waits inside it included,
        ended by its next Approach or BackOff point), and carries blocksOfRobot[i][k]. It trusts no segment
        or segment problem. Checked, besides what validatePlan() of a multi-robot problem checks:
        - kinematics per phase: while pushing block b the arc radius is at least the physics' stable-pushing
          radius for b (PushingPhysics::stableTurningRadius()) and the car drives forwards; otherwise at least
          the car's radius at freeSteeringLimit; speed at most maxSpeed; no jumps;
        - each push starts with the block on the bumper (gap in [0, maxPushGap], centred within
          pushCentringTolerance, square within pushSquareTolerance); while pushed the block rides rigidly at
          that offset; afterwards it rests where it was left;
        - continuous collision of the physical body (Footprint::body()) and the carried block: no two cars
          overlap; no car or carried block overlaps an obstacle or a block at rest (a car may touch, never
          penetrate, the block it is about to push or has just delivered); everything stays inside the arena
          (Scenario::staticEnvironment());
        - every block ends within blockGoalTolerance of its goal. */
    PlanValidationReport checkPlan(const Scenario &scenario, const Plan &plan, const PlanCheckerOptions &options = {});

    /** \brief The plan validation PushrPlanner and the tests use: checkPlan(). */
    inline PlanValidationReport validatePlan(const Scenario &scenario, const Plan &plan,
                                             const PlanCheckerOptions &options = {})
    {
        return checkPlan(scenario, plan, options);
    }
}  // namespace ompl_pushr

#endif
