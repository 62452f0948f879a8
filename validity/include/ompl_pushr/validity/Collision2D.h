#ifndef OMPL_PUSHR_VALIDITY_COLLISION_2D_H
#define OMPL_PUSHR_VALIDITY_COLLISION_2D_H

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "ompl_pushr/state_spaces/Pose2.h"
#include "ompl_pushr/validity/Environment.h"
#include "ompl_pushr/validity/Footprint.h"
#include "ompl_pushr/validity/Shapes.h"

/* Exact 2-D geometry for car footprints, blocks and obstacles: separating-axis overlap tests and signed
   distances between oriented boxes and circles, workspace-bounds tests, and the full static check of a
   footprint against an Environment.

   Everything here is allocation-free and stateless (thread-safe); the kernels are inline because CL-CBS's
   low level calls them millions of times per plan. Touching an obstacle counts as overlap; a corner exactly on
   a (grown) bound line counts as inside. */

namespace ompl_pushr
{
    /** \brief An oriented box with its unit axis and circumradius precomputed: the form the kernels below
        work on, so a query does no trigonometry per obstacle. */
    struct BoxFrame
    {
        /** \brief Centre, x (metres). */
        double centerX{0.0};
        /** \brief Centre, y (metres). */
        double centerY{0.0};
        /** \brief cos(yaw): x component of the box's own x axis. */
        double axisX{1.0};
        /** \brief sin(yaw): y component of the box's own x axis. */
        double axisY{0.0};
        /** \brief Half extent along the box's own x axis. */
        double halfLength{0.0};
        /** \brief Half extent along the box's own y axis. */
        double halfWidth{0.0};
        /** \brief Radius of the circle about the centre through the four corners. */
        double boundingRadius{0.0};
    };

    /** \brief The frame of an oriented box. */
    inline BoxFrame makeBoxFrame(const OrientedBox &box)
    {
        return {box.centerX,
                box.centerY,
                std::cos(box.yaw),
                std::sin(box.yaw),
                box.halfLength,
                box.halfWidth,
                std::sqrt(box.halfLength * box.halfLength + box.halfWidth * box.halfWidth)};
    }

    /** \brief The frame of a footprint grown by \e extra on every side, with its rear axle at (x, y) heading
        (cosYaw, sinYaw): the box of Footprint::at() without trigonometry, for kernels that move many boxes. */
    inline BoxFrame makeBoxFrame(const Footprint &footprint, double x, double y, double cosYaw, double sinYaw,
                                 double extra = 0.0)
    {
        const double centerOffset = footprint.centreAhead();
        const double halfLength = 0.5 * footprint.length() + extra;
        const double halfWidth = footprint.halfWidth + extra;
        return {x + centerOffset * cosYaw,
                y + centerOffset * sinYaw,
                cosYaw,
                sinYaw,
                halfLength,
                halfWidth,
                std::sqrt(halfLength * halfLength + halfWidth * halfWidth)};
    }

    /** \brief The frame of a footprint placed at a rear-axle pose (same box as Footprint::at()). */
    inline BoxFrame makeBoxFrame(const Footprint &footprint, const Pose2 &pose)
    {
        return makeBoxFrame(footprint, pose.x, pose.y, std::cos(pose.yaw), std::sin(pose.yaw));
    }

    /** \brief Half extents of the box's axis-aligned bounding box (x, y). */
    inline void axisAlignedHalfExtents(const BoxFrame &box, double &extentX, double &extentY)
    {
        const double absCos = std::abs(box.axisX);
        const double absSin = std::abs(box.axisY);
        extentX = box.halfLength * absCos + box.halfWidth * absSin;
        extentY = box.halfLength * absSin + box.halfWidth * absCos;
    }

