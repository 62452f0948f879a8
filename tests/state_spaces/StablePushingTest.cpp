#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "ompl_pushr/state_spaces/StablePushing.h"

using ompl_pushr::StablePushing;

namespace
{
    /** PuSHR's limit_surface configuration (bumper 0.07 m ahead of the front axle), whose values
        docs/stable-pushing.md tabulates, with the given friction. */
    StablePushing withFriction(double mu, StablePushing::Model model = StablePushing::Model::LimitSurface)
    {
        StablePushing::Parameters parameters = StablePushing::mushrSandpaperBumper();
        parameters.bumperFriction = mu;
        parameters.model = model;
        return StablePushing(parameters);
    }

    /** Independent numeric version of the limit-surface analysis, straight from the physics rather than
        the closed form: for every point of the contact edge, bisect the force direction inside the
        friction cone for zero lateral rear-axle velocity of the (rigidly carried) block, and keep the
        largest curvature. Block frame: centre of friction at the origin, pushing along +y, contact edge
        at y = -d, rear axle at (0, -D). Ellipsoidal limit surface: twist ~ (fx, fy, m / c^2). */
    double bruteForceMinimumRadius(double mu, double b, double d, double D, double c)
    {
        auto twistOf = [&](double xp, double angle, double &vx, double &vy, double &omega)
        {
            const double fx = std::sin(angle), fy = std::cos(angle);
            const double moment = xp * fy - (-d) * fx;  // m = x fy - y fx at (xp, -d)
            vx = fx;
            vy = fy;
            omega = moment / (c * c);
        };
        auto lateralRearAxleVelocity = [&](double xp, double angle)
        {
            double vx, vy, omega;
            twistOf(xp, angle, vx, vy, omega);
            return vx - omega * (-D);  // v + omega x r with r = (0, -D): x component vx + omega D
        };
        const double coneHalfAngle = std::atan(mu);
        // The curvature at a contact point, or 0 if no force line in the cone keeps the rear axle on
        // course there.
        auto curvatureAt = [&](double xp)
        {
            double lo = -coneHalfAngle, hi = coneHalfAngle;
            double flo = lateralRearAxleVelocity(xp, lo);
            if (flo * lateralRearAxleVelocity(xp, hi) > 0.0)
                return 0.0;
            for (int k = 0; k < 100; ++k)
            {
                const double mid = 0.5 * (lo + hi);
                const double fmid = lateralRearAxleVelocity(xp, mid);
                if ((fmid > 0.0) == (flo > 0.0))
                {
                    lo = mid;
                    flo = fmid;
                }
                else
                    hi = mid;
            }
            double vx, vy, omega;
            twistOf(xp, 0.5 * (lo + hi), vx, vy, omega);
            return std::fabs(omega / vy);
        };
        // Scan the contact edge, then zoom in around the best point a few times.
        double from = -b, to = b, bestCurvature = 0.0;
        constexpr int kSamples = 2001;
        for (int zoom = 0; zoom < 4; ++zoom)
        {
            const double spacing = (to - from) / (kSamples - 1);
            double bestX = from;
            for (int i = 0; i < kSamples; ++i)
            {
                const double xp = from + spacing * i;
                const double curvature = curvatureAt(xp);
                if (curvature > bestCurvature)
                {
                    bestCurvature = curvature;
                    bestX = xp;
                }
            }
            from = std::max(-b, bestX - spacing);
            to = std::min(b, bestX + spacing);
        }
        return 1.0 / bestCurvature;
    }
}  // namespace

TEST(StablePushing, PlasticBumperGivesATenthRadian)
{
    const StablePushing pushing(StablePushing::mushrPlasticBumper());
    EXPECT_NEAR(pushing.minimumTurningRadius(), 2.887, 0.001);
    EXPECT_NEAR(pushing.steeringLimit(), 0.100, 0.0005);
}

TEST(StablePushing, SandpaperBumperGivesPointFifteenRadian)
{
    const StablePushing pushing(StablePushing::mushrSandpaperBumper());
    EXPECT_NEAR(pushing.minimumTurningRadius(), 1.916, 0.001);
    EXPECT_NEAR(pushing.steeringLimit(), 0.150, 0.0005);
}

