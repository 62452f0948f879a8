// CL-CBS's swept checks against a reference written here: the motion sampled finely, each sample
// judged by the exact signed distance of the boxes. A sample spacing of 1/N bounds the distance
// the reference can miss by L / N (L: the speed bound of a body point), so wherever the sampled
// gap is below zero or above that bound the reference is certain and the swept check must agree.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "detail/PointPath.h"
#include "detail/SweptFootprint.h"

using namespace ompl_pushr;
using namespace ompl_pushr::detail;

namespace
{
    constexpr int kSamples = 4000;

    const Footprint kCar{2.0, 1.0, 1.0};  // the CL-CBS benchmark car

    SweptFootprint sweep(const Pose2 &start, double curvature, double length)
    {
        return makeSwept(kCar, 0.0, start, {curvature, length});
    }

    BoxFrame boxAt(const SweptFootprint &swept, double fraction)
    {
        const Pose2 pose =
            poseAlongArc({swept.startX, swept.startY, swept.startYaw}, {swept.curvature, swept.length}, fraction);
        return makeBoxFrame(swept.footprint, pose);
    }

    /** Least sampled signed distance over the step. */
    template <typename GapAt>
    double sampledGap(GapAt &&gapAt)
    {
        double least = INFINITY;
        for (int k = 0; k <= kSamples; ++k)
            least = std::min(least, gapAt(static_cast<double>(k) / kSamples));
        return least;
    }

    /** A random motion of the benchmark car near the origin: straight or an arc of radius 1.5-6 m. */
    SweptFootprint randomSweep(std::mt19937 &random)
    {
        std::uniform_real_distribution<double> unit(-1.0, 1.0);
        const Pose2 start{unit(random), unit(random), M_PI * unit(random)};
        const int kind = static_cast<int>(random() % 4);
        const double curvature =
            kind == 0 ? 0.0
                      : (kind == 3 ? 0.0 : 1.0) / (3.75 + 2.25 * unit(random)) * (unit(random) > 0.0 ? 1.0 : -1.0);
        const double length = kind == 3 ? 0.0 : 3.0 * unit(random);
        return sweep(start, curvature, length);
    }

    void expectAgreement(bool swept, double gap, double lipschitz, const std::string &what)
    {
        if (gap <= 0.0)
            EXPECT_TRUE(swept) << what << ": the samples overlap by " << -gap << " m";
        else if (gap > lipschitz / kSamples + 1e-9)
            EXPECT_FALSE(swept) << what << ": the samples keep a gap of " << gap << " m";
    }
}  // namespace

TEST(PointPath, ArcSegmentDistanceMatchesDenseSampling)
{
    std::mt19937 random(7);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    for (int trial = 0; trial < 1000; ++trial)
    {
        const double sweepAngle = trial % 10 == 0 ? 0.0 : 4.0 * unit(random);
        const PointPath path =
            sweepAngle == 0.0 ? PointPath::segment(unit(random), unit(random), 2.0 * unit(random), 2.0 * unit(random))
                              : PointPath::arc(unit(random), unit(random), unit(random), unit(random), sweepAngle);
        const double ax = 2.0 * unit(random), ay = 2.0 * unit(random);
        const double bx = 2.0 * unit(random), by = 2.0 * unit(random);
        double sampled = INFINITY;
        constexpr int kPoints = 10000;
        for (int k = 0; k <= kPoints; ++k)
        {
            const double u = static_cast<double>(k) / kPoints;
            double x, y;
            if (path.straight())
            {
                x = path.startX + u * (path.endX - path.startX);
                y = path.startY + u * (path.endY - path.startY);
            }
            else
            {
                const double angle = u * path.sweep;
                const double rx = path.startX - path.centerX, ry = path.startY - path.centerY;
                x = path.centerX + std::cos(angle) * rx - std::sin(angle) * ry;
                y = path.centerY + std::sin(angle) * rx + std::cos(angle) * ry;
            }
            sampled = std::min(sampled, pointSegmentDistance(x, y, ax, ay, bx, by));
        }
        const double exact = pathSegmentDistance(path, ax, ay, bx, by);
        // The samples lie on the path: never below the exact distance, and at most half a spacing above.
        const double spacing = (path.straight() ? std::hypot(path.endX - path.startX, path.endY - path.startY)
                                                : path.radius * std::abs(path.sweep)) /
                               kPoints;
        EXPECT_LE(exact, sampled + 1e-12) << "trial " << trial;
        EXPECT_GE(exact, sampled - spacing - 1e-12) << "trial " << trial;
    }
}

TEST(SweptFootprint, DiscChecksAgreeWithDenseSampling)
{
    std::mt19937 random(11);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    int decided = 0;
    for (int trial = 0; trial < 1500; ++trial)
    {
        const SweptFootprint swept = randomSweep(random);
        const Circle disc{4.0 * unit(random), 4.0 * unit(random), 0.8 * (1.0 + unit(random))};
        const double gap = sampledGap([&](double f) { return signedDistance(boxAt(swept, f), disc); });
        expectAgreement(sweptOverlap(swept, disc), gap, swept.lipschitz, "trial " + std::to_string(trial));
        decided += gap <= 0.0 || gap > swept.lipschitz / kSamples;
    }
    EXPECT_GT(decided, 1450);
}

