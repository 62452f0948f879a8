#include "ompl_pushr/multirobot/MultiRobotPathLengthObjective.h"

#include <algorithm>

#include <ompl/base/samplers/informed/RejectionInfSampler.h>
#include <ompl/util/Exception.h>

#include "ompl_pushr/multirobot/MultiRobotGoal.h"
#include "ompl_pushr/multirobot/MultiRobotStateSpace.h"

namespace ob = ompl::base;

namespace ompl_pushr
{
    namespace
    {
        /** Every robot drives at least the straight-line distance to its goal's tolerance disc. */
        ob::Cost positionCostToGo(const ob::State *state, const ob::Goal *goal)
        {
            const auto *robots = dynamic_cast<const MultiRobotGoal *>(goal);
            if (robots == nullptr)
                return ob::Cost(0.0);
            const auto &space = *goal->getSpaceInformation()->getStateSpace()->as<MultiRobotStateSpace>();
            double remaining = 0.0;
            for (std::size_t i = 0; i < robots->getGoalPoses().size(); ++i)
                remaining += std::max(0.0, distanceXY(space.getPose(state, i), robots->getGoalPoses()[i]) -
                                               robots->getPositionTolerance());
            return ob::Cost(remaining);
        }
    }  // namespace

    MultiRobotPathLengthObjective::MultiRobotPathLengthObjective(const ob::SpaceInformationPtr &si)
        : ob::PathLengthOptimizationObjective(si)
    {
        if (dynamic_cast<const MultiRobotStateSpace *>(si->getStateSpace().get()) == nullptr)
            throw ompl::Exception("MultiRobotPathLengthObjective", "the state space must be a MultiRobotStateSpace");
        description_ = "Multi-robot path length";
        setCostToGoHeuristic(&positionCostToGo);
    }

    ob::InformedSamplerPtr MultiRobotPathLengthObjective::allocInformedStateSampler(
        const ob::ProblemDefinitionPtr &probDefn, unsigned int maxNumberCalls) const
    {
        return std::make_shared<ob::RejectionInfSampler>(probDefn, maxNumberCalls);
    }
}  // namespace ompl_pushr
