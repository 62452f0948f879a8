#ifndef OMPL_PUSHR_STATE_SPACES_CAR_KINEMATICS_H
#define OMPL_PUSHR_STATE_SPACES_CAR_KINEMATICS_H

#include "ompl_pushr/state_spaces/Pose2.h"

namespace ompl_pushr
{
    /** \brief The MuSHR car's wheelbase (rear axle to front axle), metres. */
    constexpr double kMushrWheelbase = 0.29;
    /** \brief The paper's steering limit while not pushing (Sec. V), radians. */
    constexpr double kPaperFreeSteeringLimit = 0.314;
    /** \brief The paper's steering limit while pushing a block (Sec. IV-E), radians. */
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

    /** \brief Turning radius of the rear axle for a steering angle: wheelbase / tan(|steering|)
        (infinity for zero steering). */
    double turningRadius(double wheelbase, double steering);

    /** \brief Steering angle that yields a turning radius: atan(wheelbase / radius). */
    double steeringForRadius(double wheelbase, double radius);

    /** \brief Moves a pose exactly along a path of constant signed \e curvature (1/m, positive = left,
        0 = straight) by the signed \e arcLength (metres, negative = reverse gear). Exact for every
        curvature, including tiny ones (no cancellation near straight motion). The returned yaw is
        normalised to [-pi, pi). */
    Pose2 advanceAlongArc(const Pose2 &start, double curvature, double arcLength);

    /** \brief Integrates the rear-axle simple car exactly along its arc:
        x' = v cos(yaw), y' = v sin(yaw), yaw' = v tan(steering) / wheelbase, for \e duration seconds.
        The returned yaw is normalised to [-pi, pi). */
    Pose2 integrateControl(const Pose2 &start, const CarControl &control, double duration, double wheelbase);
}  // namespace ompl_pushr

#endif
