#ifndef OMPL_PUSHR_MULTIROBOT_MULTI_ROBOT_GOAL_H
#define OMPL_PUSHR_MULTIROBOT_MULTI_ROBOT_GOAL_H

#include <vector>

#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/util/ClassForward.h>

#include "ompl_pushr/multirobot/MultiRobotStateSpace.h"

namespace ompl_pushr
{
    OMPL_CLASS_FORWARD(MultiRobotGoal);

    /** \brief Every robot at its own goal pose, within a position and a yaw tolerance. Sampleable (it
        samples the exact joint goal), so bidirectional planners such as RRTConnect can grow a tree
        from it. distanceGoal() sums how far each robot is outside its tolerance (metres plus radians),
        zero exactly when the goal is satisfied. */
    class MultiRobotGoal : public ompl::base::GoalSampleableRegion
    {
    public:
        /** \brief Goals of the robots of \e si's MultiRobotStateSpace, in robot order. */
        MultiRobotGoal(const ompl::base::SpaceInformationPtr &si, std::vector<Pose2> goals, double positionTolerance,
                       double yawTolerance);

        bool isSatisfied(const ompl::base::State *state) const override;

        double distanceGoal(const ompl::base::State *state) const override;

        void sampleGoal(ompl::base::State *state) const override;

        unsigned int maxSampleCount() const override { return 1; }

        /** \brief The goal poses, in robot order. */
        const std::vector<Pose2> &getGoalPoses() const { return goals_; }

        double getPositionTolerance() const { return positionTolerance_; }
        double getYawTolerance() const { return yawTolerance_; }

    private:
        const MultiRobotStateSpace *space_;
        std::vector<Pose2> goals_;
        double positionTolerance_;
        double yawTolerance_;
    };
}  // namespace ompl_pushr

#endif
