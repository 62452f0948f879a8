#include "ompl_pushr/validity/FootprintValidityChecker.h"

#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/util/Exception.h>

#include "ompl_pushr/validity/Collision2D.h"

namespace ompl_pushr
{
    namespace
    {
        double centredCircumradius(const Footprint &footprint)
        {
            return makeBoxFrame(footprint, Pose2{}).boundingRadius;
        }

        void requireSE2States(const ompl::base::SpaceInformationPtr &si)
        {
            if (!si || !dynamic_cast<const ompl::base::SE2StateSpace *>(si->getStateSpace().get()))
                throw ompl::Exception("FootprintValidityChecker", "the state space must be an SE(2) state space");
        }
    }  // namespace

    FootprintValidityChecker::FootprintValidityChecker(const ompl::base::SpaceInformationPtr &si,
                                                       Environment environment, Footprint footprint,
                                                       CollisionBackendType backend)
        : FootprintValidityChecker(si, makeCollisionBackend(backend, environment, centredCircumradius(footprint)),
                                   footprint)
    {
    }

    FootprintValidityChecker::FootprintValidityChecker(const ompl::base::SpaceInformationPtr &si,
                                                       CollisionBackendPtr backend, Footprint footprint)
        : ompl::base::StateValidityChecker(si), backend_(std::move(backend)), footprint_(footprint)
    {
        requireSE2States(si);
        if (!backend_)
            throw ompl::Exception("FootprintValidityChecker", "no collision backend given");
        specs_.clearanceComputationType = ompl::base::StateValidityCheckerSpecs::EXACT;
    }

    Pose2 FootprintValidityChecker::poseOf(const ompl::base::State *state)
    {
        const auto *se2 = state->as<ompl::base::SE2StateSpace::StateType>();
        return {se2->getX(), se2->getY(), se2->getYaw()};
    }

    bool FootprintValidityChecker::isValid(const ompl::base::State *state) const
    {
        return !backend_->collides(footprint_, poseOf(state));
    }

    double FootprintValidityChecker::clearance(const ompl::base::State *state) const
    {
        return backend_->clearance(footprint_, poseOf(state));
    }
}  // namespace ompl_pushr