    /** \brief Separating-axis test of two oriented boxes; touching counts as overlap. The four candidate
        axes are the boxes' own axes; the projections of a box's half extents onto an axis reduce to the
        cosine and sine of the relative angle, so the whole test is a few multiply-adds. */
    inline bool overlaps(const BoxFrame &a, const BoxFrame &b)
    {
        const double dx = b.centerX - a.centerX;
        const double dy = b.centerY - a.centerY;
        const double relativeCos = std::abs(a.axisX * b.axisX + a.axisY * b.axisY);
        const double relativeSin = std::abs(a.axisX * b.axisY - a.axisY * b.axisX);
        if (std::abs(dx * a.axisX + dy * a.axisY) >
            a.halfLength + b.halfLength * relativeCos + b.halfWidth * relativeSin)
            return false;
        if (std::abs(dy * a.axisX - dx * a.axisY) >
            a.halfWidth + b.halfLength * relativeSin + b.halfWidth * relativeCos)
            return false;
        if (std::abs(dx * b.axisX + dy * b.axisY) >
            b.halfLength + a.halfLength * relativeCos + a.halfWidth * relativeSin)
            return false;
        if (std::abs(dy * b.axisX - dx * b.axisY) >
            b.halfWidth + a.halfLength * relativeSin + a.halfWidth * relativeCos)
            return false;
        return true;
    }

    /** \brief Squared distance from a point to the (solid) box; zero inside. */
    inline double squaredDistanceToBox(const BoxFrame &box, double x, double y)
    {
        const double dx = x - box.centerX;
        const double dy = y - box.centerY;
        const double outsideAlong = std::max(std::abs(dx * box.axisX + dy * box.axisY) - box.halfLength, 0.0);
        const double outsideAcross = std::max(std::abs(dy * box.axisX - dx * box.axisY) - box.halfWidth, 0.0);
        return outsideAlong * outsideAlong + outsideAcross * outsideAcross;
    }

    /** \brief Box-disc overlap: the disc's centre within \e radius of the box; touching counts as overlap. */
    inline bool overlaps(const BoxFrame &box, const Circle &circle)
    {
        return squaredDistanceToBox(box, circle.centerX, circle.centerY) <= circle.radius * circle.radius;
    }

    /** \brief Whether the circumscribed circles of two boxes are disjoint: a cheap proof of separation. */
    inline bool boundingCirclesDisjoint(const BoxFrame &a, const BoxFrame &b)
    {
        const double dx = b.centerX - a.centerX;
        const double dy = b.centerY - a.centerY;
        const double reach = a.boundingRadius + b.boundingRadius;
        return dx * dx + dy * dy > reach * reach;
    }

    /** \brief Signed distance between two oriented boxes: the Euclidean gap when disjoint, minus the
        penetration depth (the shortest translation that separates them) when they overlap, zero when
        touching. For convex polygons the penetration depth is the smallest overlap over the edge normals,
        and the gap of disjoint ones is realised at a corner of one of them. */
    inline double signedDistance(const BoxFrame &a, const BoxFrame &b)
    {
        const double dx = b.centerX - a.centerX;
        const double dy = b.centerY - a.centerY;
        const double relativeCos = std::abs(a.axisX * b.axisX + a.axisY * b.axisY);
        const double relativeSin = std::abs(a.axisX * b.axisY - a.axisY * b.axisX);
        // Gap along each axis (negative = overlap of the projections).
        const double gapAlongA = std::abs(dx * a.axisX + dy * a.axisY) -
                                 (a.halfLength + b.halfLength * relativeCos + b.halfWidth * relativeSin);
        const double gapAcrossA = std::abs(dy * a.axisX - dx * a.axisY) -
                                  (a.halfWidth + b.halfLength * relativeSin + b.halfWidth * relativeCos);
        const double gapAlongB = std::abs(dx * b.axisX + dy * b.axisY) -
                                 (b.halfLength + a.halfLength * relativeCos + a.halfWidth * relativeSin);
        const double gapAcrossB = std::abs(dy * b.axisX - dx * b.axisY) -
                                  (b.halfWidth + a.halfLength * relativeSin + a.halfWidth * relativeCos);
        const double largestGap = std::max(std::max(gapAlongA, gapAcrossA), std::max(gapAlongB, gapAcrossB));
        if (largestGap <= 0.0)
            return largestGap;

        double squaredGap = std::numeric_limits<double>::infinity();
        const BoxFrame *boxes[2] = {&a, &b};
        for (int i = 0; i < 2; ++i)
        {
            const BoxFrame &corners = *boxes[i];
            const BoxFrame &other = *boxes[1 - i];
            const double alongX = corners.halfLength * corners.axisX;
            const double alongY = corners.halfLength * corners.axisY;
            const double acrossX = -corners.halfWidth * corners.axisY;
            const double acrossY = corners.halfWidth * corners.axisX;
            for (double sideAlong : {-1.0, 1.0})
                for (double sideAcross : {-1.0, 1.0})
                    squaredGap = std::min(
                        squaredGap,
                        squaredDistanceToBox(other, corners.centerX + sideAlong * alongX + sideAcross * acrossX,
                                             corners.centerY + sideAlong * alongY + sideAcross * acrossY));
        }
        return std::sqrt(squaredGap);
    }

