#ifndef OMPL_PUSHR_VALIDITY_FOOTPRINT_VALIDITY_CHECKER_H
#define OMPL_PUSHR_VALIDITY_FOOTPRINT_VALIDITY_CHECKER_H

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>

#include "ompl_pushr/state_spaces/Pose2.h"
#include "ompl_pushr/validity/CollisionBackend.h"
#include "ompl_pushr/validity/Environment.h"
#include "ompl_pushr/validity/Footprint.h"

namespace ompl_pushr
{
    OMPL_CLASS_FORWARD(FootprintValidityChecker);

    /** \brief A state is valid when the car's rectangular footprint at the state's pose (rear axle)
        satisfies the environment's bounds policy and touches no obstacle.

        Works on any state space whose states are SE(2) states (SE2StateSpace, ReedsSheppStateSpace,
        DubinsStateSpace, PushReedsSheppStateSpace). The bounds of the state space are not consulted: the
        Environment's policy decides what may leave the workspace. clearance() is the exact signed
        distance (negative = penetration depth). The collision backend is chosen at construction (the
        fast 2-D default, or FCL as the reference) or shared between checkers; either is thread-safe. */
    class FootprintValidityChecker : public ompl::base::StateValidityChecker
    {
    public:
        /** \brief A checker for \e footprint in \e environment with its own backend of the given type (tuned
            for this footprint). Throws ompl::Exception if the space's states are not SE(2) states. */
        FootprintValidityChecker(const ompl::base::SpaceInformationPtr &si, Environment environment,
                                 Footprint footprint, CollisionBackendType backend = CollisionBackendType::Sat2D);

        /** \brief A checker for \e footprint over an existing (possibly shared) backend. */
        FootprintValidityChecker(const ompl::base::SpaceInformationPtr &si, CollisionBackendPtr backend,
                                 Footprint footprint);

        // The base class's overloads (with clearance, with a valid-state hint) stay visible.
        using ompl::base::StateValidityChecker::clearance;
        using ompl::base::StateValidityChecker::isValid;

        /** \brief Whether the footprint at the state's pose is collision-free and within bounds. */
        bool isValid(const ompl::base::State *state) const override;

        /** \brief Whether the footprint at \e pose is collision-free and within bounds, for planners that
            work on poses directly. */
        bool isValid(const Pose2 &pose) const { return !backend_->collides(footprint_, pose); }

        /** \brief Signed clearance of the footprint at the state's pose, metres (negative = penetration). */
        double clearance(const ompl::base::State *state) const override;

        /** \brief Signed clearance of the footprint at \e pose, metres (negative = penetration). */
        double clearance(const Pose2 &pose) const { return backend_->clearance(footprint_, pose); }

        /** \brief The pose held by an SE(2) state. */
        static Pose2 poseOf(const ompl::base::State *state);

        /** \brief The car footprint checked. */
        const Footprint &getFootprint() const { return footprint_; }

        /** \brief The environment checked against. */
        const Environment &getEnvironment() const { return backend_->getEnvironment(); }

        /** \brief The collision backend in use. */
        const CollisionBackendPtr &getBackend() const { return backend_; }

    private:
        CollisionBackendPtr backend_;
        Footprint footprint_;
    };
}  // namespace ompl_pushr

#endif
