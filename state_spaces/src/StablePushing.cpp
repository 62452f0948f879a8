#include "ompl_pushr/state_spaces/StablePushing.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ompl_pushr
{
    namespace
    {
        void requirePositive(double value, const char *name)
        {
            if (!(value > 0.0) || !std::isfinite(value))
                throw std::invalid_argument(std::string("StablePushing: ") + name +
                                            " must be finite and positive, got " + std::to_string(value));
        }

        /** c = m_max / f_max of a square block of side \e blockSize under \e pressure. */
        double limitSurfaceRadiusOf(SupportPressure pressure, double blockSize)
        {
            if (pressure == SupportPressure::UniformSquare)
                return blockSize * (std::sqrt(2.0) + std::log(1.0 + std::sqrt(2.0))) / 6.0;
            // A disc of radius a = sqrt(2) d covers the square's corners; uniform pressure over it gives
            // m_max = mu N (2 a / 3), with d = blockSize / 2.
            return std::sqrt(2.0) * blockSize / 3.0;
        }

        void requireSteering(const std::optional<double> &value, const char *name)
        {
            if (value && !(*value > 0.0 && *value < 0.5 * M_PI))
                throw std::invalid_argument(std::string("StablePushing: ") + name + " must lie in (0, pi/2) rad, got " +
                                            std::to_string(*value));
        }
    }  // namespace

    const char *toString(SupportPressure pressure)
    {
        return pressure == SupportPressure::UniformSquare ? "uniform_square" : "uniform_disc";
    }

    double paperBumperFriction()
    {
        // The limit-surface closed form inverted for the MuSHR body and the 0.1 m cube: the friction term
        // D / mu is the binding one at 0.17 rad, so mu = D tan(0.17) / wheelbase (checked by a test).
        const CarGeometry car;
        const double blockSize = 0.1;
        const double centreToRearAxle = car.bumperAhead + 0.5 * blockSize;
        return centreToRearAxle * std::tan(kPaperPushSteeringLimit) / car.wheelbase;
    }

    StablePushing::Parameters StablePushing::forCar(const CarGeometry &car, const ContactModel &contact,
                                                    double blockSize)
    {
        Parameters parameters;
        parameters.bumperFriction = contact.bumperFriction;
        parameters.floorFriction = contact.floorFriction;
        parameters.blockWeight = contact.blockWeight;
        parameters.pressure = contact.pressure;
        parameters.blockSize = blockSize;
        parameters.contactHalfWidth = 0.5 * blockSize;
        parameters.wheelbase = car.wheelbase;
        parameters.bumperToFrontAxle = car.bumperToFrontAxle();
        return parameters;
    }

    StablePushing::Parameters StablePushing::mushrSandpaperBumper()
    {
        Parameters parameters;
        parameters.bumperFriction = 0.214;
        parameters.bumperToFrontAxle = 0.07;
        return parameters;
    }

    StablePushing::Parameters StablePushing::mushrPlasticBumper()
    {
        Parameters parameters = mushrSandpaperBumper();
        parameters.bumperFriction = 0.142;
        return parameters;
    }

    double StablePushing::frictionForSteeringLimit(const Parameters &parameters, double steering)
    {
        if (!(steering > 0.0 && steering < 0.5 * M_PI))
            throw std::invalid_argument("StablePushing: the steering limit must lie in (0, pi/2) rad, got " +
                                        std::to_string(steering));
        Parameters probe = parameters;
        probe.bumperFriction = 1.0;
        const StablePushing geometry(probe);
        const double radius = turningRadius(geometry.parameters_.wheelbase, steering);
        const double c = geometry.limitSurfaceRadius();
        const double widthLimited =
            (c * c + geometry.centreToRearAxle() * geometry.centreToContact()) / geometry.parameters_.contactHalfWidth;
        if (widthLimited > radius)
            throw std::invalid_argument("StablePushing: no friction reaches " + std::to_string(steering) +
                                        " rad: the contact width limits the radius to " + std::to_string(widthLimited) +
                                        " m");
        return geometry.centreToRearAxle() / radius;
    }

    StablePushing::StablePushing() : StablePushing(Parameters{}) {}

    StablePushing::StablePushing(const Parameters &parameters) : parameters_(parameters)
    {
        requirePositive(parameters.bumperFriction, "bumperFriction");
        requirePositive(parameters.blockSize, "blockSize");
        requirePositive(parameters.contactHalfWidth, "contactHalfWidth");
        requirePositive(parameters.wheelbase, "wheelbase");
        requirePositive(parameters.floorFriction, "floorFriction");
        requirePositive(parameters.blockWeight, "blockWeight");
        if (!(parameters.bumperToFrontAxle >= 0.0) || !std::isfinite(parameters.bumperToFrontAxle))
            throw std::invalid_argument("StablePushing: bumperToFrontAxle must be finite and non-negative, got " +
                                        std::to_string(parameters.bumperToFrontAxle));
        requireSteering(parameters.carSteeringLimit, "carSteeringLimit");
        requireSteering(parameters.steeringOverride, "steeringOverride");
    }

    double StablePushing::centreToContact() const
    {
        return 0.5 * parameters_.blockSize;
    }

    double StablePushing::contactToRearAxle() const
    {
        return parameters_.wheelbase + parameters_.bumperToFrontAxle;
    }

    double StablePushing::centreToRearAxle() const
    {
        return contactToRearAxle() + centreToContact();
    }

    double StablePushing::limitSurfaceRadius() const
    {
        return limitSurfaceRadiusOf(parameters_.pressure, parameters_.blockSize);
    }

    double StablePushing::maxFrictionForce() const
    {
        return parameters_.floorFriction * parameters_.blockWeight;
    }

    double StablePushing::maxFrictionMoment() const
    {
        return maxFrictionForce() * limitSurfaceRadius();
    }

    double StablePushing::stableTurningRadius(Model model) const
    {
        const double mu = parameters_.bumperFriction;
        const double b = parameters_.contactHalfWidth;
        if (model == Model::Stable)
            return b + (contactToRearAxle() + parameters_.blockSize) / mu;
        // Zero lateral rear-axle velocity ties the force at lateral offset x to the curvature
        // x / (c^2 + D d); the friction cone caps the curvature at mu / D, the contact width at
        // b / (c^2 + D d).
        const double c = limitSurfaceRadius();
        const double D = centreToRearAxle();
        const double d = centreToContact();
        return std::max(D / mu, (c * c + D * d) / b);
    }

    double StablePushing::minimumTurningRadius() const
    {
        if (parameters_.steeringOverride)
            return turningRadius(parameters_.wheelbase, *parameters_.steeringOverride);
        double radius = stableTurningRadius(parameters_.model);
        if (parameters_.carSteeringLimit)
            radius = std::max(radius, turningRadius(parameters_.wheelbase, *parameters_.carSteeringLimit));
        return radius;
    }

    double StablePushing::steeringLimit() const
    {
        if (parameters_.steeringOverride)
            return *parameters_.steeringOverride;
        return steeringForRadius(parameters_.wheelbase, minimumTurningRadius());
    }

    bool StablePushing::isLimitedByCar() const
    {
        return !parameters_.steeringOverride && parameters_.carSteeringLimit &&
               turningRadius(parameters_.wheelbase, *parameters_.carSteeringLimit) >
                   stableTurningRadius(parameters_.model);
    }
}  // namespace ompl_pushr
