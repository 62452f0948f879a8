#ifndef OMPL_PUSHR_PLAN_DETAIL_TRAJECTORY_KINEMATICS_H
#define OMPL_PUSHR_PLAN_DETAIL_TRAJECTORY_KINEMATICS_H

#include <functional>
#include <string>
#include <vector>

#include "detail/MotionModel.h"
#include "detail/ViolationLog.h"
#include "ompl_pushr/plan/Trajectory.h"

namespace ompl_pushr::plan_check
{
    /** The limits one step of a robot is judged by (they depend on what it is doing). */
    struct StepLimits
    {
        /** Smallest allowed turning radius, metres. */
        double minRadius{0.0};
        /** Relative slack on minRadius, for radii read back from rounded poses. */
        double radiusSlack{1e-9};
        bool mayReverse{true};
        /** m/s. */
        double maxSpeed{0.0};
        /** Appended to messages: " while pushing block task2". */
        std::string context;
    };

    /** How a robot's steps are judged and dressed: limits(point) for the step leaving trajectory point
        \e point, and decorate(point, step) to set the step's shapes and touchable movers (the steps before
        the first point and after the last one are dressed as those points' steps). */
    struct StepRules
    {
        std::function<StepLimits(std::size_t point)> limits;
        std::function<void(std::size_t point, MotionStep &step)> decorate;
    };

    /** Whether \e trajectory can be checked at all: not empty, every value finite (MalformedPlan otherwise). */
    bool usableTrajectory(int robot, const Trajectory &trajectory, ViolationLog &log);

    /** Reports WrongStart unless the trajectory starts at \e start at t = 0. */
    void checkStart(int robot, const Trajectory &trajectory, const Pose2 &start, double tolerance, ViolationLog &log);

    /** How many leading points of \e trajectory have strictly increasing times (TimeOrder at the first that
        does not; the robot is taken to stop before it). */
    std::size_t orderedPrefix(int robot, const Trajectory &trajectory, ViolationLog &log);

    /** Rebuilds the first \e points points of \e trajectory as steps that tile [begin, end]: one car motion
        per step (reconstructArc() in the point's gear), checked against rules.limits (NotACarMotion,
        TooTightTurn, ForbiddenReverse, TooFast, MovingWait; a step that is no car motion becomes a blend, so
        that its sweep is still checked), standing still before the first point and after the last. */
    std::vector<MotionStep> robotSteps(int robot, const Trajectory &trajectory, std::size_t points,
                                       const StepRules &rules, double tolerance, double begin, double end,
                                       ViolationLog &log);
}  // namespace ompl_pushr::plan_check

#endif
