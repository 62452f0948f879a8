#ifndef OMPL_PUSHR_MULTIROBOT_DETAIL_SWEPT_FOOTPRINT_H
#define OMPL_PUSHR_MULTIROBOT_DETAIL_SWEPT_FOOTPRINT_H

#include <algorithm>
#include <cmath>

#include "ompl_pushr/state_spaces/CarKinematics.h"
#include "ompl_pushr/state_spaces/Pose2.h"
#include "ompl_pushr/validity/Collision2D.h"
#include "ompl_pushr/validity/Environment.h"
#include "ompl_pushr/validity/Footprint.h"

/* Conservative swept collision checks of car footprints over one time step.

   A step is one constant-curvature motion. Over a fraction interval of half-width h around a mid
   fraction m, every point of a footprint stays within h * L of where it is at m, where L bounds the
   speed of any body point per unit fraction: |length| * (1 + |curvature| * rho) for body points at
   most rho from the rear axle. So two footprints inflated by h * L_a and h * L_b at m that do not
   overlap cannot overlap anywhere in the interval (both move in lock-step). Bisection refines only
   near contact and declares a contact once the summed inflation is below the sweep tolerance: the
   test never misses a contact and reports a false one only within that tolerance. */

namespace ompl_pushr::detail
{
    /** \brief A footprint (possibly inflated) driven through one motion during one time step. */
    struct SweptFootprint
    {
        double startX{0.0};
        double startY{0.0};
        double startYaw{0.0};
        double startCos{1.0};
        double startSin{0.0};
        double curvature{0.0};
        double length{0.0};
        Footprint footprint;    ///< inflated
        double lipschitz{0.0};  ///< bound on any body point's displacement per unit fraction
        double reach{0.0};      ///< radius about the start axle containing the whole sweep

        bool isStatic() const { return length == 0.0; }
    };

    /** \brief Distance from the rear axle to the farthest footprint corner, with \e inflation. */
    inline double bodyRadius(const Footprint &footprint, double inflation)
    {
        return std::hypot(std::max(footprint.front, footprint.back) + inflation, footprint.halfWidth + inflation);
    }

    /** \brief A pose with the sine and cosine of its yaw, computed once for many queries. */
    struct PoseFrame
    {
        double x{0.0}, y{0.0}, yaw{0.0}, cosYaw{1.0}, sinYaw{0.0};

        PoseFrame() = default;
        explicit PoseFrame(const Pose2 &pose)
            : x(pose.x), y(pose.y), yaw(pose.yaw), cosYaw(std::cos(pose.yaw)), sinYaw(std::sin(pose.yaw))
        {
        }
    };

    inline SweptFootprint makeSwept(const Footprint &footprint, double inflation, const PoseFrame &start,
                                    const ArcMotion &motion)
    {
        SweptFootprint swept;
        swept.startX = start.x;
        swept.startY = start.y;
        swept.startYaw = start.yaw;
        swept.startCos = start.cosYaw;
        swept.startSin = start.sinYaw;
        swept.curvature = motion.curvature;
        swept.length = motion.length;
        swept.footprint = footprint.inflated(inflation);
        const double rho = bodyRadius(footprint, inflation);
        swept.lipschitz = std::abs(motion.length) * (1.0 + std::abs(motion.curvature) * rho);
        swept.reach = std::abs(motion.length) + rho;
        return swept;
    }

    inline SweptFootprint makeSwept(const Footprint &footprint, double inflation, const Pose2 &start,
                                    const ArcMotion &motion)
    {
        return makeSwept(footprint, inflation, PoseFrame(start), motion);
    }

    /** \brief The footprint's box at \e fraction, grown by \e extra on every side. */
    inline BoxFrame frameAt(const SweptFootprint &swept, double fraction, double extra)
    {
        double axleX = swept.startX;
        double axleY = swept.startY;
        double c = swept.startCos;
        double s = swept.startSin;
        if (swept.length != 0.0)
            advanceFrameAlongArc({swept.curvature, swept.length}, fraction, axleX, axleY, c, s);
        return makeBoxFrame(swept.footprint, axleX, axleY, c, s, extra);
    }

    /** \brief Whether the two sweeps' reach discs are disjoint (a cheap proof of separation). */
    inline bool reachDisjoint(const SweptFootprint &a, const SweptFootprint &b)
    {
        const double dx = a.startX - b.startX;
        const double dy = a.startY - b.startY;
        const double reach = a.reach + b.reach;
        return dx * dx + dy * dy > reach * reach;
    }

    /** \brief Bisection over [0, 1]: \e overlapAt(mid, half) tests the inflated shapes at the middle of
        an interval; returns true (and the contact fraction) once an overlapping interval is finer than
        \e tolerance in summed displacement (\e lipschitzSum per unit fraction). Earlier intervals are
        examined first, so the reported fraction is the earliest contact found. */
    template <typename OverlapAt>
    bool sweepFindsContact(double lipschitzSum, double tolerance, OverlapAt &&overlapAt, double *contactFraction)
    {
        struct Interval
        {
            double low, high;
        };
        Interval stack[96];
        int top = 0;
        stack[top++] = {0.0, 1.0};
        while (top > 0)
        {
            const Interval interval = stack[--top];
            const double mid = 0.5 * (interval.low + interval.high);
            const double half = 0.5 * (interval.high - interval.low);
            if (!overlapAt(mid, half))
                continue;
            if (half * lipschitzSum <= tolerance || half < 1e-9 || top > 90)
            {
                if (contactFraction != nullptr)
                    *contactFraction = mid;
                return true;
            }
            stack[top++] = {mid, interval.high};
            stack[top++] = {interval.low, mid};
        }
        return false;
    }

