#ifndef OMPL_PUSHR_STATE_SPACES_POSE2_H
#define OMPL_PUSHR_STATE_SPACES_POSE2_H

#include <cmath>

namespace ompl_pushr
{
    /** \brief A planar pose (metres, radians; yaw counter-clockwise from +x). The reference point of a
        car is its rear axle. */
    struct Pose2
    {
        double x{0.0};
        double y{0.0};
        double yaw{0.0};
    };

    /** \brief Wraps an angle to [-pi, pi). Debian's OMPL 1.5.2 asserts SO(2) values in that half-open
        interval, so +pi must become -pi before OMPL ever sees it. */
    inline double normalizeAngle(double angle)
    {
        // In-range values are returned bit-for-bit, so file values such as 1.5708 survive a round trip.
        if (angle >= -M_PI && angle < M_PI)
            return angle;
        double wrapped = std::fmod(angle + M_PI, 2.0 * M_PI);
        if (wrapped < 0.0)
            wrapped += 2.0 * M_PI;
        wrapped -= M_PI;
        return wrapped >= M_PI ? -M_PI : wrapped;
    }

    /** \brief Signed smallest difference a - b of two angles, in [-pi, pi). */
    inline double angleDifference(double a, double b)
    {
        return normalizeAngle(a - b);
    }

    /** \brief Euclidean distance between the reference points of two poses. */
    inline double distanceXY(const Pose2 &a, const Pose2 &b)
    {
        return std::hypot(a.x - b.x, a.y - b.y);
    }

    /** \brief The straight blend a \e fraction (0..1) of the way from \e from to \e to, turning the short way:
        how motions that are no car motion are drawn and swept, so that a checker still sees where they go. */
    inline Pose2 blendPoses(const Pose2 &from, const Pose2 &to, double fraction)
    {
        return {from.x + fraction * (to.x - from.x), from.y + fraction * (to.y - from.y),
                normalizeAngle(from.yaw + fraction * angleDifference(to.yaw, from.yaw))};
    }

    /** \brief The pose moved by \e distance along its own heading (negative moves backwards). */
    inline Pose2 offsetAlongHeading(const Pose2 &pose, double distance)
    {
        return {pose.x + distance * std::cos(pose.yaw), pose.y + distance * std::sin(pose.yaw), pose.yaw};
    }

    /** \brief The pose \e local, given in the frame of \e frame, in the frame \e frame is given in (a rigid
        attachment: where a block held at \e local relative to a car at \e frame is). */
    inline Pose2 composePoses(const Pose2 &frame, const Pose2 &local)
    {
        const double c = std::cos(frame.yaw);
        const double s = std::sin(frame.yaw);
        return {frame.x + c * local.x - s * local.y, frame.y + s * local.x + c * local.y,
                normalizeAngle(frame.yaw + local.yaw)};
    }

    /** \brief \e pose expressed in the frame of \e frame: the inverse of composePoses(). */
    inline Pose2 relativePose(const Pose2 &frame, const Pose2 &pose)
    {
        const double c = std::cos(frame.yaw);
        const double s = std::sin(frame.yaw);
        const double dx = pose.x - frame.x;
        const double dy = pose.y - frame.y;
        return {c * dx + s * dy, -s * dx + c * dy, angleDifference(pose.yaw, frame.yaw)};
    }
}  // namespace ompl_pushr

#endif
