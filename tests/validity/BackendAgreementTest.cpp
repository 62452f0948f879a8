#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <thread>
#include <vector>

#include "ompl_pushr/validity/Collision2D.h"
#include "ompl_pushr/validity/CollisionBackend.h"
#include "ompl_pushr/validity/FclCollisionBackend.h"
#include "ompl_pushr/validity/SatCollisionBackend.h"

using namespace ompl_pushr;

namespace
{
    /* Agreement tolerances.
       - Collision: the two backends may only disagree when the footprint is within kTouching of touching
         (|signed clearance| <= 1e-9 m). Exactly touching is a collision for both, but FCL tests touching
         with its own rounding; 1e-9 m is far above the rounding of these sums and far below any distance
         that matters to a car.
       - Clearance: positive distances between boxes come from FCL's GJK, which stops when an iteration
         improves the distance by less than its distance_tolerance (1e-6 m by default); sphere-box
         distances and all penetration depths are closed-form in FCL. */
    constexpr double kTouching = 1e-9;
    constexpr double kClearanceTolerance = 2e-6;

    Environment randomEnvironment(std::mt19937 &rng, std::size_t obstacleCount, BoundsPolicy policy)
    {
        Environment environment;
        environment.boundsPolicy = policy;
        environment.boundsMargin = std::uniform_real_distribution<double>(0.0, 0.6)(rng);
        std::uniform_real_distribution<double> x(environment.bounds.minX, environment.bounds.maxX);
        std::uniform_real_distribution<double> y(environment.bounds.minY, environment.bounds.maxY);
        std::uniform_real_distribution<double> yaw(-M_PI, M_PI);
        std::uniform_real_distribution<double> half(0.02, 0.4);
        std::uniform_real_distribution<double> radius(0.02, 0.3);
        for (std::size_t i = 0; i < obstacleCount; ++i)
        {
            if (i % 3 == 2)
                environment.circleObstacles.push_back({x(rng), y(rng), radius(rng)});
            else
                environment.boxObstacles.push_back({x(rng), y(rng), yaw(rng), half(rng), half(rng)});
        }
        return environment;
    }

    /** Poses over the bounds and 1 m around them, so that bounds violations are common. */
    Pose2 randomPose(std::mt19937 &rng, const WorkspaceBounds &bounds)
    {
        std::uniform_real_distribution<double> x(bounds.minX - 1.0, bounds.maxX + 1.0);
        std::uniform_real_distribution<double> y(bounds.minY - 1.0, bounds.maxY + 1.0);
        std::uniform_real_distribution<double> yaw(-M_PI, M_PI);
        return {x(rng), y(rng), yaw(rng)};
    }

    /** The MuSHR footprints, an inflated one, and one wider than the 2-D backend's grid reach. */
    std::vector<Footprint> footprints()
    {
        return {Footprint::mushrCar(), Footprint::mushrCarrying(), Footprint::mushrCar().inflated(0.05),
                Footprint{0.8, 0.3, 0.4}};
    }

    struct Layout
    {
        std::size_t obstacles;
        BoundsPolicy policy;
    };

    const std::vector<Layout> kLayouts{{1, BoundsPolicy::FootprintInside},     {5, BoundsPolicy::ReferencePointOnly},
                                       {10, BoundsPolicy::FootprintInside},    {10, BoundsPolicy::ReferencePointOnly},
                                       {40, BoundsPolicy::FootprintInside},    {100, BoundsPolicy::FootprintInside},
                                       {100, BoundsPolicy::ReferencePointOnly}};
}  // namespace

