#ifndef OMPL_PUSHR_STATE_SPACES_PUSHING_PHYSICS_H
#define OMPL_PUSHR_STATE_SPACES_PUSHING_PHYSICS_H

#include "ompl_pushr/state_spaces/CarGeometry.h"
#include "ompl_pushr/state_spaces/StablePushing.h"

namespace ompl_pushr
{
    /** \brief The one physics of a PuSHR problem: the car's geometry and the bumper-block-floor contact.
        Planner, MPC, plan checker and simulator all take it from the scenario (Scenario::physics), so the
        plan is made for the friction the world has:
        - stableSteeringLimit(): the largest steering angle at which a block stays on the bumper
          (StablePushing, limit-surface model);
        - the planner pushes at that limit minus its control margin (PushrPlannerParameters);
        - the MPC never steers beyond it while pushing (MPCParameters::pushSteeringLimit is only a cap
          below it);
        - the simulator moves blocks with the same friction and support (Simulator). */
    struct PushingPhysics
    {
        CarGeometry car;
        ContactModel contact;

        /** \brief The stable-pushing analysis for a block of side \e blockSize. */
        StablePushing stablePushing(double blockSize) const
        {
            return StablePushing(StablePushing::forCar(car, contact, blockSize));
        }

        /** \brief The largest steering angle (rad) that keeps a block of side \e blockSize on the bumper. */
        double stableSteeringLimit(double blockSize) const { return stablePushing(blockSize).steeringLimit(); }

        /** \brief The smallest rear-axle turning radius (m) that keeps a block of side \e blockSize on the bumper. */
        double stableTurningRadius(double blockSize) const { return stablePushing(blockSize).minimumTurningRadius(); }
    };
}  // namespace ompl_pushr

#endif
