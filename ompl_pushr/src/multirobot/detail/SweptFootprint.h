#ifndef OMPL_PUSHR_MULTIROBOT_DETAIL_SWEPT_FOOTPRINT_H
#define OMPL_PUSHR_MULTIROBOT_DETAIL_SWEPT_FOOTPRINT_H

#include <algorithm>
#include <cmath>

#include "ompl_pushr/state_spaces/CarKinematics.h"
#include "ompl_pushr/state_spaces/Pose2.h"
#include "ompl_pushr/validity/Collision2D.h"
#include "ompl_pushr/validity/Environment.h"
#include "ompl_pushr/validity/Footprint.h"
#include "PointPath.h"

/* Swept collision checks of car footprints over one time step (one constant-curvature motion).

   Exact wherever the relative motion of the two shapes is a rotation about a fixed point or a
   curvilinear translation: a footprint against an obstacle, a constraint box or a parked robot, and
   two robots that turn by the same angle in the step (both straight, both the same arc). Two
   convex polygons that are disjoint at the start first touch where a corner of one meets the
   boundary of the other, and under such a motion each corner's relative path is a circular arc or
   a segment, whose distance from an edge is closed-form (PointPath.h); a disc touches the moving
   box when its centre's path comes within its radius.

   Two robots turning by different angles are checked by bisection on the exact signed distance
   of the uninflated boxes: over a fraction interval of half-width h every body point stays within
   h * L of where it is at the middle (L = |length| * (1 + |curvature| * rho) bounds the speed of a
   body point at most rho from the rear axle), so a gap above h * (L_a + L_b) at the middle proves
   the whole interval clear, an overlap at the middle is a contact, and only intervals in between
   are split, down to a resolution below which a gap counts as touching. A coarse bisection on
   inflated boxes screens every exact test: most obstacles are cleared by a box test or two. */

namespace ompl_pushr::detail
{
    /** \brief A rigid motion of the plane during one step: a turn by \e turn radians about
        (centerX, centerY), or a translation by (dx, dy) when \e turn is 0 (zero: standing still). */
    struct RigidStep
    {
        double turn{0.0};
        double centerX{0.0}, centerY{0.0};
        double dx{0.0}, dy{0.0};

        bool still() const { return turn == 0.0 && dx == 0.0 && dy == 0.0; }
    };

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

        /** \brief The motion as a rigid motion of the plane. */
        RigidStep rigidStep() const
        {
            RigidStep step;
            if (length == 0.0)
                return step;
            if (curvature == 0.0)
            {
                step.dx = length * startCos;
                step.dy = length * startSin;
                return step;
            }
            step.turn = curvature * length;
            step.centerX = startX - startSin / curvature;
            step.centerY = startY + startCos / curvature;
            return step;
        }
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

    /** \brief The verdict of a bisection probe on one interval. */
    enum class Probe
    {
        Clear,    ///< proven clear over the whole interval
        Contact,  ///< a contact at the interval's middle
        Split     ///< undecided: examine both halves
    };

    /** \brief Bisection over [0, 1]: \e probe(mid, half) judges an interval. An undecided interval is
        split until its summed displacement \e half * \e lipschitzSum falls to \e resolution, where it
        counts as a contact. Earlier halves are examined first, so a contact found is the earliest one
        the bisection reaches; returns whether one was found (and its fraction). */
    template <typename ProbeAt>
    bool bisectSweep(double lipschitzSum, double resolution, ProbeAt &&probe, double *contactFraction)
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
            const Probe verdict = probe(mid, half);
            if (verdict == Probe::Clear)
                continue;
            if (verdict == Probe::Contact || half * lipschitzSum <= resolution || half < 1e-12 || top > 90)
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

