#include "ompl_pushr/multirobot/MultiRobotGoal.h"

#include <algorithm>
#include <cmath>

#include <ompl/base/SpaceInformation.h>
#include <ompl/util/Exception.h>

namespace ompl_pushr
{
    MultiRobotGoal::MultiRobotGoal(const ompl::base::SpaceInformationPtr &si, std::vector<Pose2> goals,
                                   double positionTolerance, double yawTolerance)
        : ompl::base::GoalSampleableRegion(si),
          space_(dynamic_cast<const MultiRobotStateSpace *>(si->getStateSpace().get())),
          goals_(std::move(goals)),
          positionTolerance_(positionTolerance),
          yawTolerance_(yawTolerance)
    {
        if (space_ == nullptr)
            throw ompl::Exception("MultiRobotGoal", "the state space must be a MultiRobotStateSpace");
        if (goals_.size() != space_->getRobotCount())
            throw ompl::Exception("MultiRobotGoal", std::to_string(goals_.size()) + " goals for " +
                                                        std::to_string(space_->getRobotCount()) + " robots");
        for (Pose2 &goal : goals_)
            goal.yaw = normalizeAngle(goal.yaw);
        setThreshold(0.0);
    }

    double MultiRobotGoal::distanceGoal(const ompl::base::State *state) const
    {
        double outside = 0.0;
        for (std::size_t i = 0; i < goals_.size(); ++i)
        {
            const Pose2 pose = space_->getPose(state, i);
            outside += std::max(0.0, distanceXY(pose, goals_[i]) - positionTolerance_) +
                       std::max(0.0, std::abs(angleDifference(pose.yaw, goals_[i].yaw)) - yawTolerance_);
        }
        return outside;
    }

    bool MultiRobotGoal::isSatisfied(const ompl::base::State *state) const
    {
        return distanceGoal(state) <= 0.0;
    }

    void MultiRobotGoal::sampleGoal(ompl::base::State *state) const
    {
        space_->setPoses(state, goals_);
    }
}  // namespace ompl_pushr