TEST(StablePushing, LimitSurfaceConfigurationAtPointTwoFourThreeGivesThePapersLimit)
{
    const StablePushing pushing = withFriction(0.243);
    EXPECT_NEAR(pushing.minimumTurningRadius(), 1.687, 0.001);
    EXPECT_NEAR(pushing.steeringLimit(), 0.170, 0.0005);
}

TEST(StablePushing, DefaultContactGivesThePapersLimitForTheMushrBody)
{
    // The default ContactModel is defined by this: 0.17 rad for CarGeometry's body and the 0.1 m cube.
    const StablePushing pushing;
    EXPECT_NEAR(pushing.steeringLimit(), ompl_pushr::kPaperPushSteeringLimit, 1e-12);
    EXPECT_NEAR(pushing.minimumTurningRadius(), 0.29 / std::tan(0.17), 1e-9);
    EXPECT_NEAR(ompl_pushr::paperBumperFriction(), 0.2545, 5e-5);
    EXPECT_NEAR(StablePushing::frictionForSteeringLimit({}, 0.17), ompl_pushr::paperBumperFriction(), 1e-12);
    const StablePushing fromParts(StablePushing::forCar({}, {}, 0.1));
    EXPECT_DOUBLE_EQ(fromParts.steeringLimit(), pushing.steeringLimit());
}

TEST(StablePushing, FrictionInversionRoundTripsAndRefusesWhatTheContactWidthForbids)
{
    for (double steering : {0.05, 0.1, 0.15, 0.2, 0.3})
    {
        StablePushing::Parameters parameters = StablePushing::forCar({}, {}, 0.1);
        parameters.bumperFriction = StablePushing::frictionForSteeringLimit(parameters, steering);
        EXPECT_NEAR(StablePushing(parameters).steeringLimit(), steering, 1e-12);
    }
    StablePushing::Parameters narrow = StablePushing::forCar({}, {}, 0.1);
    narrow.contactHalfWidth = 0.005;  // the line of action caps the curvature whatever the friction
    EXPECT_THROW(StablePushing::frictionForSteeringLimit(narrow, 0.3), std::invalid_argument);
}

TEST(StablePushing, FrictionPointThreeGivesPointTwoOneRadian)
{
    const StablePushing pushing = withFriction(0.300);
    EXPECT_NEAR(pushing.minimumTurningRadius(), 1.367, 0.001);
    EXPECT_NEAR(pushing.steeringLimit(), 0.209, 0.0005);
}

TEST(StablePushing, MushrBodyPutsTheBumperAtItsMeasuredFront)
{
    const StablePushing pushing;
    EXPECT_NEAR(pushing.contactToRearAxle(), 0.38, 1e-12);
    EXPECT_NEAR(pushing.centreToRearAxle(), 0.43, 1e-12);
}

TEST(StablePushing, GeometryOfTheLimitSurfaceConfiguration)
{
    const StablePushing pushing = withFriction(0.243);
    EXPECT_DOUBLE_EQ(pushing.centreToContact(), 0.05);
    EXPECT_NEAR(pushing.centreToRearAxle(), 0.41, 1e-12);
    EXPECT_NEAR(pushing.contactToRearAxle(), 0.36, 1e-12);
    EXPECT_NEAR(pushing.limitSurfaceRadius(), 0.0471, 1e-4);
    EXPECT_NEAR(pushing.maxFrictionForce(), 1.8, 1e-12);
    EXPECT_NEAR(pushing.maxFrictionMoment(), 1.8 * pushing.limitSurfaceRadius(), 1e-12);
}

TEST(StablePushing, StableConstructionGivesThePapersOnePointSixMetres)
{
    const StablePushing pushing = withFriction(0.3, StablePushing::Model::Stable);
    EXPECT_NEAR(pushing.minimumTurningRadius(), 1.583, 0.001);
    EXPECT_NEAR(pushing.stableTurningRadius(StablePushing::Model::Stable), 0.05 + 0.46 / 0.3, 1e-12);
    EXPECT_NEAR(pushing.steeringLimit(), std::atan(0.29 / 1.5833), 1e-4);
}

