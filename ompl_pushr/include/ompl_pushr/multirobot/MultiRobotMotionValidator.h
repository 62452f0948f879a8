#ifndef OMPL_PUSHR_MULTIROBOT_MULTI_ROBOT_MOTION_VALIDATOR_H
#define OMPL_PUSHR_MULTIROBOT_MULTI_ROBOT_MOTION_VALIDATOR_H

#include <ompl/base/MotionValidator.h>
#include <ompl/util/ClassForward.h>

#include "ompl_pushr/multirobot/MultiRobotStateSpace.h"

namespace ompl_pushr
{
    OMPL_CLASS_FORWARD(MultiRobotMotionValidator);

    /** \brief Checks a joint motion by sampling every robot's own steering curve in lock-step (robot i
        at the same fraction of its curve length), with no robot moving more than \e maxGap metres
        between two checked joint states, and testing each joint state with the space information's
        validity checker (obstacles and robot-robot overlap). Each robot's curve is computed once
        per motion rather than once per sample, as OMPL's DiscreteMotionValidator would. */
    class MultiRobotMotionValidator : public ompl::base::MotionValidator
    {
    public:
        /** \brief \e maxGap in metres; 0 = 5 % of the shortest footprint length. */
        explicit MultiRobotMotionValidator(const ompl::base::SpaceInformationPtr &si, double maxGap = 0.0);

        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const override;

        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                         std::pair<ompl::base::State *, double> &lastValid) const override;

        /** \brief The largest distance a robot moves between two checked joint states, metres. */
        double getMaxGap() const { return maxGap_; }

    private:
        const MultiRobotStateSpace *space_;
        double maxGap_;
    };
}  // namespace ompl_pushr

#endif
