#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>

#include "ompl_pushr/validity/Collision2D.h"

using namespace ompl_pushr;

namespace
{
    OrientedBox square(double x, double y, double halfSide, double yaw = 0.0)
    {
        return {x, y, yaw, halfSide, halfSide};
    }

    using Polygon = std::array<std::array<double, 2>, 4>;

    /** Corners of a box, counter-clockwise. */
    Polygon cornersOf(const OrientedBox &box)
    {
        const double c = std::cos(box.yaw), s = std::sin(box.yaw);
        Polygon corners;
        const double signs[4][2] = {{1, 1}, {-1, 1}, {-1, -1}, {1, -1}};
        for (int i = 0; i < 4; ++i)
        {
            const double u = signs[i][0] * box.halfLength, v = signs[i][1] * box.halfWidth;
            corners[i] = {box.centerX + c * u - s * v, box.centerY + s * u + c * v};
        }
        return corners;
    }

    double cross(const std::array<double, 2> &o, const std::array<double, 2> &a, const std::array<double, 2> &b)
    {
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
    }

    bool insideConvex(const Polygon &polygon, const std::array<double, 2> &p)
    {
        for (int i = 0; i < 4; ++i)
            if (cross(polygon[i], polygon[(i + 1) % 4], p) < 0.0)
                return false;
        return true;
    }

    bool segmentsCross(const std::array<double, 2> &a, const std::array<double, 2> &b, const std::array<double, 2> &c,
                       const std::array<double, 2> &d)
    {
        const double d1 = cross(c, d, a), d2 = cross(c, d, b), d3 = cross(a, b, c), d4 = cross(a, b, d);
        return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
    }

    /** Brute force, independent of the separating-axis code: an edge crossing, or one polygon containing
        a corner of the other. */
    bool polygonsIntersect(const Polygon &a, const Polygon &b)
    {
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j)
                if (segmentsCross(a[i], a[(i + 1) % 4], b[j], b[(j + 1) % 4]))
                    return true;
        return insideConvex(a, b[0]) || insideConvex(b, a[0]);
    }

    double pointSegmentDistance(const std::array<double, 2> &p, const std::array<double, 2> &a,
                                const std::array<double, 2> &b)
    {
        const double ux = b[0] - a[0], uy = b[1] - a[1];
        const double t = std::clamp(((p[0] - a[0]) * ux + (p[1] - a[1]) * uy) / (ux * ux + uy * uy), 0.0, 1.0);
        return std::hypot(p[0] - a[0] - t * ux, p[1] - a[1] - t * uy);
    }

    /** Brute-force gap of disjoint polygons: least corner-to-edge distance both ways. */
    double polygonGap(const Polygon &a, const Polygon &b)
    {
        double gap = std::numeric_limits<double>::infinity();
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j)
            {
                gap = std::min(gap, pointSegmentDistance(a[i], b[j], b[(j + 1) % 4]));
                gap = std::min(gap, pointSegmentDistance(b[j], a[i], a[(i + 1) % 4]));
            }
        return gap;
    }
}  // namespace

TEST(Collision2D, TouchingBoxesOverlap)
{
    EXPECT_TRUE(overlaps(square(0.0, 0.0, 0.5), square(1.0, 0.0, 0.5)));
    EXPECT_DOUBLE_EQ(signedDistance(square(0.0, 0.0, 0.5), square(1.0, 0.0, 0.5)), 0.0);
    // Corner to corner.
    EXPECT_TRUE(overlaps(square(0.0, 0.0, 0.5), square(1.0, 1.0, 0.5)));
}

TEST(Collision2D, BoxesOneMillimetreApartAreSeparated)
{
    EXPECT_FALSE(overlaps(square(0.0, 0.0, 0.5), square(1.001, 0.0, 0.5)));
    EXPECT_NEAR(signedDistance(square(0.0, 0.0, 0.5), square(1.001, 0.0, 0.5)), 0.001, 1e-12);
    EXPECT_TRUE(overlaps(square(0.0, 0.0, 0.5), square(0.999, 0.0, 0.5)));
    EXPECT_NEAR(signedDistance(square(0.0, 0.0, 0.5), square(0.999, 0.0, 0.5)), -0.001, 1e-12);
    // Corner-to-corner gap along the diagonal: sqrt(2) mm.
    EXPECT_NEAR(signedDistance(square(0.0, 0.0, 0.5), square(1.001, 1.001, 0.5)), 0.001 * std::sqrt(2.0), 1e-12);
}

