#ifndef OMPL_PUSHR_PLAN_TRAJECTORY_H
#define OMPL_PUSHR_PLAN_TRAJECTORY_H

#include <vector>

#include "ompl_pushr/state_spaces/Pose2.h"

namespace ompl_pushr
{
    /** \brief Gear of the motion that leaves a trajectory point towards the next one. */
    enum class Direction
    {
        Forward,
        Reverse,
        Stopped  ///< a wait, or the final point
    };

    /** \brief What the robot is doing on the motion that leaves a trajectory point. */
    enum class Phase
    {
        Approach,  ///< driving to the pose behind a block
        Push,      ///< pushing a block to its goal
        BackOff,   ///< leaving a delivered block (reverse allowed)
        Wait       ///< idle, or waiting for the others to finish a segment
    };

    /** \brief One timed pose of a robot's plan. */
    struct TrajectoryPoint
    {
        double time{0.0};  ///< seconds since the plan starts
        Pose2 pose;        ///< rear-axle pose
        Direction direction{Direction::Stopped};
        Phase phase{Phase::Wait};
    };

    /** \brief A robot's timed trajectory: points in strictly increasing time; consecutive points are
        joined by one car motion (a straight, an arc or a wait) in the point's direction. */
    using Trajectory = std::vector<TrajectoryPoint>;

    const char *toString(Direction direction);
    const char *toString(Phase phase);
}  // namespace ompl_pushr

#endif
