#include "ompl_pushr/state_spaces/CarKinematics.h"

#include <limits>

namespace
{
    /** sin(x) / x, accurate near 0 where the quotient would lose all digits. */
    double sinc(double x)
    {
        if (std::fabs(x) < 1e-4)
        {
            const double x2 = x * x;
            return 1.0 - x2 / 6.0 * (1.0 - x2 / 20.0);
        }
        return std::sin(x) / x;
    }
}  // namespace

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

    Pose2 advanceAlongArc(const Pose2 &start, double curvature, double arcLength)
    {
        // The chord of an arc with turn angle w has length s * sinc(w / 2) and points along the mean
        // heading; unlike (sin(yaw + w) - sin(yaw)) / curvature this has no cancellation as w -> 0.
        const double turn = curvature * arcLength;
        const double chord = arcLength * sinc(0.5 * turn);
        const double chordHeading = start.yaw + 0.5 * turn;
        return {start.x + chord * std::cos(chordHeading), start.y + chord * std::sin(chordHeading),
                normalizeAngle(start.yaw + turn)};
    }

    Pose2 integrateControl(const Pose2 &start, const CarControl &control, double duration, double wheelbase)
    {
        return advanceAlongArc(start, std::tan(control.steering) / wheelbase, control.speed * duration);
    }
}  // namespace ompl_pushr