    /** \brief A conservative screen: false proves the sweep clear of \e overlapsInflated's shape,
        which tests the footprint grown by \e extra at a fraction. Stops at a coarse resolution. */
    template <typename OverlapsInflated>
    bool mayTouch(const SweptFootprint &a, OverlapsInflated &&overlapsInflated)
    {
        const double coarse = 0.25 * std::min(a.footprint.length(), 2.0 * a.footprint.halfWidth);
        return bisectSweep(
            a.lipschitz, coarse,
            [&](double mid, double half)
            { return overlapsInflated(frameAt(a, mid, half * a.lipschitz)) ? Probe::Split : Probe::Clear; },
            nullptr);
    }

    /** \brief The path of world point (x, y), carried by \e carried, seen from a body carried by
        \e observer, in the local frame of \e frame (the observer's box at the start). False when the
        relative motion is neither a fixed rotation nor a curvilinear translation. */
    inline bool relativePath(const BoxFrame &frame, const RigidStep &observer, const RigidStep &carried, double x,
                             double y, PointPath &path)
    {
        const auto local = [&frame](double px, double py, double &lx, double &ly)
        {
            const double dx = px - frame.centerX, dy = py - frame.centerY;
            lx = frame.axisX * dx + frame.axisY * dy;
            ly = -frame.axisY * dx + frame.axisX * dy;
        };
        double lx, ly, cx, cy;
        local(x, y, lx, ly);
        if (observer.turn == carried.turn && observer.turn == 0.0)
        {
            const double dx = carried.dx - observer.dx, dy = carried.dy - observer.dy;
            path =
                PointPath::segment(lx, ly, frame.axisX * dx + frame.axisY * dy, -frame.axisY * dx + frame.axisX * dy);
            return true;
        }
        if (observer.turn == carried.turn)
        {
            // Equal turns about different centres: every point circles a shifted copy of the observer's
            // centre, q(t) = c_o + R(-turn t) (c_c - c_o) + (p - c_c).
            local(observer.centerX + x - carried.centerX, observer.centerY + y - carried.centerY, cx, cy);
            path = PointPath::arc(lx, ly, cx, cy, -observer.turn);
            return true;
        }
        if (observer.still())
        {
            local(carried.centerX, carried.centerY, cx, cy);
            path = PointPath::arc(lx, ly, cx, cy, carried.turn);
            return true;
        }
        if (carried.still())
        {
            local(observer.centerX, observer.centerY, cx, cy);
            path = PointPath::arc(lx, ly, cx, cy, -observer.turn);
            return true;
        }
        return false;
    }

    /** \brief The four corners of a box. */
    inline void boxCorners(const BoxFrame &box, double (&corners)[4][2])
    {
        const double alongX = box.halfLength * box.axisX, alongY = box.halfLength * box.axisY;
        const double acrossX = -box.halfWidth * box.axisY, acrossY = box.halfWidth * box.axisX;
        int k = 0;
        for (const double along : {-1.0, 1.0})
            for (const double across : {-1.0, 1.0})
            {
                corners[k][0] = box.centerX + along * alongX + across * acrossX;
                corners[k][1] = box.centerY + along * alongY + across * acrossY;
                ++k;
            }
    }

    /** \brief Exact: whether some corner of \e moving (at the start) meets \e frame's box on its path
        relative to it. False also when the relative motion is not closed-form (see relativePath). */
    inline bool cornerMeetsBox(const BoxFrame &moving, const RigidStep &movingStep, const BoxFrame &frame,
                               const RigidStep &frameStep, bool &closedForm)
    {
        double corners[4][2];
        boxCorners(moving, corners);
        PointPath path;
        for (const auto &corner : corners)
        {
            closedForm = relativePath(frame, frameStep, movingStep, corner[0], corner[1], path);
            if (!closedForm)
                return false;
            if (pathNearAxisBox(path, frame.halfLength, frame.halfWidth, 0.0))
                return true;
        }
        return false;
    }

