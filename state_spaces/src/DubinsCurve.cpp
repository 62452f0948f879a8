#include "ompl_pushr/state_spaces/DubinsCurve.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ompl_pushr/state_spaces/CarKinematics.h"

namespace ompl_pushr
{
    namespace
    {
        using Kind = CurveSegment::Kind;

        constexpr double kTwoPi = 2.0 * M_PI;
        /** Arc angles this close below 2 pi are rounding of a zero turn (they would add a full loop). */
        constexpr double kAngleSnap = 1e-10;
        /** Tangent circles: squared centre distances this far on the wrong side still count as touching. */
        constexpr double kTangentSlack = 1e-12;
        /** OMPL's threshold for "the same pose" (radii and radians). */
        constexpr double kSamePose = 1e-6;
        /** How far (radii per radius of length, and radians) a word may end from the goal. */
        constexpr double kEndTolerance = 1e-8;

        /** A left turn of \e angle radians, as an arc angle in [0, 2 pi). */
        double turnAngle(double angle)
        {
            const double wrapped = angle - kTwoPi * std::floor(angle / kTwoPi);
            return wrapped >= kTwoPi - kAngleSnap ? 0.0 : wrapped;
        }

        struct Point
        {
            double x, y;
        };

        Point minus(const Point &a, const Point &b)
        {
            return {a.x - b.x, a.y - b.y};
        }

        double angleOf(const Point &v)
        {
            return std::atan2(v.y, v.x);
        }

        /** The two poses in units of the radius, the start at the origin, with their turning circles' centres. */
        struct Geometry
        {
            double yaw1, yaw2;
            Point goal;
            Point left1, right1, left2, right2;

            Geometry(const Pose2 &from, const Pose2 &to, double radius) : yaw1(from.yaw), yaw2(to.yaw)
            {
                goal = {(to.x - from.x) / radius, (to.y - from.y) / radius};
                const double s1 = std::sin(yaw1), c1 = std::cos(yaw1), s2 = std::sin(yaw2), c2 = std::cos(yaw2);
                left1 = {-s1, c1};
                right1 = {s1, -c1};
                left2 = {goal.x - s2, goal.y + c2};
                right2 = {goal.x + s2, goal.y - c2};
            }
        };

        /** At most one curve per CSC word and two per CCC word (both middle circles). */
        struct Candidates
        {
            std::array<DubinsCurve, 8> curves;
            std::size_t count{0};

            void add(DubinsWord word, double t, double p, double q) { curves[count++] = {word, {{t, p, q}}}; }
        };

        /** Outer tangents of two circles turning the same way: LSL and RSR always exist. */
        void addOuterTangents(const Geometry &g, Candidates &out)
        {
            const Point leftV = minus(g.left2, g.left1);
            const double leftP = std::hypot(leftV.x, leftV.y);
            // Concentric circles: one arc, whatever the (undefined) tangent direction.
            const double leftPsi = leftP > 0.0 ? angleOf(leftV) : g.yaw1;
            out.add(DubinsWord::LSL, turnAngle(leftPsi - g.yaw1), leftP, turnAngle(g.yaw2 - leftPsi));

            const Point rightV = minus(g.right2, g.right1);
            const double rightP = std::hypot(rightV.x, rightV.y);
            const double rightPsi = rightP > 0.0 ? angleOf(rightV) : g.yaw1;
            out.add(DubinsWord::RSR, turnAngle(g.yaw1 - rightPsi), rightP, turnAngle(rightPsi - g.yaw2));
        }

