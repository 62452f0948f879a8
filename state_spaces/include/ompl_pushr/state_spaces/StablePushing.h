#ifndef OMPL_PUSHR_STATE_SPACES_STABLE_PUSHING_H
#define OMPL_PUSHR_STATE_SPACES_STABLE_PUSHING_H

#include <optional>

#include "ompl_pushr/state_spaces/CarGeometry.h"
#include "ompl_pushr/state_spaces/CarKinematics.h"

namespace ompl_pushr
{
    /** \brief How a block's weight is spread over the floor, which sets its limit surface's c = m_max / f_max. */
    enum class SupportPressure
    {
        /** Uniform over a disc of radius sqrt(2) d (PuSHR's limit_surface): c = 2 sqrt(2) d / 3. */
        UniformDisc,
        /** Uniform over the square block: c = s (sqrt 2 + ln(1 + sqrt 2)) / 6, the mean distance from the
            centre. */
        UniformSquare
    };

    /** \brief "uniform_disc" or "uniform_square" (the scenario files' spelling). */
    const char *toString(SupportPressure pressure);

    /** \brief The bumper friction at which the limit-surface model gives the paper's pushing limit of 0.17 rad
        for the MuSHR body (CarGeometry) and the 0.1 m cube on uniform disc support: about 0.2545. */
    double paperBumperFriction();

    /** \brief The one contact model of a pushing car and its blocks: what the stable-pushing limit, the
        planner's push profile, the MPC's push steering cap and the simulator's pushing all derive from
        (with the CarGeometry and each block's size). The defaults reproduce the paper's 0.17 rad pushing
        limit (Sec. IV-E); scenarios override them with the optional `physics:` keys and the command line
        with --bumper-friction. */
    struct ContactModel
    {
        /** \brief Bumper-block Coulomb friction coefficient. */
        double bumperFriction{paperBumperFriction()};
        /** \brief Block-floor friction coefficient (scales the floor's force and moment alike, so the stable
            radius does not depend on it). */
        double floorFriction{0.3};
        /** \brief Weight of a block, newtons (cancels in the radius like floorFriction). */
        double blockWeight{6.0};
        /** \brief Support pressure model of the blocks. */
        SupportPressure pressure{SupportPressure::UniformDisc};
    };

    /** \brief The tightest turn a car can make while a block stays put on its front bumper, from the
        physics of quasistatic pushing with a line contact (Lynch & Mason, "Stable Pushing", IJRR 1996;
        PuSHR, Talia et al., Sec. IV-E and Fig. 4). Background and the reproducible values:
        docs/stable-pushing.md.

        Frame: the block's centre of friction is the origin, the car pushes along +y, the contact edge
        spans lateral offsets [-b, b] a distance d behind the centre, and the rear axle is D = wheelbase
        + bumper-to-front-axle + d behind it.

        Two models:
        - LimitSurface (PuSHR's own analysis): an ellipsoidal limit surface with c = m_max / f_max from
          the support pressure; requiring zero lateral rear-axle velocity, the friction cone and a line
          of action through the contact gives R_min = max(D / mu, (c^2 + D d) / b).
        - Stable (Mason's three-line construction with the rotation centre on the rear-axle line):
          R_min = b + (l + s) / mu, l = contact edge to rear axle, s = block side. With mu = 0.3 this is
          1.58 m, the likely source of the paper's "1.6 m".

        The car cannot turn tighter than its own steering allows (carSteeringLimit), and a user may
        override the limit outright (steeringOverride). */
    class StablePushing
    {
    public:
        /** \brief Which stable-pushing analysis gives the radius. */
        enum class Model
        {
            LimitSurface,
            Stable
        };

        /** \brief The support pressure models (SupportPressure). */
        using PressureModel = SupportPressure;