TEST(BackendAgreement, SatAndFclAgreeOnRandomPoses)
{
    std::mt19937 rng(20240611);
    const std::vector<Footprint> cars = footprints();
    std::size_t poses = 0, collisions = 0, boundsViolations = 0, nearTouching = 0, mismatches = 0;
    for (const Layout &layout : kLayouts)
    {
        const Environment environment = randomEnvironment(rng, layout.obstacles, layout.policy);
        const SatCollisionBackend sat(environment);
        const FclCollisionBackend fcl(environment);
        for (int i = 0; i < 16000; ++i, ++poses)
        {
            const Footprint &car = cars[i % cars.size()];
            const Pose2 pose = randomPose(rng, environment.bounds);
            const bool satHit = sat.collides(car, pose);
            const bool fclHit = fcl.collides(car, pose);
            // The free functions and the backend share the kernels but not the loops (grid vs scan).
            ASSERT_EQ(satHit, footprintCollides(car, pose, environment)) << "pose " << i;
            ASSERT_EQ(satHit, collide(car, pose, environment, CollisionRequest{true}).collision) << "pose " << i;
            collisions += satHit;
            boundsViolations += !satisfiesBoundsPolicy(makeBoxFrame(car, pose), pose, environment);
            if (satHit != fclHit)
            {
                const double clearance = sat.clearance(car, pose);
                if (std::abs(clearance) <= kTouching)
                    ++nearTouching;
                else
                {
                    ++mismatches;
                    ADD_FAILURE() << "SAT " << satHit << " vs FCL " << fclHit << " at (" << pose.x << ", " << pose.y
                                  << ", " << pose.yaw << "), " << layout.obstacles << " obstacles, clearance "
                                  << clearance;
                }
            }
        }
    }
    RecordProperty("poses", static_cast<int>(poses));
    RecordProperty("collisions", static_cast<int>(collisions));
    RecordProperty("near_touching_disagreements", static_cast<int>(nearTouching));
    std::printf("SAT vs FCL: %zu poses, %zu collisions (%zu bounds), %zu mismatches, %zu within %.0e m of touching\n",
                poses, collisions, boundsViolations, mismatches, nearTouching, kTouching);
    EXPECT_GE(poses, 100000u);
    EXPECT_EQ(mismatches, 0u);
    // The sample must exercise both answers and both kinds of contact.
    EXPECT_GT(collisions, poses / 5);
    EXPECT_LT(collisions, poses * 4 / 5);
    EXPECT_GT(boundsViolations, poses / 20);
}

TEST(BackendAgreement, SatAndFclAgreeWithinMicrometresOfContact)
{
    // Random rays towards the obstacles and walls, traced by the clearance (which never overshoots a
    // contact) until the footprint is within 1e-12 m of touching, then nudged along the ray by up to
    // +-10 um or (every other pose) +-1 nm: the poses where rounding decides, on both sides of contact.
    std::mt19937 rng(314);
    const std::vector<Footprint> cars = footprints();
    std::uniform_real_distribution<double> direction(-M_PI, M_PI);
    std::uniform_real_distribution<double> nudge(-1.0, 1.0);
    std::size_t poses = 0, collisions = 0, nearTouching = 0, mismatches = 0;
    for (const Layout &layout : kLayouts)
    {
        const Environment environment = randomEnvironment(rng, layout.obstacles, layout.policy);
        const SatCollisionBackend sat(environment);
        const FclCollisionBackend fcl(environment);
        for (int i = 0; i < 8000; ++i)
        {
            const Footprint &car = cars[i % cars.size()];
            Pose2 pose = randomPose(rng, environment.bounds);
            if (sat.clearance(car, pose) <= 0.0)
                continue;
            const double heading = direction(rng);
            double clearance = sat.clearance(car, pose);
            for (int step = 0; step < 2000 && clearance > 1e-12; ++step)
            {
                pose.x += clearance * std::cos(heading);
                pose.y += clearance * std::sin(heading);
                clearance = sat.clearance(car, pose);
            }
            if (clearance > 1e-12)
                continue;  // grazing ray, or it left every constraint behind (reference-point policy)
            const double shift = (i % 2 == 0 ? 1e-5 : 1e-9) * nudge(rng);
            pose.x += shift * std::cos(heading);
            pose.y += shift * std::sin(heading);
            ++poses;
            const bool satHit = sat.collides(car, pose);
            collisions += satHit;
            ASSERT_NEAR(fcl.clearance(car, pose), sat.clearance(car, pose), kClearanceTolerance);
            if (satHit != fcl.collides(car, pose))
            {
                if (std::abs(sat.clearance(car, pose)) <= kTouching)
                    ++nearTouching;
                else
                {
                    ++mismatches;
                    ADD_FAILURE() << "SAT " << satHit << " at (" << pose.x << ", " << pose.y << ", " << pose.yaw
                                  << "), clearance " << sat.clearance(car, pose);
                }
            }
        }
    }
    std::printf("near contact: %zu poses, %zu collisions, %zu mismatches, %zu within %.0e m of touching\n", poses,
                collisions, mismatches, nearTouching, kTouching);
    EXPECT_EQ(mismatches, 0u);
    EXPECT_GT(poses, 10000u);
    // About half of the nudges go into contact.
    EXPECT_GT(collisions, poses / 3);
    EXPECT_LT(collisions, poses * 2 / 3);
}