TEST(SweptFootprint, BoxChecksAgreeWithDenseSampling)
{
    std::mt19937 random(13);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    for (int trial = 0; trial < 1500; ++trial)
    {
        const SweptFootprint swept = randomSweep(random);
        const BoxFrame box = makeBoxFrame(OrientedBox{4.0 * unit(random), 4.0 * unit(random), M_PI * unit(random),
                                                      0.1 + std::abs(unit(random)), 0.1 + std::abs(unit(random))});
        const double gap = sampledGap([&](double f) { return signedDistance(boxAt(swept, f), box); });
        expectAgreement(sweptOverlap(swept, box), gap, swept.lipschitz, "trial " + std::to_string(trial));
    }
}

TEST(SweptFootprint, LockStepPairsAgreeWithDenseSampling)
{
    std::mt19937 random(17);
    for (int trial = 0; trial < 1500; ++trial)
    {
        const SweptFootprint a = randomSweep(random);
        SweptFootprint b = randomSweep(random);
        if (trial % 3 == 0)  // the same turn: the closed-form relative motion
            b = sweep({b.startX + 2.0, b.startY, b.startYaw}, a.curvature, a.length);
        const double gap = sampledGap([&](double f) { return signedDistance(boxAt(a, f), boxAt(b, f)); });
        const double resolution = 1e-4;
        const bool swept = sweptOverlap(a, b, resolution);
        expectAgreement(swept, gap, a.lipschitz + b.lipschitz, "trial " + std::to_string(trial));
        if (swept)
        {
            // The contact handed to the constraint tree: the boxes grown by its gap overlap there.
            const SweptContact contact = sweptContact(a, b, resolution);
            EXPECT_LE(contact.gap, resolution + kContactRoundingMargin);
            EXPECT_TRUE(overlaps(frameAt(a, contact.fraction, contact.gap), frameAt(b, contact.fraction, 0.0)))
                << "trial " << trial;
        }
    }
}

// The cases the old 2 %-of-length tolerance got wrong: a car 1 mm from an obstacle is clear, a car
// that clips one by 1 mm is not, on a straight and on an arc.
TEST(SweptFootprint, OneMillimetreFromAnObstacleIsClearAndOneMillimetreIntoItIsNot)
{
    for (const double clearance : {1e-3, -1e-3})
    {
        // Driving straight along +x; the disc beside the car's left side, halfway along.
        const SweptFootprint straight = sweep({0.0, 0.0, 0.0}, 0.0, 2.118);
        const Circle beside{1.5, kCar.halfWidth + 0.8 + clearance, 0.8};
        EXPECT_EQ(sweptOverlap(straight, beside), clearance < 0.0) << clearance;
        const BoxFrame wall = makeBoxFrame(OrientedBox{1.5, kCar.halfWidth + 0.5 + clearance, 0.0, 0.5, 0.5});
        EXPECT_EQ(sweptOverlap(straight, wall), clearance < 0.0) << clearance;

        // Turning left about (0, 3): the outer front corner sweeps the circle of radius
        // hypot(front, 3 + halfWidth); a disc just outside it, on the ray halfway through the turn.
        const double radius = 3.0;
        const SweptFootprint arc = sweep({0.0, 0.0, 0.0}, 1.0 / radius, 2.118);
        const double cornerRadius = std::hypot(kCar.front, radius + kCar.halfWidth);
        const double cornerAngle = std::atan2(-(radius + kCar.halfWidth), kCar.front) + 0.5 * 2.118 / radius;
        const double distance = cornerRadius + 0.5 + clearance;
        const Circle outside{distance * std::cos(cornerAngle), radius + distance * std::sin(cornerAngle), 0.5};
        EXPECT_EQ(sweptOverlap(arc, outside), clearance < 0.0) << clearance;

        // A car parked ahead and to the left of one driving straight: the lock-step check is exact
        // here too.
        const SweptFootprint parked = sweep({5.0, 2.0 * kCar.halfWidth + clearance, 0.0}, 0.0, 0.0);
        EXPECT_EQ(sweptOverlap(straight, parked, 1e-3), clearance < 0.0) << clearance;
    }
}

TEST(SweptFootprint, BoundsChecksAreExact)
{
    Environment environment;
    environment.bounds = {0.0, 0.0, 10.0, 10.0};
    environment.boundsPolicy = BoundsPolicy::FootprintInside;
    environment.boundsMargin = 0.0;
    // Turning left, the outer front corner is the footprint's point farthest from the turning centre;
    // it passes straight below the centre mid-turn, `clearance` above the lower edge.
    const double radius = 3.0;
    const double turn = 2.118 / radius;
    for (const double clearance : {1e-3, -1e-3})
    {
        const double farthest = std::hypot(kCar.front, radius + kCar.halfWidth);
        const double cornerAngle = std::atan2(-(radius + kCar.halfWidth), kCar.front);
        const double startYaw = -0.5 * M_PI - cornerAngle - 0.5 * turn;
        const double centreY = farthest + clearance;
        const Pose2 start{5.0 + radius * std::sin(startYaw), centreY - radius * std::cos(startYaw), startYaw};
        EXPECT_EQ(sweptLeavesBounds(sweep(start, 1.0 / radius, 2.118), environment), clearance < 0.0) << clearance;
    }
    environment.boundsPolicy = BoundsPolicy::ReferencePointOnly;
    // The axle of a car turning left through heading +y is farthest right mid-turn, r (1 - cos 0.3)
    // beyond where it starts.
    const double bulge = radius * (1.0 - std::cos(0.3));
    for (const double clearance : {1e-3, -1e-3})
    {
        const SweptFootprint motion =
            sweep({10.0 - bulge - clearance, 5.0, 0.5 * M_PI - 0.3}, 1.0 / radius, 0.6 * radius);
        EXPECT_EQ(sweptLeavesBounds(motion, environment), clearance < 0.0) << clearance;
    }
}