TEST(StablePushing, HighFrictionIsLimitedByTheCarWhenAsked)
{
    StablePushing::Parameters parameters = StablePushing::mushrSandpaperBumper();
    parameters.bumperFriction = 0.6;
    const StablePushing unlimited(parameters);
    EXPECT_NEAR(unlimited.minimumTurningRadius(), 0.683, 0.001);
    EXPECT_NEAR(unlimited.steeringLimit(), 0.401, 0.0005);
    EXPECT_FALSE(unlimited.isLimitedByCar());

    parameters.carSteeringLimit = 0.35;
    const StablePushing limited(parameters);
    EXPECT_TRUE(limited.isLimitedByCar());
    EXPECT_NEAR(limited.steeringLimit(), 0.35, 1e-12);
    EXPECT_NEAR(limited.minimumTurningRadius(), 0.29 / std::tan(0.35), 1e-12);

    // The car limit does not bind when the physics is stricter.
    parameters.bumperFriction = 0.214;
    const StablePushing physicsBound(parameters);
    EXPECT_FALSE(physicsBound.isLimitedByCar());
    EXPECT_NEAR(physicsBound.steeringLimit(), 0.150, 0.0005);
}

TEST(StablePushing, OverrideWinsOverThePhysics)
{
    StablePushing::Parameters parameters;
    parameters.steeringOverride = 0.18;
    parameters.carSteeringLimit = 0.1;
    const StablePushing pushing(parameters);
    EXPECT_DOUBLE_EQ(pushing.steeringLimit(), 0.18);
    EXPECT_NEAR(pushing.minimumTurningRadius(), 0.29 / std::tan(0.18), 1e-12);
    EXPECT_FALSE(pushing.isLimitedByCar());
}

TEST(StablePushing, NarrowContactIsLimitedByTheLineOfAction)
{
    // With a 1 cm contact, the force line must cross a narrow edge: (c^2 + D d) / b dominates D / mu.
    StablePushing::Parameters parameters = StablePushing::mushrSandpaperBumper();
    parameters.bumperFriction = 0.243;
    parameters.contactHalfWidth = 0.01;
    const StablePushing pushing(parameters);
    const double c = pushing.limitSurfaceRadius();
    EXPECT_NEAR(pushing.minimumTurningRadius(), (c * c + 0.41 * 0.05) / 0.01, 1e-12);
    EXPECT_GT(pushing.minimumTurningRadius(), 0.41 / 0.243);
}

TEST(StablePushing, SquarePressureGivesASmallerMomentArm)
{
    StablePushing::Parameters parameters;
    parameters.pressure = StablePushing::PressureModel::UniformSquare;
    const StablePushing square(parameters);
    EXPECT_NEAR(square.limitSurfaceRadius(), 0.03826, 1e-5);
    EXPECT_LT(square.limitSurfaceRadius(), StablePushing().limitSurfaceRadius());
}

TEST(StablePushing, ClosedFormMatchesABruteForceSearchOverForceLines)
{
    for (double mu : {0.1, 0.142, 0.214, 0.243, 0.3, 0.6, 1.0})
        for (double b : {0.01, 0.03, 0.05})
        {
            StablePushing::Parameters parameters;
            parameters.bumperFriction = mu;
            parameters.contactHalfWidth = b;
            const StablePushing pushing(parameters);
            const double numeric = bruteForceMinimumRadius(mu, b, pushing.centreToContact(), pushing.centreToRearAxle(),
                                                           pushing.limitSurfaceRadius());
            EXPECT_NEAR(pushing.stableTurningRadius(StablePushing::Model::LimitSurface), numeric, 1e-6 * numeric)
                << "mu " << mu << ", b " << b;
        }
}

TEST(StablePushing, RejectsNonPhysicalParameters)
{
    StablePushing::Parameters parameters;
    parameters.bumperFriction = 0.0;
    EXPECT_THROW(StablePushing{parameters}, std::invalid_argument);
    parameters = {};
    parameters.blockSize = std::nan("");
    EXPECT_THROW(StablePushing{parameters}, std::invalid_argument);
    parameters = {};
    parameters.steeringOverride = 2.0;
    EXPECT_THROW(StablePushing{parameters}, std::invalid_argument);
    parameters = {};
    parameters.bumperToFrontAxle = -0.1;
    EXPECT_THROW(StablePushing{parameters}, std::invalid_argument);
}