TEST(Collision2D, DiamondCornerAgainstFace)
{
    // A square turned 45 degrees reaches sqrt(2) * 0.5 from its centre along x.
    const double reach = 0.5 + 0.5 * std::sqrt(2.0);
    EXPECT_FALSE(overlaps(square(0.0, 0.0, 0.5), square(reach + 0.001, 0.0, 0.5, M_PI / 4)));
    EXPECT_TRUE(overlaps(square(0.0, 0.0, 0.5), square(reach - 0.001, 0.0, 0.5, M_PI / 4)));
    EXPECT_NEAR(signedDistance(square(0.0, 0.0, 0.5), square(reach + 0.001, 0.0, 0.5, M_PI / 4)), 0.001, 1e-12);
    EXPECT_NEAR(signedDistance(square(0.0, 0.0, 0.5), square(reach - 0.001, 0.0, 0.5, M_PI / 4)), -0.001, 1e-12);
    // Its axis-aligned bounding box overlaps along y as well, but a diagonal gap separates the diamond from
    // a square sitting off the corner: only the diamond's own axes reveal it.
    const OrientedBox diamond = square(0.0, 0.0, 0.5, M_PI / 4);
    const OrientedBox offCorner = square(0.9, 0.9, 0.5);
    EXPECT_FALSE(overlaps(diamond, offCorner));
    EXPECT_NEAR(signedDistance(diamond, offCorner), 0.9 * std::sqrt(2.0) - 0.5 * std::sqrt(2.0) - 0.5, 1e-12);
}

TEST(Collision2D, ContainmentWithoutEdgeCrossingIsACollision)
{
    // CL-CBS's edge-intersection test misses this case (docs/original-pushr.md §3.2).
    const OrientedBox outer{1.0, 2.0, 0.3, 1.0, 0.5};
    const OrientedBox inner{1.0, 2.0, 1.2, 0.1, 0.05};
    EXPECT_TRUE(overlaps(outer, inner));
    EXPECT_TRUE(overlaps(inner, outer));
    // The inner box leaves fastest across the outer box's long sides; its extent across them is
    // 0.1 |sin(0.9)| + 0.05 |cos(0.9)|.
    const double innerExtentAcross = 0.1 * std::abs(std::sin(0.9)) + 0.05 * std::abs(std::cos(0.9));
    EXPECT_NEAR(signedDistance(outer, inner), -(0.5 + innerExtentAcross), 1e-12);
    EXPECT_TRUE(
        footprintsOverlap(Footprint{1.0, 1.0, 1.0}, {0.0, 0.0, 0.0}, Footprint{0.1, 0.1, 0.1}, {0.2, 0.1, 0.7}));
}

TEST(Collision2D, CircleNearACorner)
{
    // The disc is off the corner by 0.1 along both axes: within `radius` of both face lines, but
    // sqrt(2) * 0.1 = 0.1414 from the corner itself.
    const OrientedBox box = square(0.0, 0.0, 0.5);
    EXPECT_FALSE(overlaps(box, Circle{0.6, 0.6, 0.14}));
    EXPECT_TRUE(overlaps(box, Circle{0.6, 0.6, 0.1415}));
    EXPECT_NEAR(signedDistance(box, Circle{0.6, 0.6, 0.14}), 0.1 * std::sqrt(2.0) - 0.14, 1e-12);
    // Touching a face.
    EXPECT_TRUE(overlaps(box, Circle{0.75, 0.0, 0.25}));
    EXPECT_NEAR(signedDistance(box, Circle{0.75, 0.0, 0.25}), 0.0, 1e-15);
    // Centre inside: leaves through the nearest face (0.1 away).
    EXPECT_NEAR(signedDistance(box, Circle{0.4, 0.0, 0.2}), -0.3, 1e-12);
    // The same corner case for a rotated box, in the box's frame.
    const OrientedBox turned = square(1.0, 1.0, 0.5, 0.6);
    const double c = std::cos(0.6), s = std::sin(0.6);
    const Circle offTurnedCorner{1.0 + c * 0.6 - s * 0.6, 1.0 + s * 0.6 + c * 0.6, 0.14};
    EXPECT_FALSE(overlaps(turned, offTurnedCorner));
    EXPECT_NEAR(signedDistance(turned, offTurnedCorner), 0.1 * std::sqrt(2.0) - 0.14, 1e-12);
}

