#ifndef OMPL_PUSHR_MULTIROBOT_MULTI_ROBOT_PROBLEM_H
#define OMPL_PUSHR_MULTIROBOT_MULTI_ROBOT_PROBLEM_H

#include <string>
#include <vector>

#include "ompl_pushr/multirobot/RobotModel.h"
#include "ompl_pushr/plan/Trajectory.h"
#include "ompl_pushr/validity/Environment.h"

namespace ompl_pushr
{
    /** \brief A multi-robot car-like planning problem in plain values (no OMPL objects): every robot
        drives from its start to its goal pose in a shared static environment. Time is discretised in
        steps of \e stepDuration seconds; one motion primitive covers speed * stepDuration metres. */
    struct MultiRobotProblem
    {
        Environment environment;
        std::vector<RobotModel> robots;
        std::vector<Pose2> starts;
        std::vector<Pose2> goals;
        double speed{0.4};          ///< m/s, the same for every robot
        double stepDuration{0.5};   ///< s per primitive (1 / scale in the original)
        double goalPositionTolerance{1e-3};  ///< m
        double goalYawTolerance{1e-3};       ///< rad

        std::size_t robotCount() const { return robots.size(); }
        double stepLength() const { return speed * stepDuration; }
    };

    /** \brief How a search ended. */
    enum class PlanningStatus
    {
        Solved,       ///< exact solution
        Approximate,  ///< a solution that misses a goal (reported, never silently accepted)
        Timeout,      ///< the termination condition fired first
        Infeasible    ///< proven or detected impossible (invalid start/goal, overlapping goals, ...)
    };

    const char *toString(PlanningStatus status);

    /** \brief A multi-robot planner's result: one timed trajectory per robot, synchronised on a common
        clock (robots wait at their goals until the last one arrives), and search statistics. */
    struct MultiRobotSolution
    {
        PlanningStatus status{PlanningStatus::Timeout};
        std::string message;  ///< why it is not solved, or a one-line summary
        std::vector<Trajectory> trajectories;
        double cost{0.0};      ///< sum of the robots' search costs
        double makespan{0.0};  ///< s, latest arrival
        double flowtime{0.0};  ///< s, sum of arrival times
        double runtime{0.0};   ///< s of wall-clock search
        std::size_t highLevelExpansions{0};
        std::size_t conflicts{0};
        std::size_t lowLevelExpansions{0};

        bool solved() const { return status == PlanningStatus::Solved; }
    };
}  // namespace ompl_pushr

#endif
