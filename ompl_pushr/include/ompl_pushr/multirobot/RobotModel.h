#ifndef OMPL_PUSHR_MULTIROBOT_ROBOT_MODEL_H
#define OMPL_PUSHR_MULTIROBOT_ROBOT_MODEL_H

#include "ompl_pushr/state_spaces/CarKinematics.h"
#include "ompl_pushr/validity/Footprint.h"

namespace ompl_pushr
{
    /** \brief One robot as a multi-robot planner sees it in one phase: its motion limits and its
        footprint. Robots of one problem may differ (one pushing, one free). */
    struct RobotModel
    {
        double wheelbase{kMushrWheelbase};
        double maxSteering{kPaperFreeSteeringLimit};  ///< rad
        bool allowReverse{false};                     ///< false: Dubins-like, forward only
        Footprint footprint{Footprint::mushrCar()};

        /** \brief Minimum turning radius wheelbase / tan(maxSteering). */
        double minTurningRadius() const { return turningRadius(wheelbase, maxSteering); }
    };
}  // namespace ompl_pushr

#endif