        /** \brief Physical parameters; the defaults are the MuSHR body of CarGeometry with the 0.1 m cube and
            the default ContactModel, whose limit is the paper's 0.17 rad. */
        struct Parameters
        {
            /** \brief Bumper-block Coulomb friction coefficient. */
            double bumperFriction{paperBumperFriction()};
            /** \brief Side of the square block, metres; the contact face is blockSize / 2 from its centre. */
            double blockSize{0.1};
            /** \brief Half the width of the bumper-block contact, metres (the whole face of a 0.1 m cube). */
            double contactHalfWidth{0.05};
            /** \brief Rear axle to front axle, metres. */
            double wheelbase{CarGeometry{}.wheelbase};
            /** \brief Front axle to the bumper face, metres. */
            double bumperToFrontAxle{CarGeometry{}.bumperToFrontAxle()};
            /** \brief Block-floor friction coefficient (scales f_max and m_max alike; the radius does not
                depend on it). */
            double floorFriction{0.3};
            /** \brief Weight of the block, newtons (like floorFriction, cancels in the radius). */
            double blockWeight{6.0};
            /** \brief Support pressure model for c. */
            PressureModel pressure{PressureModel::UniformDisc};
            /** \brief The analysis to use. */
            Model model{Model::LimitSurface};
            /** \brief When set, the car's own steering limit (rad): the result never asks for more. */
            std::optional<double> carSteeringLimit;
            /** \brief When set, the steering limit (rad) to use regardless of the physics. */
            std::optional<double> steeringOverride;
        };

        /** \brief The parameters of a car of geometry \e car pushing a block of side \e blockSize (its whole face
            in contact) under \e contact. */
        static Parameters forCar(const CarGeometry &car, const ContactModel &contact, double blockSize);

        /** \brief PuSHR's limit_surface configuration (its own geometry: bumper 0.07 m ahead of the front axle)
            with the sandpaper bumper (mu 0.214). */
        static Parameters mushrSandpaperBumper();

        /** \brief PuSHR's limit_surface configuration with the plastic bumper (mu 0.142). */
        static Parameters mushrPlasticBumper();

        /** \brief The bumper friction at which the limit-surface model gives exactly \e steering (rad) with
            every other value of \e parameters; throws std::invalid_argument when no friction reaches it (the
            contact width, not the friction, limits the turn). */
        static double frictionForSteeringLimit(const Parameters &parameters, double steering);

        /** \brief The default Parameters. */
        StablePushing();

        /** \brief Throws std::invalid_argument naming the first parameter that is not finite and positive
            (or, for steering limits, not in (0, pi/2)). */
        explicit StablePushing(const Parameters &parameters);

        /** \brief The parameters in use. */
        const Parameters &getParameters() const { return parameters_; }

        /** \brief d: block centre to the contact edge, metres. */
        double centreToContact() const;

        /** \brief D: block centre to the rear axle, metres. */
        double centreToRearAxle() const;

        /** \brief l: contact edge to the rear axle, metres. */
        double contactToRearAxle() const;

        /** \brief c = m_max / f_max of the limit surface, metres. */
        double limitSurfaceRadius() const;

        /** \brief f_max: the largest floor friction force on the block, newtons. */
        double maxFrictionForce() const;

        /** \brief m_max: the largest floor friction moment on the block, newton-metres. */
        double maxFrictionMoment() const;

        /** \brief The smallest rear-axle turning radius at which \e model keeps the block stable, metres
            (physics only: no car limit, no override). */
        double stableTurningRadius(Model model) const;

        /** \brief The turning radius the car should respect while pushing, metres: the override if set,
            else the chosen model's radius, raised to the car's own minimum radius if that is larger. */
        double minimumTurningRadius() const;

        /** \brief The steering limit while pushing, radians: atan(wheelbase / minimumTurningRadius()). */
        double steeringLimit() const;

        /** \brief True when the car's steering, not the physics, sets the limit. */
        bool isLimitedByCar() const;

    private:
        Parameters parameters_;
    };
}  // namespace ompl_pushr

#endif