TEST(Collision2D, InsideBoundsCountsAllCorners)
{
    const WorkspaceBounds bounds{0.0, 0.0, 4.0, 6.0};
    // Corners exactly on the grown boundary are inside.
    EXPECT_TRUE(insideBounds(OrientedBox{0.0, 3.0, 0.0, 0.5, 0.2}, bounds, 0.5));
    EXPECT_FALSE(insideBounds(OrientedBox{-0.001, 3.0, 0.0, 0.5, 0.2}, bounds, 0.5));
    // Turned 90 degrees, the half width 0.2 faces the boundary instead.
    EXPECT_TRUE(insideBounds(OrientedBox{-0.3, 3.0, M_PI / 2, 0.5, 0.2}, bounds, 0.5));
    EXPECT_FALSE(insideBounds(OrientedBox{-0.31, 3.0, M_PI / 2, 0.5, 0.2}, bounds, 0.5));
    // At 45 degrees a corner reaches (0.5 + 0.2) / sqrt(2) = 0.4950 along x.
    EXPECT_TRUE(insideBounds(OrientedBox{4.0, 3.0, M_PI / 4, 0.5, 0.2}, bounds, 0.4951));
    EXPECT_FALSE(insideBounds(OrientedBox{4.0, 3.0, M_PI / 4, 0.5, 0.2}, bounds, 0.4949));
    EXPECT_NEAR(boundsClearance(makeBoxFrame(OrientedBox{4.0, 3.0, M_PI / 4, 0.5, 0.2}), bounds, 0.5),
                0.5 - 0.7 / std::sqrt(2.0), 1e-12);
}

TEST(Collision2D, FootprintInsidePolicyUsesTheWholeFootprintAndMargin)
{
    Environment environment;  // 4 x 6 m, FootprintInside, margin 0.5
    const Footprint car = Footprint::mushrCar();
    // On the left edge facing out: the bumper is 0.40 m beyond x = 0, inside the 0.5 m margin.
    EXPECT_FALSE(footprintCollides(car, {0.0, 3.0, -M_PI}, environment));
    environment.boundsMargin = 0.39;
    EXPECT_TRUE(footprintCollides(car, {0.0, 3.0, -M_PI}, environment));
    EXPECT_EQ(collide(car, {0.0, 3.0, -M_PI}, environment).contact, CollisionResult::Contact::Bounds);
    // Facing in, only the 0.10 m rear overhang is outside.
    EXPECT_FALSE(footprintCollides(car, {0.0, 3.0, 0.0}, environment));
    environment.boundsMargin = 0.0;
    EXPECT_TRUE(footprintCollides(car, {0.0, 3.0, 0.0}, environment));
    EXPECT_FALSE(footprintCollides(car, {0.1, 3.0, 0.0}, environment));
    EXPECT_NEAR(footprintClearance(car, {0.3, 3.0, 0.0}, environment), 0.2, 1e-12);
    EXPECT_NEAR(footprintClearance(car, {0.05, 3.0, 0.0}, environment), -0.05, 1e-12);
}

TEST(Collision2D, ReferencePointPolicyIgnoresTheBody)
{
    Environment environment;
    environment.boundsPolicy = BoundsPolicy::ReferencePointOnly;
    const Footprint car = Footprint::mushrCar();
    // PuSHR's drop-off goals put the rear axle on the edge with half the car outside (docs/original-pushr.md §2.2).
    EXPECT_FALSE(footprintCollides(car, {0.0, 0.45, -M_PI}, environment));
    EXPECT_FALSE(footprintCollides(car, {4.0, 6.0, M_PI / 4}, environment));
    EXPECT_TRUE(footprintCollides(car, {-0.01, 3.0, 0.0}, environment));
    EXPECT_TRUE(footprintCollides(car, {2.0, 6.01, 0.0}, environment));
    EXPECT_NEAR(footprintClearance(car, {0.25, 3.0, 0.0}, environment), 0.25, 1e-12);
}