        /** Inner tangents (RSL, LSR): they exist when the circles' centres are at least two radii apart. */
        void addInnerTangents(const Geometry &g, Candidates &out)
        {
            // RSL: c2 - c1 = p u + 2 n, so the straight's heading is the centre line's angle minus atan(2 / p).
            const Point rsl = minus(g.left2, g.right1);
            const double rslSquared = rsl.x * rsl.x + rsl.y * rsl.y;
            if (rslSquared >= 4.0 - kTangentSlack)
            {
                const double p = std::sqrt(std::max(rslSquared - 4.0, 0.0));
                const double psi = angleOf(rsl) - std::atan2(2.0, p);
                out.add(DubinsWord::RSL, turnAngle(g.yaw1 - psi), p, turnAngle(g.yaw2 - psi));
            }
            // LSR: c2 - c1 = p u - 2 n.
            const Point lsr = minus(g.right2, g.left1);
            const double lsrSquared = lsr.x * lsr.x + lsr.y * lsr.y;
            if (lsrSquared >= 4.0 - kTangentSlack)
            {
                const double p = std::sqrt(std::max(lsrSquared - 4.0, 0.0));
                const double psi = angleOf(lsr) + std::atan2(2.0, p);
                out.add(DubinsWord::LSR, turnAngle(psi - g.yaw1), p, turnAngle(psi - g.yaw2));
            }
        }

        /** Three arcs (RLR, LRL): a middle circle touching both end circles, whose centres are at most four
            radii apart; both middle circles are candidates. */
        void addThreeArcs(DubinsWord word, const Point &c1, const Point &c2, const Geometry &g, Candidates &out)
        {
            const Point v = minus(c2, c1);
            const double distance = std::hypot(v.x, v.y);
            // Coincident circles: a single arc (LSL / RSR with no straight) is always shorter.
            if (distance > 4.0 + kTangentSlack || distance < kAngleSnap)
                return;
            const double height = std::sqrt(std::max(4.0 - 0.25 * distance * distance, 0.0));
            const Point across{-v.y / distance * height, v.x / distance * height};
            const bool leftFirst = word == DubinsWord::LRL;
            for (const double side : {1.0, -1.0})
            {
                const Point c3{c1.x + 0.5 * v.x + side * across.x, c1.y + 0.5 * v.y + side * across.y};
                // Heading at each contact: perpendicular to the centre line, turning as the first circle does.
                const double quarter = leftFirst ? 0.5 * M_PI : -0.5 * M_PI;
                const double phi1 = angleOf(minus(c3, c1)) + quarter;
                const double phi2 = angleOf(minus(c2, c3)) - quarter;
                if (leftFirst)
                    out.add(word, turnAngle(phi1 - g.yaw1), turnAngle(phi1 - phi2), turnAngle(g.yaw2 - phi2));
                else
                    out.add(word, turnAngle(g.yaw1 - phi1), turnAngle(phi2 - phi1), turnAngle(phi2 - g.yaw2));
            }
        }

        Candidates allCandidates(const Geometry &g)
        {
            Candidates candidates;
            addOuterTangents(g, candidates);
            addInnerTangents(g, candidates);
            addThreeArcs(DubinsWord::RLR, g.right1, g.right2, g, candidates);
            addThreeArcs(DubinsWord::LRL, g.left1, g.left2, g, candidates);
            return candidates;
        }

        /** Whether \e curve, driven from the origin at the start's heading, ends at the goal. */
        bool endsAtGoal(const Geometry &g, const DubinsCurve &curve)
        {
            double x = 0.0, y = 0.0, cosYaw = std::cos(g.yaw1), sinYaw = std::sin(g.yaw1);
            const std::array<Kind, 3> letters = lettersOf(curve.word);
            for (int i = 0; i < 3; ++i)
                advanceFrameAlongArc({curvatureOf(letters[i], 1.0), curve.lengths[i]}, 1.0, x, y, cosYaw, sinYaw);
            const double headingError = std::fabs(std::atan2(sinYaw * std::cos(g.yaw2) - cosYaw * std::sin(g.yaw2),
                                                             cosYaw * std::cos(g.yaw2) + sinYaw * std::sin(g.yaw2)));
            const double positionError = std::hypot(x - g.goal.x, y - g.goal.y);
            return positionError <= kEndTolerance * (1.0 + curve.length()) && headingError <= kEndTolerance;
        }