    /** \brief Signed distance between a box and a disc: gap when disjoint, minus the penetration depth
        when they overlap. */
    inline double signedDistance(const BoxFrame &box, const Circle &circle)
    {
        const double dx = circle.centerX - box.centerX;
        const double dy = circle.centerY - box.centerY;
        const double outsideAlong = std::abs(dx * box.axisX + dy * box.axisY) - box.halfLength;
        const double outsideAcross = std::abs(dy * box.axisX - dx * box.axisY) - box.halfWidth;
        if (outsideAlong > 0.0 || outsideAcross > 0.0)
        {
            const double along = std::max(outsideAlong, 0.0);
            const double across = std::max(outsideAcross, 0.0);
            return std::sqrt(along * along + across * across) - circle.radius;
        }
        // Centre inside: the disc must leave through the nearest side.
        return std::max(outsideAlong, outsideAcross) - circle.radius;
    }

    /** \brief The box lies inside the bounds grown by \e margin (all four corners, boundary included). */
    inline bool insideBounds(const BoxFrame &box, const WorkspaceBounds &bounds, double margin)
    {
        double extentX, extentY;
        axisAlignedHalfExtents(box, extentX, extentY);
        return box.centerX - extentX >= bounds.minX - margin && box.centerX + extentX <= bounds.maxX + margin &&
               box.centerY - extentY >= bounds.minY - margin && box.centerY + extentY <= bounds.maxY + margin;
    }

    /** \brief Signed clearance of a box from the outside of the bounds grown by \e margin: the least distance
        of a corner to a grown bound line, negative by the depth of the farthest corner beyond a line. */
    inline double boundsClearance(const BoxFrame &box, const WorkspaceBounds &bounds, double margin)
    {
        double extentX, extentY;
        axisAlignedHalfExtents(box, extentX, extentY);
        return std::min(
            std::min(box.centerX - extentX - (bounds.minX - margin), bounds.maxX + margin - (box.centerX + extentX)),
            std::min(box.centerY - extentY - (bounds.minY - margin), bounds.maxY + margin - (box.centerY + extentY)));
    }

    /** \brief Signed clearance of a point from the outside of the bounds: the least distance to a bound
        line, negative by the largest violation when outside. */
    inline double pointBoundsClearance(double x, double y, const WorkspaceBounds &bounds)
    {
        return std::min(std::min(x - bounds.minX, bounds.maxX - x), std::min(y - bounds.minY, bounds.maxY - y));
    }

    /** \brief Whether a footprint placed as \e car at \e pose satisfies the environment's bounds policy. */
    inline bool satisfiesBoundsPolicy(const BoxFrame &car, const Pose2 &pose, const Environment &environment)
    {
        return environment.boundsPolicy == BoundsPolicy::FootprintInside
                   ? insideBounds(car, environment.bounds, environment.boundsMargin)
                   : environment.bounds.contains(pose.x, pose.y);
    }