TEST(Collision2D, FootprintAgainstObstaclesReportsTheContact)
{
    Environment environment;
    environment.boxObstacles.push_back({1.0, 1.0, 0.0, 0.05, 0.05});
    environment.boxObstacles.push_back({2.0, 3.0, 0.3, 0.05, 0.05});
    environment.circleObstacles.push_back({3.0, 5.0, 0.1});
    const Footprint car = Footprint::mushrCar();
    // The bumper, 0.40 m ahead of the axle, touches the block's face x = 0.95 when the axle is at 0.55.
    EXPECT_TRUE(footprintCollides(car, {0.5501, 1.0, 0.0}, environment));
    EXPECT_FALSE(footprintCollides(car, {0.549, 1.0, 0.0}, environment));
    EXPECT_NEAR(footprintClearance(car, {0.549, 1.0, 0.0}, environment), 0.001, 1e-12);

    CollisionRequest request;
    request.computeClearance = true;
    const CollisionResult hit = collide(car, {2.0, 3.0, 1.0}, environment, request);
    EXPECT_TRUE(hit.collision);
    EXPECT_EQ(hit.contact, CollisionResult::Contact::BoxObstacle);
    EXPECT_EQ(hit.obstacleIndex, 1u);
    EXPECT_LT(hit.clearance, 0.0);

    const CollisionResult disc = collide(car, {2.51, 5.0, 0.0}, environment);
    EXPECT_TRUE(disc.collision);
    EXPECT_EQ(disc.contact, CollisionResult::Contact::CircleObstacle);
    EXPECT_EQ(disc.obstacleIndex, 0u);
    // 0.4 m bumper, disc centre 0.5 m ahead with radius 0.1: touching.
    EXPECT_NEAR(footprintClearance(car, {2.5, 5.0, 0.0}, environment), 0.0, 1e-12);
    EXPECT_NEAR(footprintClearance(car, {2.45, 5.0, 0.0}, environment), 0.05, 1e-12);

    const CollisionResult free = collide(car, {3.0, 1.0, 0.0}, environment, request);
    EXPECT_FALSE(free.collision);
    EXPECT_EQ(free.contact, CollisionResult::Contact::None);
    // Nearest is the grown right bound: 4.5 - (3.0 + 0.4).
    EXPECT_NEAR(free.clearance, 1.1, 1e-12);
}

TEST(Collision2D, FootprintsOverlapMatchesBruteForcePolygons)
{
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> position(-1.0, 1.0);
    std::uniform_real_distribution<double> yaw(-M_PI, M_PI);
    std::uniform_real_distribution<double> size(0.02, 0.6);
    int overlapsFound = 0, skippedNearTouching = 0;
    for (int i = 0; i < 50000; ++i)
    {
        const Footprint a{size(rng), size(rng), size(rng) / 2};
        const Footprint b{size(rng), size(rng), size(rng) / 2};
        const Pose2 poseA{position(rng), position(rng), yaw(rng)};
        const Pose2 poseB{position(rng), position(rng), yaw(rng)};
        const double distance = footprintDistance(a, poseA, b, poseB);
        // Floating-point orientation tests cannot decide exact touching; 1e-9 m is far below any
        // tolerance that matters and far above the rounding of these sums (~1e-16 m).
        if (std::abs(distance) < 1e-9)
        {
            ++skippedNearTouching;
            continue;
        }
        const Polygon pa = cornersOf(a.at(poseA)), pb = cornersOf(b.at(poseB));
        const bool expected = polygonsIntersect(pa, pb);
        ASSERT_EQ(footprintsOverlap(a, poseA, b, poseB), expected) << "pair " << i;
        ASSERT_EQ(distance <= 0.0, expected) << "pair " << i;
        if (expected)
            ++overlapsFound;
        else
            ASSERT_NEAR(distance, polygonGap(pa, pb), 1e-12) << "pair " << i;
    }
    EXPECT_GT(overlapsFound, 5000);
    EXPECT_LT(overlapsFound, 45000);
    EXPECT_LT(skippedNearTouching, 5);
}

TEST(Collision2D, PenetrationDepthSeparatesTheBoxes)
{
    // Moving one box by the penetration depth along the best axis must just separate them: check with
    // the brute-force distance on a sample of random overlapping pairs.
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> position(-0.5, 0.5);
    std::uniform_real_distribution<double> yaw(-M_PI, M_PI);
    std::uniform_real_distribution<double> half(0.05, 0.5);
    int checked = 0;
    while (checked < 2000)
    {
        const OrientedBox a{position(rng), position(rng), yaw(rng), half(rng), half(rng)};
        OrientedBox b{position(rng), position(rng), yaw(rng), half(rng), half(rng)};
        const double depth = -signedDistance(a, b);
        if (depth <= 1e-6)
            continue;
        ++checked;
        // No translation shorter than the depth separates them: try 64 directions at 0.999 of it.
        for (int k = 0; k < 64; ++k)
        {
            const double angle = 2.0 * M_PI * k / 64;
            OrientedBox moved = b;
            moved.centerX += 0.999 * depth * std::cos(angle);
            moved.centerY += 0.999 * depth * std::sin(angle);
            ASSERT_TRUE(polygonsIntersect(cornersOf(a), cornersOf(moved)));
        }
    }
}
