#include "ompl_pushr/state_spaces/CarKinematics.h"

#include <limits>

namespace ompl_pushr
{
    double turningRadius(double wheelbase, double steering)
    {
        const double tangent = std::tan(std::fabs(steering));
        return tangent > 0.0 ? wheelbase / tangent : std::numeric_limits<double>::infinity();
    }

    double steeringForRadius(double wheelbase, double radius)
    {
        return std::atan(wheelbase / radius);
    }

    Pose2 integrateControl(const Pose2 &start, const CarControl &control, double duration, double wheelbase)
    {
        const double distance = control.speed * duration;
        const double curvature = std::tan(control.steering) / wheelbase;
        const double turn = curvature * distance;
        Pose2 end;
        // Below this turn the arc formula loses precision; the second-order chord is exact to ~1e-16.
        if (std::fabs(turn) < 1e-9)
        {
            end.x = start.x + distance * std::cos(start.yaw + 0.5 * turn);
            end.y = start.y + distance * std::sin(start.yaw + 0.5 * turn);
        }
        else
        {
            end.x = start.x + (std::sin(start.yaw + turn) - std::sin(start.yaw)) / curvature;
            end.y = start.y - (std::cos(start.yaw + turn) - std::cos(start.yaw)) / curvature;
        }
        end.yaw = normalizeAngle(start.yaw + turn);
        return end;
    }
}  // namespace ompl_pushr
