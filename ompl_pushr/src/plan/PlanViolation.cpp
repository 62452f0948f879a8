#include "ompl_pushr/plan/PlanViolation.h"

#include <cmath>
#include <cstdio>

namespace ompl_pushr
{
    const char *toString(PlanViolationKind kind)
    {
        switch (kind)
        {
            case PlanViolationKind::MalformedPlan:
                return "malformed plan";
            case PlanViolationKind::WrongStart:
                return "wrong start";
            case PlanViolationKind::TimeOrder:
                return "time order";
            case PlanViolationKind::NotACarMotion:
                return "not a car motion";
            case PlanViolationKind::TooTightTurn:
                return "too tight turn";
            case PlanViolationKind::ForbiddenReverse:
                return "forbidden reverse";
            case PlanViolationKind::TooFast:
                return "too fast";
            case PlanViolationKind::MovingWait:
                return "moving wait";
            case PlanViolationKind::ObstacleCollision:
                return "obstacle collision";
            case PlanViolationKind::OutOfBounds:
                return "out of bounds";
            case PlanViolationKind::RobotOverlap:
                return "robot overlap";
            case PlanViolationKind::GoalMissed:
                return "goal missed";
            case PlanViolationKind::PhysicsMismatch:
                return "physics mismatch";
            case PlanViolationKind::BlockCollision:
                return "block collision";
            case PlanViolationKind::PushOffBumper:
                return "push off the bumper";
            case PlanViolationKind::BlockGoalMissed:
                return "block goal missed";
        }
        return "unknown";
    }

    std::string PlanViolation::describe() const
    {
        std::string who;
        if (robot >= 0 && otherRobot >= 0)
            who = "robots " + std::to_string(robot) + " and " + std::to_string(otherRobot);
        else if (robot >= 0)
            who = "robot " + std::to_string(robot);
        std::string when;
        if (!std::isnan(time))
        {
            char buffer[48];
            std::snprintf(buffer, sizeof buffer, "t = %.3f s", time);
            when = buffer;
        }
        std::string prefix = who;
        if (!when.empty())
            prefix += (prefix.empty() ? "" : ", ") + when;
        return prefix.empty() ? what : prefix + ": " + what;
    }
}  // namespace ompl_pushr