    /** \brief Exact overlap of two boxes moving rigidly during the step, when their relative motion is
        closed-form (\e closedForm says whether it was). */
    inline bool exactBoxesOverlap(const BoxFrame &a, const RigidStep &stepA, const BoxFrame &b, const RigidStep &stepB,
                                  bool &closedForm)
    {
        closedForm = true;
        if (!boundingCirclesDisjoint(a, b) && overlaps(a, b))
            return true;
        return cornerMeetsBox(b, stepB, a, stepA, closedForm) ||
               (closedForm && cornerMeetsBox(a, stepA, b, stepB, closedForm));
    }

    /** \brief Whether a sweep touches a fixed box during the step (exact). */
    inline bool sweptOverlap(const SweptFootprint &a, const BoxFrame &box)
    {
        const double dx = a.startX - box.centerX;
        const double dy = a.startY - box.centerY;
        const double reach = a.reach + box.boundingRadius;
        if (dx * dx + dy * dy > reach * reach)
            return false;
        if (!mayTouch(
                a, [&](const BoxFrame &grown) { return !boundingCirclesDisjoint(grown, box) && overlaps(grown, box); }))
            return false;
        bool closedForm = true;
        return exactBoxesOverlap(frameAt(a, 0.0, 0.0), a.rigidStep(), box, RigidStep{}, closedForm);
    }

    /** \brief Whether a sweep touches a fixed disc during the step (exact). */
    inline bool sweptOverlap(const SweptFootprint &a, const Circle &circle)
    {
        const double dx = a.startX - circle.centerX;
        const double dy = a.startY - circle.centerY;
        const double reach = a.reach + circle.radius;
        if (dx * dx + dy * dy > reach * reach)
            return false;
        if (!mayTouch(a, [&](const BoxFrame &grown) { return overlaps(grown, circle); }))
            return false;
        // The disc's centre seen from the car.
        const BoxFrame start = frameAt(a, 0.0, 0.0);
        PointPath path;
        relativePath(start, a.rigidStep(), RigidStep{}, circle.centerX, circle.centerY, path);
        return pathNearAxisBox(path, start.halfLength, start.halfWidth, circle.radius);
    }

    /** \brief Rounding margin added to a contact's gap: the box tests of different call sites may round
        a touch differently by an ulp or so. */
    constexpr double kContactRoundingMargin = 1e-9;

    /** \brief Where two lock-step sweeps touch: a fraction at which the boxes, grown by \e gap on every
        side, overlap (\e gap is the rounding margin at a true overlap, at most the resolution plus it
        otherwise). */
    struct SweptContact
    {
        double fraction{0.0};
        double gap{0.0};
    };

    /** \brief Bisection on the exact signed distance of the two boxes (see the file comment). */
    inline bool bisectPair(const SweptFootprint &a, const SweptFootprint &b, double resolution, SweptContact *contact)
    {
        // The ends first: bisection never probes them, and where the bound is tight (a translation)
        // it cannot tell a touch at an end from a gap.
        for (const double end : {0.0, 1.0})
            if (signedDistance(frameAt(a, end, 0.0), frameAt(b, end, 0.0)) <= 0.0)
            {
                if (contact != nullptr)
                    *contact = {end, kContactRoundingMargin};
                return true;
            }
        double gap = 0.0;
        double fraction = 0.0;
        const double lipschitzSum = a.lipschitz + b.lipschitz;
        const bool hit = bisectSweep(
            lipschitzSum, resolution,
            [&](double mid, double half)
            {
                const double slack = half * lipschitzSum;
                const BoxFrame boxA = frameAt(a, mid, 0.0);
                const BoxFrame boxB = frameAt(b, mid, 0.0);
                const double dx = boxB.centerX - boxA.centerX, dy = boxB.centerY - boxA.centerY;
                const double reach = boxA.boundingRadius + boxB.boundingRadius + slack;
                if (dx * dx + dy * dy > reach * reach)
                    return Probe::Clear;
                gap = signedDistance(boxA, boxB);
                // Clear only beyond rounding: the bound is exact for translations.
                return gap <= 0.0 ? Probe::Contact : (gap > slack * (1.0 + 1e-9) + 1e-12 ? Probe::Clear : Probe::Split);
            },
            &fraction);
        if (hit && contact != nullptr)
            *contact = {fraction, std::max(gap, 0.0) + kContactRoundingMargin};
        return hit;
    }

