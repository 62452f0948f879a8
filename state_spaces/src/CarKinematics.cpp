#include "ompl_pushr/state_spaces/CarKinematics.h"

namespace ompl_pushr
{
    std::optional<ArcMotion> reconstructArc(const Pose2 &from, const Pose2 &to, bool forward, double tolerance)
    {
        const double c = std::cos(from.yaw);
        const double s = std::sin(from.yaw);
        const double dx = to.x - from.x;
        const double dy = to.y - from.y;
        const double localX = c * dx + s * dy;
        const double localY = -s * dx + c * dy;
        const double headingChange = angleDifference(to.yaw, from.yaw);
        if (std::hypot(localX, localY) <= tolerance && std::fabs(headingChange) <= tolerance)
            return ArcMotion{};

        std::optional<ArcMotion> best;
        for (const double turn : {headingChange, headingChange - 2.0 * M_PI, headingChange + 2.0 * M_PI})
        {
            if (std::fabs(turn) >= 2.0 * M_PI)
                continue;
            const double half = 0.5 * turn;
            const double offRay = -localX * std::sin(half) + localY * std::cos(half);
            if (std::fabs(offRay) > tolerance)
                continue;
            const double alongRay = localX * std::cos(half) + localY * std::sin(half);
            ArcMotion motion;
            // arc length = turn / curvature and alongRay = 2 sin(turn / 2) / curvature.
            motion.length = std::fabs(std::sin(half)) < 1e-12 ? alongRay : turn * alongRay / (2.0 * std::sin(half));
            if (std::fabs(motion.length) <= tolerance && std::fabs(turn) > tolerance)
                continue;  // a turn on the spot is no car motion
            motion.curvature = motion.length != 0.0 ? turn / motion.length : 0.0;
            const bool gearMatches = forward ? motion.length >= -tolerance : motion.length <= tolerance;
            if (gearMatches && (!best || std::fabs(motion.length) < std::fabs(best->length)))
                best = motion;
        }
        return best;
    }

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
        return advanceAlongArc(start, std::tan(control.steering) / wheelbase, control.speed * duration);
    }
}  // namespace ompl_pushr
