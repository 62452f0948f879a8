#include "detail/TrajectoryKinematics.h"

#include <cmath>
#include <optional>

#include "ompl_pushr/state_spaces/CarKinematics.h"

namespace ompl_pushr::plan_check
{
    namespace
    {
        bool isFinite(const TrajectoryPoint &point)
        {
            return std::isfinite(point.time) && std::isfinite(point.pose.x) && std::isfinite(point.pose.y) &&
                   std::isfinite(point.pose.yaw);
        }

        std::string stepText(std::size_t point, const StepLimits &limits)
        {
            return formatText(" (step %zu", point) + limits.context + ")";
        }

        /** A wait: it must not move; if it does, its blend is still swept. */
        void judgeWait(int robot, const TrajectoryPoint &a, const TrajectoryPoint &b, std::size_t point,
                       double tolerance, MotionStep &step, ViolationLog &log)
        {
            const double moved = distanceXY(a.pose, b.pose);
            const double turned = std::fabs(angleDifference(b.pose.yaw, a.pose.yaw));
            if (moved <= tolerance && turned <= tolerance)
                return;
            step.motion = StepMotion::Blend;
            log.add(PlanViolationKind::MovingWait, robot, a.time,
                    formatText("moves %.4f m and turns %.4f rad during a wait (step %zu)", moved, turned, point));
        }

        /** A drive: one straight or arc in the point's gear, within the step's limits. */
        void judgeDrive(int robot, const TrajectoryPoint &a, const TrajectoryPoint &b, std::size_t point,
                        const StepLimits &limits, double tolerance, MotionStep &step, ViolationLog &log)
        {
            const bool forward = a.direction == Direction::Forward;
            const std::optional<ArcMotion> arc = reconstructArc(a.pose, b.pose, forward, tolerance);
            if (!arc)
            {
                step.motion = StepMotion::Blend;
                log.add(PlanViolationKind::NotACarMotion, robot, a.time,
                        formatPose(a.pose.x, a.pose.y, a.pose.yaw) + " -> " +
                            formatPose(b.pose.x, b.pose.y, b.pose.yaw) + " is no single straight or arc driven " +
                            (forward ? "forward" : "in reverse") + stepText(point, limits));
                return;
            }
            step.motion = StepMotion::Arc;
            step.arc = *arc;
            const double length = std::fabs(arc->length);
            if (!forward && !limits.mayReverse && length > tolerance)
                log.add(PlanViolationKind::ForbiddenReverse, robot, a.time,
                        "drives in reverse where it may not" + stepText(point, limits));
            if (length > tolerance && arc->radius() < limits.minRadius * (1.0 - limits.radiusSlack) - tolerance)
                log.add(PlanViolationKind::TooTightTurn, robot, a.time,
                        formatText("arc radius %.4f m is below the minimum turning radius %.4f m", arc->radius(),
                                   limits.minRadius) +
                            stepText(point, limits));
            const double reach = limits.maxSpeed * (b.time - a.time);
            if (length > reach * (1.0 + 1e-9) + tolerance)
                log.add(PlanViolationKind::TooFast, robot, a.time,
                        formatText("covers %.4f m in %.4f s but may cover %.4f m", length, b.time - a.time, reach) +
                            stepText(point, limits));
        }

        MotionStep stillStep(double start, double end, const Pose2 &pose)
        {
            MotionStep step;
            step.start = start;
            step.end = end;
            step.from = pose;
            step.to = pose;
            return step;
        }
    }  // namespace

    bool usableTrajectory(int robot, const Trajectory &trajectory, ViolationLog &log)
    {
        if (trajectory.empty())
        {
            log.add(PlanViolationKind::MalformedPlan, robot, std::nan(""), "empty trajectory");
            return false;
        }
        for (std::size_t i = 0; i < trajectory.size(); ++i)
            if (!isFinite(trajectory[i]))
            {
                log.add(PlanViolationKind::MalformedPlan, robot, std::nan(""),
                        "point " + std::to_string(i) + " is not finite");
                return false;
            }
        return true;
    }

    void checkStart(int robot, const Trajectory &trajectory, const Pose2 &start, double tolerance, ViolationLog &log)
    {
        const TrajectoryPoint &first = trajectory.front();
        if (std::fabs(first.time) > tolerance)
            log.add(PlanViolationKind::WrongStart, robot, first.time, "trajectory does not start at t = 0");
        if (distanceXY(first.pose, start) > tolerance ||
            std::fabs(angleDifference(first.pose.yaw, start.yaw)) > tolerance)
            log.add(PlanViolationKind::WrongStart, robot, first.time,
                    "first pose " + formatPose(first.pose.x, first.pose.y, first.pose.yaw) + " is not the start " +
                        formatPose(start.x, start.y, start.yaw));
    }

    std::size_t orderedPrefix(int robot, const Trajectory &trajectory, ViolationLog &log)
    {
        for (std::size_t i = 0; i + 1 < trajectory.size(); ++i)
            if (!(trajectory[i + 1].time > trajectory[i].time))
            {
                log.add(PlanViolationKind::TimeOrder, robot, trajectory[i + 1].time,
                        "time does not increase after point " + std::to_string(i) + "; checked only up to it");
                return i + 1;
            }
        return trajectory.size();
    }

    std::vector<MotionStep> robotSteps(int robot, const Trajectory &trajectory, std::size_t points,
                                       const StepRules &rules, double tolerance, double begin, double end,
                                       ViolationLog &log)
    {
        std::vector<MotionStep> steps;
        steps.reserve(points + 1);
        auto push = [&](MotionStep step, std::size_t point)
        {
            rules.decorate(point, step);
            steps.push_back(step);
        };
        if (trajectory.front().time > begin)
            push(stillStep(begin, trajectory.front().time, trajectory.front().pose), 0);
        for (std::size_t i = 0; i + 1 < points; ++i)
        {
            const TrajectoryPoint &a = trajectory[i];
            const TrajectoryPoint &b = trajectory[i + 1];
            MotionStep step = stillStep(a.time, b.time, a.pose);
            step.to = b.pose;
            if (a.direction == Direction::Stopped)
                judgeWait(robot, a, b, i, tolerance, step, log);
            else
                judgeDrive(robot, a, b, i, rules.limits(i), tolerance, step, log);
            push(step, i);
        }
        const TrajectoryPoint &last = trajectory[points - 1];
        if (last.time < end || steps.empty())
            push(stillStep(last.time, std::max(last.time, end), last.pose), points - 1);
        return steps;
    }
}  // namespace ompl_pushr::plan_check