    /** \brief Where two lock-step sweeps first touch: the fraction and both footprints' extra
        inflation at that resolution (for building a constraint box). */
    struct SweptContact
    {
        double fraction{0.0};
        double extraA{0.0};
        double extraB{0.0};
    };

    /** \brief Whether two footprints moving in lock-step overlap during the step. */
    inline bool sweptOverlap(const SweptFootprint &a, const SweptFootprint &b, double tolerance,
                             SweptContact *contact = nullptr)
    {
        if (reachDisjoint(a, b))
            return false;
        double lastHalf = 0.0;
        double fraction = 0.0;
        const bool hit = sweepFindsContact(
            a.lipschitz + b.lipschitz, tolerance,
            [&](double mid, double half)
            {
                lastHalf = half;
                const BoxFrame boxA = frameAt(a, mid, half * a.lipschitz);
                const BoxFrame boxB = frameAt(b, mid, half * b.lipschitz);
                return !boundingCirclesDisjoint(boxA, boxB) && overlaps(boxA, boxB);
            },
            &fraction);
        if (hit && contact != nullptr)
            *contact = {fraction, lastHalf * a.lipschitz, lastHalf * b.lipschitz};
        return hit;
    }

    /** \brief Whether a sweep overlaps a fixed box during the step. */
    inline bool sweptOverlap(const SweptFootprint &a, const BoxFrame &box, double tolerance)
    {
        const double dx = a.startX - box.centerX;
        const double dy = a.startY - box.centerY;
        const double reach = a.reach + box.boundingRadius;
        if (dx * dx + dy * dy > reach * reach)
            return false;
        return sweepFindsContact(
            a.lipschitz, tolerance,
            [&](double mid, double half)
            {
                const BoxFrame boxA = frameAt(a, mid, half * a.lipschitz);
                return !boundingCirclesDisjoint(boxA, box) && overlaps(boxA, box);
            },
            nullptr);
    }

    /** \brief Whether a sweep overlaps a fixed disc during the step. */
    inline bool sweptOverlap(const SweptFootprint &a, const Circle &circle, double tolerance)
    {
        const double dx = a.startX - circle.centerX;
        const double dy = a.startY - circle.centerY;
        const double reach = a.reach + circle.radius;
        if (dx * dx + dy * dy > reach * reach)
            return false;
        return sweepFindsContact(
            a.lipschitz, tolerance,
            [&](double mid, double half) { return overlaps(frameAt(a, mid, half * a.lipschitz), circle); }, nullptr);
    }

    /** \brief Whether the rear axle's arc leaves the bounds (exact: the arc's extreme points are its
        ends and the points where its heading is a multiple of pi/2). */
    inline bool axleArcLeavesBounds(const SweptFootprint &a, const WorkspaceBounds &bounds)
    {
        auto outside = [&](double fraction)
        {
            const BoxFrame frame = frameAt(a, fraction, 0.0);
            const double x = frame.centerX - a.footprint.centreAhead() * frame.axisX;
            const double y = frame.centerY - a.footprint.centreAhead() * frame.axisY;
            return !bounds.contains(x, y);
        };
        if (outside(1.0) || outside(0.0))
            return true;
        const double turn = a.curvature * a.length;
        if (std::abs(turn) < 1e-12)
            return false;
        const double startYaw = a.startYaw;
        const double low = std::min(startYaw, startYaw + turn);
        const double high = std::max(startYaw, startYaw + turn);
        for (double extreme = std::ceil(low / (0.5 * M_PI)) * 0.5 * M_PI; extreme <= high; extreme += 0.5 * M_PI)
            if (outside((extreme - startYaw) / turn))
                return true;
        return false;
    }

    /** \brief Whether the sweep violates the environment's bounds policy during the step. */
    inline bool sweptLeavesBounds(const SweptFootprint &a, const Environment &environment, double tolerance)
    {
        const WorkspaceBounds &bounds = environment.bounds;
        if (environment.boundsPolicy == BoundsPolicy::ReferencePointOnly)
        {
            // The axle stays within |length| of its start.
            const double travel = std::abs(a.length);
            if (a.startX - travel >= bounds.minX && a.startX + travel <= bounds.maxX &&
                a.startY - travel >= bounds.minY && a.startY + travel <= bounds.maxY)
                return false;
            return axleArcLeavesBounds(a, bounds);
        }
        const double margin = environment.boundsMargin;
        if (a.startX - a.reach >= bounds.minX - margin && a.startX + a.reach <= bounds.maxX + margin &&
            a.startY - a.reach >= bounds.minY - margin && a.startY + a.reach <= bounds.maxY + margin)
            return false;
        return sweepFindsContact(
            a.lipschitz, tolerance,
            [&](double mid, double half) { return !insideBounds(frameAt(a, mid, half * a.lipschitz), bounds, margin); },
            nullptr);
    }
}  // namespace ompl_pushr::detail

#endif
