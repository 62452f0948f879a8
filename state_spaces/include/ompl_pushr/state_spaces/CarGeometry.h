#ifndef OMPL_PUSHR_STATE_SPACES_CAR_GEOMETRY_H
#define OMPL_PUSHR_STATE_SPACES_CAR_GEOMETRY_H

#include "ompl_pushr/state_spaces/CarKinematics.h"
#include "ompl_pushr/state_spaces/Pose2.h"

namespace ompl_pushr
{
    /** \brief The one definition of a pushing car's geometry, about its rear axle (the reference point of
        every pose): the physical body with the bumper as its front face, and the padding planners add
        around it. Everything that needs a car's shape derives it from here: the planning and carrying
        footprints (Footprint::planning(), Footprint::carrying()), the stable-pushing analysis
        (StablePushing::Parameters::forCar()), the MPC's feasibility boxes, the plan checker's and the
        simulator's bodies.

        The defaults are the MuSHR car (docs/original-pushr.md §6.2): the measured body is 0.27 m wide
        and reaches 0.38 m ahead of and 0.08 m behind the rear axle; the bumper is its front face, so a
        block on the bumper has its near face 0.38 m ahead of the axle. (PuSHR's limit_surface notes put
        the bumper 0.07 m ahead of the front axle, i.e. 0.36 m; we take the measured body so that the
        body, the contact and the stable-pushing geometry are the same numbers.) The padding reproduces
        the original planner's 0.35 x 0.50 m footprint (0.40 ahead, 0.10 behind): 2 cm at both ends and
        4 cm at each side, the margin tracking errors may use before bodies touch. */
    struct CarGeometry
    {
        /** \brief Rear axle to front axle, metres. */
        double wheelbase{kMushrWheelbase};
        /** \brief Rear axle to the bumper face (the body's front), metres. */
        double bumperAhead{0.38};
        /** \brief Rear axle to the body's back, metres. */
        double rearOverhang{0.08};
        /** \brief Half the body's width, metres. */
        double halfWidth{0.135};
        /** \brief Planning margin ahead of the bumper, behind the back and at each side, metres. */
        double frontPadding{0.02};
        double rearPadding{0.02};
        double sidePadding{0.04};
        /** \brief How far the padded planning footprint stops short of a block it is about to push, metres;
            the bumper then stands pushStandoff() short of the block's face. */
        double approachClearance{0.01};

        /** \brief Bumper face to the front axle, metres (the stable-pushing analysis's lever arm). */
        double bumperToFrontAxle() const { return bumperAhead - wheelbase; }

        /** \brief Gap between bumper and block face when the approach ends and the push begins, metres. */
        double pushStandoff() const { return frontPadding + approachClearance; }

        /** \brief The rear-axle pose at which the bumper stands pushStandoff() short of the face of a block of
            side \e blockSize centred at \e block, pushing along the block pose's yaw. */
        Pose2 standoffPose(const Pose2 &block, double blockSize) const
        {
            return offsetAlongHeading(block, -(bumperAhead + pushStandoff() + 0.5 * blockSize));
        }

        /** \brief The rear-axle pose at which a block of side \e blockSize on the bumper is centred at \e block. */
        Pose2 contactPose(const Pose2 &block, double blockSize) const
        {
            return offsetAlongHeading(block, -(bumperAhead + 0.5 * blockSize));
        }

        /** \brief Where a block of side \e blockSize riding centred on the bumper is, for the car at \e car. */
        Pose2 blockOnBumper(const Pose2 &car, double blockSize) const
        {
            return offsetAlongHeading(car, bumperAhead + 0.5 * blockSize);
        }
    };
}  // namespace ompl_pushr

#endif
