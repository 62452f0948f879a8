#ifndef OMPL_PUSHR_STATE_SPACES_CAR_KINEMATICS_H
#define OMPL_PUSHR_STATE_SPACES_CAR_KINEMATICS_H

#include <cmath>
#include <limits>
#include <optional>

#include "ompl_pushr/state_spaces/Pose2.h"

namespace ompl_pushr
{
    /** \brief The MuSHR car's wheelbase (rear axle to front axle), metres. */
    constexpr double kMushrWheelbase = 0.29;
    /** \brief The paper's steering limit while not pushing (Sec. V), radians. */
    constexpr double kPaperFreeSteeringLimit = 0.314;
    /** \brief The paper's steering limit while pushing a block (Sec. IV-E), radians: the stable-pushing
        limit that the default contact model (StablePushing.h) reproduces for the MuSHR body. */
    constexpr double kPaperPushSteeringLimit = 0.17;
    /** \brief The paper's speed limit, m/s. */
    constexpr double kPaperSpeedLimit = 0.4;

    /** \brief A control of the rear-axle simple car: signed speed (m/s, negative = reverse) and
        steering angle (rad, positive = left). */
    struct CarControl
    {
        double speed{0.0};
        double steering{0.0};
    };

    /** \brief One constant-curvature motion of a car's rear axle: signed \e curvature (1/m, positive =
        left, 0 = straight) over a signed arc \e length (metres, negative = reverse gear); length 0 is
        standing still. The one arc model of the project: planners, plan checker, MPC, simulator and
        drawings all move poses with poseAlongArc() and read motions back with reconstructArc(). */
    struct ArcMotion
    {
        double curvature{0.0};
        double length{0.0};

        /** \brief Whether the car stands still. */
        bool isStill() const { return length == 0.0; }
        /** \brief Heading change, radians. */
        double turn() const { return curvature * length; }
        /** \brief Turning radius, metres (infinity for a straight). */
        double radius() const
        {
            return curvature != 0.0 ? 1.0 / std::fabs(curvature) : std::numeric_limits<double>::infinity();
        }
    };

    /** \brief Forward and sideways displacement, in the start frame, after \e arcLength at \e curvature,
        given the sine and cosine of the heading change curvature * arcLength (callers that also need the
        new heading compute them once). Exact for every curvature: a series replaces sin(t) / k and
        (1 - cos t) / k when the turn is tiny and the sideways term avoids 1 - cos t, so nearly straight
        motion loses no digits. */
    inline void arcDisplacement(double curvature, double arcLength, double sinTurn, double cosTurn, double &forward,
                                double &side)
    {
        const double turn = curvature * arcLength;
        if (std::fabs(turn) < 1e-6)
        {
            const double t2 = turn * turn;
            forward = arcLength * (1.0 - t2 / 6.0);
            side = 0.5 * turn * arcLength * (1.0 - t2 / 12.0);
        }
        else
        {
            forward = sinTurn / curvature;
            // (1 - cos t) / k without cancellation: sin^2 t / (1 + cos t) where cos t > 0.
            side = cosTurn > 0.0 ? sinTurn * sinTurn / ((1.0 + cosTurn) * curvature) : (1.0 - cosTurn) / curvature;
        }
    }

    /** \brief Moves a rear axle at (x, y) heading (cosYaw, sinYaw) a \e fraction (0..1) of the way along
        \e motion, in place: poseAlongArc() for kernels that keep headings as cosine and sine. */
    inline void advanceFrameAlongArc(const ArcMotion &motion, double fraction, double &x, double &y, double &cosYaw,
                                     double &sinYaw)
    {
        const double arcLength = motion.length * fraction;
        const double turn = motion.curvature * arcLength;
        const double sinTurn = std::sin(turn);
        const double cosTurn = std::cos(turn);
        double forward, side;
        arcDisplacement(motion.curvature, arcLength, sinTurn, cosTurn, forward, side);
        x += cosYaw * forward - sinYaw * side;
        y += sinYaw * forward + cosYaw * side;
        const double newCos = cosYaw * cosTurn - sinYaw * sinTurn;
        sinYaw = sinYaw * cosTurn + cosYaw * sinTurn;
        cosYaw = newCos;
    }

    /** \brief The pose \e fraction (0..1) of the way along \e motion from \e from; yaw in [-pi, pi). */
    inline Pose2 poseAlongArc(const Pose2 &from, const ArcMotion &motion, double fraction)
    {
        double x = from.x, y = from.y, cosYaw = std::cos(from.yaw), sinYaw = std::sin(from.yaw);
        advanceFrameAlongArc(motion, fraction, x, y, cosYaw, sinYaw);
        return {x, y, normalizeAngle(from.yaw + motion.curvature * motion.length * fraction)};
    }

    /** \brief Moves a pose along a path of constant signed \e curvature by the signed \e arcLength
        (poseAlongArc of the whole motion). */
    inline Pose2 advanceAlongArc(const Pose2 &start, double curvature, double arcLength)
    {
        return poseAlongArc(start, {curvature, arcLength}, 1.0);
    }

    /** \brief Reads the motion between two poses back as one car motion: standing still, a straight or a
        single circular arc, driven forwards (\e forward) or in reverse. In the start's frame an arc of
        heading change w ends on the ray at angle w / 2 (chord property), at signed distance
        2 sin(w / 2) / curvature; w is known modulo 2 pi, so w and w -/+ 2 pi are all candidates (the
        latter drive the long way round), and the shortest in the given gear is returned. Nothing is
        returned when \e to is off every candidate ray by more than \e tolerance (metres), when no
        candidate is driven in the gear, or for a turn on the spot. */
    std::optional<ArcMotion> reconstructArc(const Pose2 &from, const Pose2 &to, bool forward, double tolerance);

    /** \brief Turning radius of the rear axle for a steering angle: wheelbase / tan(|steering|)
        (infinity for zero steering). */
    double turningRadius(double wheelbase, double steering);

    /** \brief Steering angle that yields a turning radius: atan(wheelbase / radius). */
    double steeringForRadius(double wheelbase, double radius);

    /** \brief Integrates the rear-axle simple car exactly along its arc:
        x' = v cos(yaw), y' = v sin(yaw), yaw' = v tan(steering) / wheelbase, for \e duration seconds.
        The returned yaw is normalised to [-pi, pi). */
    Pose2 integrateControl(const Pose2 &start, const CarControl &control, double duration, double wheelbase);
}  // namespace ompl_pushr

#endif
