#include "ompl_pushr/multirobot/MultiRobotValidityChecker.h"

#include <algorithm>
#include <limits>

#include <ompl/base/SpaceInformation.h>
#include <ompl/util/Exception.h>

#include "ompl_pushr/validity/Collision2D.h"

namespace ompl_pushr
{
    namespace
    {
        const MultiRobotStateSpace *multiRobotSpace(const ompl::base::SpaceInformationPtr &si, const char *who)
        {
            const auto *space = dynamic_cast<const MultiRobotStateSpace *>(si->getStateSpace().get());
            if (space == nullptr)
                throw ompl::Exception(who, "the state space must be a MultiRobotStateSpace");
            return space;
        }
    }  // namespace

    MultiRobotValidityChecker::MultiRobotValidityChecker(const ompl::base::SpaceInformationPtr &si,
                                                         Environment environment, double footprintInflation)
        : ompl::base::StateValidityChecker(si),
          space_(multiRobotSpace(si, "MultiRobotValidityChecker")),
          environment_(std::move(environment)),
          footprintInflation_(footprintInflation)
    {
        specs_.clearanceComputationType = ompl::base::StateValidityCheckerSpecs::EXACT;
    }

    bool MultiRobotValidityChecker::isValid(const ompl::base::State *state) const
    {
        const std::size_t n = space_->getRobotCount();
        for (std::size_t i = 0; i < n; ++i)
            if (footprintCollides(space_->getRobot(i).footprint, space_->getPose(state, i), environment_))
                return false;
        for (std::size_t i = 0; i < n; ++i)
        {
            const Footprint a = space_->getRobot(i).footprint.inflated(footprintInflation_);
            const Pose2 poseA = space_->getPose(state, i);
            for (std::size_t j = i + 1; j < n; ++j)
                if (footprintsOverlap(a, poseA, space_->getRobot(j).footprint.inflated(footprintInflation_),
                                      space_->getPose(state, j)))
                    return false;
        }
        return true;
    }

    double MultiRobotValidityChecker::clearance(const ompl::base::State *state) const
    {
        const std::size_t n = space_->getRobotCount();
        double least = std::numeric_limits<double>::infinity();
        for (std::size_t i = 0; i < n; ++i)
        {
            const Pose2 poseA = space_->getPose(state, i);
            least = std::min(least, footprintClearance(space_->getRobot(i).footprint, poseA, environment_));
            const Footprint a = space_->getRobot(i).footprint.inflated(footprintInflation_);
            for (std::size_t j = i + 1; j < n; ++j)
                least = std::min(
                    least, footprintDistance(a, poseA, space_->getRobot(j).footprint.inflated(footprintInflation_),
                                             space_->getPose(state, j)));
        }
        return least;
    }
}  // namespace ompl_pushr