    /** \brief Signed clearance from the bounds under the environment's policy (footprint or reference point). */
    inline double boundsPolicyClearance(const BoxFrame &car, const Pose2 &pose, const Environment &environment)
    {
        return environment.boundsPolicy == BoundsPolicy::FootprintInside
                   ? boundsClearance(car, environment.bounds, environment.boundsMargin)
                   : pointBoundsClearance(pose.x, pose.y, environment.bounds);
    }

    /** \brief Separating-axis test of two oriented boxes; touching counts as overlap. */
    inline bool overlaps(const OrientedBox &a, const OrientedBox &b)
    {
        return overlaps(makeBoxFrame(a), makeBoxFrame(b));
    }

    /** \brief Whether \e box overlaps any of \e boxes (overlaps(); touching counts). */
    inline bool overlapsAny(const OrientedBox &box, const std::vector<OrientedBox> &boxes)
    {
        return std::any_of(boxes.begin(), boxes.end(),
                           [&box](const OrientedBox &other) { return overlaps(box, other); });
    }

    /** \brief Box-disc overlap; touching counts as overlap. */
    inline bool overlaps(const OrientedBox &box, const Circle &circle)
    {
        return overlaps(makeBoxFrame(box), circle);
    }

    /** \brief The box lies inside the bounds grown by margin (all four corners). */
    inline bool insideBounds(const OrientedBox &box, const WorkspaceBounds &bounds, double margin)
    {
        return insideBounds(makeBoxFrame(box), bounds, margin);
    }

    /** \brief Signed distance between two oriented boxes (negative = penetration depth). */
    inline double signedDistance(const OrientedBox &a, const OrientedBox &b)
    {
        return signedDistance(makeBoxFrame(a), makeBoxFrame(b));
    }

    /** \brief Signed distance between a box and a disc (negative = penetration depth). */
    inline double signedDistance(const OrientedBox &box, const Circle &circle)
    {
        return signedDistance(makeBoxFrame(box), circle);
    }

    /** \brief What a collision query reports on (FCL-style request). */
    struct CollisionRequest
    {
        /** \brief Also compute the signed clearance (all obstacles are visited); otherwise the query stops at
            the first contact. */
        bool computeClearance{false};
    };

    /** \brief What a collision query found (FCL-style result). */
    struct CollisionResult
    {
        /** \brief The first constraint found violated. */
        enum class Contact
        {
            None,
            Bounds,
            BoxObstacle,
            CircleObstacle
        };

        bool collision{false};
        Contact contact{Contact::None};
        /** \brief Index into Environment::boxObstacles or ::circleObstacles, for obstacle contacts. */
        std::size_t obstacleIndex{0};
        /** \brief Signed clearance (negative = deepest penetration), when requested; +inf with nothing to
            hit. */
        double clearance{std::numeric_limits<double>::infinity()};
    };

    /** \brief Full static check of a footprint at a pose against an environment (bounds policy + obstacles),
        with the request's options. */
    CollisionResult collide(const Footprint &footprint, const Pose2 &pose, const Environment &environment,
                            const CollisionRequest &request = {});

    /** \brief Full static check of a footprint at a pose against an Environment (bounds policy + obstacles). */
    bool footprintCollides(const Footprint &footprint, const Pose2 &pose, const Environment &environment);

    /** \brief Signed clearance of a footprint at a pose: the least signed distance to an obstacle or to the
        bounds under the bounds policy (negative = deepest penetration); +inf with nothing to hit. */
    double footprintClearance(const Footprint &footprint, const Pose2 &pose, const Environment &environment);

    /** \brief Pairwise robot-robot check (bounding-circle prefilter, then SAT); touching counts as overlap. */
    bool footprintsOverlap(const Footprint &a, const Pose2 &poseA, const Footprint &b, const Pose2 &poseB);

    /** \brief Signed distance between two placed footprints (negative = penetration depth). */
    double footprintDistance(const Footprint &a, const Pose2 &poseA, const Footprint &b, const Pose2 &poseB);
}  // namespace ompl_pushr

#endif