TEST(BackendAgreement, ClearancesAgreeWithinTolerance)
{
    std::mt19937 rng(99);
    const std::vector<Footprint> cars = footprints();
    double worstPositive = 0.0, worstPenetration = 0.0;
    std::size_t penetrating = 0, separated = 0;
    for (const Layout &layout : kLayouts)
    {
        const Environment environment = randomEnvironment(rng, layout.obstacles, layout.policy);
        const SatCollisionBackend sat(environment);
        const FclCollisionBackend fcl(environment);
        for (int i = 0; i < 2500; ++i)
        {
            const Footprint &car = cars[i % cars.size()];
            const Pose2 pose = randomPose(rng, environment.bounds);
            const double expected = sat.clearance(car, pose);
            const double actual = fcl.clearance(car, pose);
            ASSERT_NEAR(actual, expected, kClearanceTolerance)
                << "at (" << pose.x << ", " << pose.y << ", " << pose.yaw << "), " << layout.obstacles << " obstacles";
            ASSERT_NEAR(footprintClearance(car, pose, environment), expected, 1e-12);
            if (expected > 0.0)
            {
                ++separated;
                worstPositive = std::max(worstPositive, std::abs(actual - expected));
            }
            else
            {
                ++penetrating;
                worstPenetration = std::max(worstPenetration, std::abs(actual - expected));
            }
        }
    }
    std::printf("clearance: %zu separated (worst deviation %.2e m), %zu penetrating (worst %.2e m)\n", separated,
                worstPositive, penetrating, worstPenetration);
    EXPECT_GT(separated, 1000u);
    EXPECT_GT(penetrating, 1000u);
}

TEST(BackendAgreement, EmptyEnvironmentOnlyChecksBounds)
{
    Environment environment;
    for (CollisionBackendType type : {CollisionBackendType::Sat2D, CollisionBackendType::Fcl})
    {
        const CollisionBackendPtr backend = makeCollisionBackend(type, environment);
        EXPECT_FALSE(backend->collides(Footprint::mushrCar(), {2.0, 3.0, 0.3})) << toString(type);
        EXPECT_TRUE(backend->collides(Footprint::mushrCar(), {4.2, 3.0, 0.0})) << toString(type);
        // Facing +x at x = 3.5: bumper at 3.9, 0.6 m from the grown bound 4.5.
        EXPECT_NEAR(backend->clearance(Footprint::mushrCar(), {3.5, 3.0, 0.0}), 0.6, 1e-6) << toString(type);
    }
    environment.boundsPolicy = BoundsPolicy::ReferencePointOnly;
    for (CollisionBackendType type : {CollisionBackendType::Sat2D, CollisionBackendType::Fcl})
    {
        const CollisionBackendPtr backend = makeCollisionBackend(type, environment);
        EXPECT_FALSE(backend->collides(Footprint::mushrCar(), {4.0, 3.0, 0.0})) << toString(type);
        EXPECT_TRUE(backend->collides(Footprint::mushrCar(), {4.01, 3.0, 0.0})) << toString(type);
        EXPECT_NEAR(backend->clearance(Footprint::mushrCar(), {3.5, 3.0, 0.0}), 0.5, 1e-12) << toString(type);
    }
}