        bool finite(const Pose2 &pose)
        {
            return std::isfinite(pose.x) && std::isfinite(pose.y) && std::isfinite(pose.yaw);
        }
    }  // namespace

    std::array<CurveSegment::Kind, 3> lettersOf(DubinsWord word)
    {
        switch (word)
        {
            case DubinsWord::LSL:
                return {Kind::Left, Kind::Straight, Kind::Left};
            case DubinsWord::RSR:
                return {Kind::Right, Kind::Straight, Kind::Right};
            case DubinsWord::RSL:
                return {Kind::Right, Kind::Straight, Kind::Left};
            case DubinsWord::LSR:
                return {Kind::Left, Kind::Straight, Kind::Right};
            case DubinsWord::RLR:
                return {Kind::Right, Kind::Left, Kind::Right};
            case DubinsWord::LRL:
                break;
        }
        return {Kind::Left, Kind::Right, Kind::Left};
    }

    std::vector<CurveSegment> DubinsCurve::segments(double radius) const
    {
        std::vector<CurveSegment> pieces;
        const std::array<Kind, 3> letters = lettersOf(word);
        for (int i = 0; i < 3; ++i)
            if (lengths[i] != 0.0)
                pieces.push_back({letters[i], lengths[i] * radius});
        return pieces;
    }

    DubinsCurve shortestDubinsCurve(const Pose2 &from, const Pose2 &to, double radius)
    {
        if (!finite(from) || !finite(to) || !(radius > 0.0) || !std::isfinite(radius))
            return {DubinsWord::LSL, {{std::numeric_limits<double>::infinity(), 0.0, 0.0}}};
        const Geometry g(from, to, radius);
        const double gap = std::hypot(g.goal.x, g.goal.y);
        if (gap < kSamePose && std::fabs(angleDifference(to.yaw, from.yaw)) < kSamePose)
            return {DubinsWord::LSL, {{0.0, gap, 0.0}}};

        Candidates candidates = allCandidates(g);
        // The shortest that ends at the goal (ties go to the earlier word, as in OMPL). The outer tangents
        // are well conditioned, so one of them always passes; if rounding ever defeated every word, the
        // shortest is still returned rather than nothing.
        std::array<bool, 8> rejected{};
        for (std::size_t attempt = 0; attempt < candidates.count; ++attempt)
        {
            std::size_t best = candidates.count;
            for (std::size_t i = 0; i < candidates.count; ++i)
                if (!rejected[i] &&
                    (best == candidates.count || candidates.curves[i].length() < candidates.curves[best].length()))
                    best = i;
            if (endsAtGoal(g, candidates.curves[best]))
                return candidates.curves[best];
            rejected[best] = true;
        }
        std::size_t shortest = 0;
        for (std::size_t i = 1; i < candidates.count; ++i)
            if (candidates.curves[i].length() < candidates.curves[shortest].length())
                shortest = i;
        return candidates.curves[shortest];
    }

    std::vector<DubinsCurve> dubinsCurves(const Pose2 &from, const Pose2 &to, double radius)
    {
        if (!finite(from) || !finite(to) || !(radius > 0.0) || !std::isfinite(radius))
            return {};
        const Candidates candidates = allCandidates(Geometry(from, to, radius));
        std::vector<DubinsCurve> curves;
        for (std::size_t i = 0; i < candidates.count; ++i)
        {
            const DubinsCurve &curve = candidates.curves[i];
            // Keep the shorter of the two three-arc curves of a word.
            if (!curves.empty() && curves.back().word == curve.word)
            {
                if (curve.length() < curves.back().length())
                    curves.back() = curve;
                continue;
            }
            curves.push_back(curve);
        }
        return curves;
    }

    Pose2 endOfDubinsCurve(const Pose2 &from, const DubinsCurve &curve, double radius)
    {
        Pose2 pose = from;
        for (const CurveSegment &segment : curve.segments(radius))
            pose = advanceAlongArc(pose, curvatureOf(segment.kind, radius), segment.length);
        return pose;
    }
}  // namespace ompl_pushr