    /** \brief Whether two footprints moving in lock-step overlap during the step. Exact when their
        relative motion is closed-form, else two footprints closer than \e resolution count as
        touching. */
    inline bool sweptOverlap(const SweptFootprint &a, const SweptFootprint &b, double resolution)
    {
        if (reachDisjoint(a, b))
            return false;
        const BoxFrame startA = frameAt(a, 0.0, 0.0);
        const BoxFrame startB = frameAt(b, 0.0, 0.0);
        if (a.isStatic() && b.isStatic())
            return !boundingCirclesDisjoint(startA, startB) && overlaps(startA, startB);
        bool closedForm = true;
        const bool hit = exactBoxesOverlap(startA, a.rigidStep(), startB, b.rigidStep(), closedForm);
        if (closedForm)
            return hit;
        return bisectPair(a, b, resolution, nullptr);
    }

    /** \brief A contact of two lock-step sweeps for which sweptOverlap() is true: the boxes at the
        returned fraction, grown by its gap, overlap. */
    inline SweptContact sweptContact(const SweptFootprint &a, const SweptFootprint &b, double resolution)
    {
        SweptContact contact;
        if (!bisectPair(a, b, resolution, &contact))
            contact = {0.0, kContactRoundingMargin};  // not touching: callers ask only after sweptOverlap()
        return contact;
    }

    /** \brief The path of a point of the footprint, given where it is at the start, in world
        coordinates. */
    inline PointPath bodyPointPath(const SweptFootprint &a, double x, double y)
    {
        PointPath path;
        relativePath(BoxFrame{}, RigidStep{}, a.rigidStep(), x, y, path);
        return path;
    }

    /** \brief Whether the path's extent leaves the bounds grown by \e margin (boundary inside). */
    inline bool pathLeavesBounds(const PointPath &path, const WorkspaceBounds &bounds, double margin)
    {
        double low, high;
        pathExtent(path, 0, low, high);
        if (low < bounds.minX - margin || high > bounds.maxX + margin)
            return true;
        pathExtent(path, 1, low, high);
        return low < bounds.minY - margin || high > bounds.maxY + margin;
    }

    /** \brief Whether the sweep violates the environment's bounds policy during the step (exact: the
        extreme points of the axle's or the corners' paths). */
    inline bool sweptLeavesBounds(const SweptFootprint &a, const Environment &environment)
    {
        const WorkspaceBounds &bounds = environment.bounds;
        if (environment.boundsPolicy == BoundsPolicy::ReferencePointOnly)
        {
            // The axle stays within |length| of its start.
            const double travel = std::abs(a.length);
            if (a.startX - travel >= bounds.minX && a.startX + travel <= bounds.maxX &&
                a.startY - travel >= bounds.minY && a.startY + travel <= bounds.maxY)
                return false;
            return pathLeavesBounds(bodyPointPath(a, a.startX, a.startY), bounds, 0.0);
        }
        const double margin = environment.boundsMargin;
        if (a.startX - a.reach >= bounds.minX - margin && a.startX + a.reach <= bounds.maxX + margin &&
            a.startY - a.reach >= bounds.minY - margin && a.startY + a.reach <= bounds.maxY + margin)
            return false;
        double corners[4][2];
        boxCorners(frameAt(a, 0.0, 0.0), corners);
        for (const auto &corner : corners)
            if (pathLeavesBounds(bodyPointPath(a, corner[0], corner[1]), bounds, margin))
                return true;
        return false;
    }
}  // namespace ompl_pushr::detail

#endif