TEST(BackendAgreement, QueriesFromSeveralThreadsMatchSequentialAnswers)
{
    std::mt19937 rng(5);
    const Environment environment = randomEnvironment(rng, 30, BoundsPolicy::FootprintInside);
    const std::vector<Footprint> cars = footprints();
    std::vector<Pose2> poses(4000);
    for (Pose2 &pose : poses)
        pose = randomPose(rng, environment.bounds);
    for (CollisionBackendType type : {CollisionBackendType::Sat2D, CollisionBackendType::Fcl})
    {
        const CollisionBackendPtr backend = makeCollisionBackend(type, environment);
        std::vector<char> expected(poses.size());
        for (std::size_t i = 0; i < poses.size(); ++i)
            expected[i] = backend->collides(cars[i % cars.size()], poses[i]);
        // Each thread walks the poses with a different footprint phase, so the per-thread FCL car prism
        // is resized and re-posed concurrently with the others.
        std::vector<std::size_t> wrong(4, 0);
        std::vector<std::thread> threads;
        for (std::size_t t = 0; t < wrong.size(); ++t)
            threads.emplace_back(
                [&, t]
                {
                    for (int round = 0; round < 3; ++round)
                        for (std::size_t i = t; i < poses.size() + t; ++i)
                        {
                            const std::size_t k = i % poses.size();
                            wrong[t] += backend->collides(cars[k % cars.size()], poses[k]) != (expected[k] != 0);
                        }
                });
        for (std::thread &thread : threads)
            thread.join();
        for (std::size_t t = 0; t < wrong.size(); ++t)
            EXPECT_EQ(wrong[t], 0u) << toString(type) << " thread " << t;
    }
}

TEST(BackendAgreement, BackendTypesParseAndPrint)
{
    EXPECT_EQ(parseCollisionBackendType("SAT2D"), CollisionBackendType::Sat2D);
    EXPECT_EQ(parseCollisionBackendType("sat"), CollisionBackendType::Sat2D);
    EXPECT_EQ(parseCollisionBackendType("fcl"), CollisionBackendType::Fcl);
    EXPECT_THROW(parseCollisionBackendType("bullet"), std::invalid_argument);
    EXPECT_EQ(toString(CollisionBackendType::Fcl), "fcl");
    EXPECT_EQ(makeCollisionBackend(CollisionBackendType::Fcl, Environment{})->getType(), CollisionBackendType::Fcl);
}

TEST(BackendAgreement, RejectsMalformedEnvironments)
{
    for (CollisionBackendType type : {CollisionBackendType::Sat2D, CollisionBackendType::Fcl})
    {
        Environment nanBox;
        nanBox.boxObstacles.push_back({1.0, std::nan(""), 0.0, 0.05, 0.05});
        EXPECT_THROW(makeCollisionBackend(type, nanBox), std::invalid_argument) << toString(type);
        Environment negativeDisc;
        negativeDisc.circleObstacles.push_back({1.0, 1.0, -0.1});
        EXPECT_THROW(makeCollisionBackend(type, negativeDisc), std::invalid_argument) << toString(type);
        Environment inverted;
        inverted.bounds = {4.0, 0.0, 0.0, 6.0};
        EXPECT_THROW(makeCollisionBackend(type, inverted), std::invalid_argument) << toString(type);
        Environment infiniteMargin;
        infiniteMargin.boundsMargin = std::numeric_limits<double>::infinity();
        EXPECT_THROW(makeCollisionBackend(type, infiniteMargin), std::invalid_argument) << toString(type);
    }
}
