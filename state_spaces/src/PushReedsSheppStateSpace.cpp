#include "ompl_pushr/state_spaces/PushReedsSheppStateSpace.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

#include <ompl/util/Exception.h>

#include "ompl_pushr/state_spaces/DubinsCurve.h"

namespace ob = ompl::base;

namespace ompl_pushr
{
    namespace
    {
        using RSSpace = ob::ReedsSheppStateSpace;

        RSSpace::ReedsSheppPathSegmentType toReedsSheppLetter(CurveSegment::Kind letter)
        {
            switch (letter)
            {
                case CurveSegment::Kind::Left:
                    return RSSpace::RS_LEFT;
                case CurveSegment::Kind::Straight:
                    return RSSpace::RS_STRAIGHT;
                case CurveSegment::Kind::Right:
                    return RSSpace::RS_RIGHT;
            }
            return RSSpace::RS_NOP;
        }

        /** The row of OMPL's Reeds-Shepp word table that spells the same three letters as a Dubins word (all
            six Dubins words are there: LSL, RSR, RSL, LSR, RLR, LRL), so that OMPL's caching interpolate()
            of its ReedsSheppMotionValidator carries a Dubins curve too. */
        const RSSpace::ReedsSheppPathSegmentType *reedsSheppWordFor(DubinsWord word)
        {
            static const auto table = []
            {
                std::array<const RSSpace::ReedsSheppPathSegmentType *, 6> words{};
                for (std::size_t w = 0; w < words.size(); ++w)
                {
                    const auto letters = lettersOf(static_cast<DubinsWord>(w));
                    for (const auto &row : RSSpace::reedsSheppPathType)
                    {
                        bool same = row[3] == RSSpace::RS_NOP && row[4] == RSSpace::RS_NOP;
                        for (int i = 0; same && i < 3; ++i)
                            same = row[i] == toReedsSheppLetter(letters[i]);
                        if (same)
                            words[w] = row;
                    }
                    if (words[w] == nullptr)
                        throw ompl::Exception("PushReedsSheppStateSpace", "no Reeds-Shepp word matches a Dubins word");
                }
                return words;
            }();
            return table[static_cast<std::size_t>(word)];
        }

        CurveSegment::Kind kindOf(RSSpace::ReedsSheppPathSegmentType letter)
        {
            switch (letter)
            {
                case RSSpace::RS_LEFT:
                    return CurveSegment::Kind::Left;
                case RSSpace::RS_RIGHT:
                    return CurveSegment::Kind::Right;
                default:
                    return CurveSegment::Kind::Straight;
            }
        }

        void checkSteeringLimit(double limit, const char *name)
        {
            if (!(limit > 0.0 && limit < 0.5 * M_PI))
                throw ompl::Exception("PushReedsSheppStateSpace",
                                      std::string(name) + " must lie in (0, pi/2) rad, got " + std::to_string(limit));
        }
    }  // namespace

    PushReedsSheppStateSpace::PushReedsSheppStateSpace() : PushReedsSheppStateSpace(Parameters{}) {}

    PushReedsSheppStateSpace::PushReedsSheppStateSpace(const Parameters &parameters, Mode mode)
        : parameters_(parameters), mode_(mode)
    {
        if (!(parameters.wheelbase > 0.0) || !std::isfinite(parameters.wheelbase))
            throw ompl::Exception("PushReedsSheppStateSpace",
                                  "wheelbase must be positive, got " + std::to_string(parameters.wheelbase));
        checkSteeringLimit(parameters.freeSteeringLimit, "freeSteeringLimit");
        checkSteeringLimit(parameters.pushSteeringLimit, "pushSteeringLimit");
        turningRadius_[indexOf(Mode::Free)] = turningRadius(parameters.wheelbase, parameters.freeSteeringLimit);
        turningRadius_[indexOf(Mode::Pushing)] = turningRadius(parameters.wheelbase, parameters.pushSteeringLimit);
        setName("PushReedsShepp" + getName());
        setMode(mode);
    }

    void PushReedsSheppStateSpace::setMode(Mode mode)
    {
        mode_ = mode;
        rho_ = turningRadius_[indexOf(mode)];
        // After setup() the extent-derived resolution must follow the new radius.
        if (longestValidSegment_ > 0.0)
        {
            maxExtent_ = getMaximumExtent();
            longestValidSegment_ = maxExtent_ * longestValidSegmentFraction_;
        }
    }

    double PushReedsSheppStateSpace::getTurningRadius(Mode mode) const
    {
        return turningRadius_[indexOf(mode)];
    }

    bool PushReedsSheppStateSpace::isReverseAllowed(Mode mode) const
    {
        return mode == Mode::Free ? parameters_.freeReverseAllowed : parameters_.pushReverseAllowed;
    }

    RSSpace::ReedsSheppPath PushReedsSheppStateSpace::steeringPath(const ob::State *s1, const ob::State *s2) const
    {
        if (isReverseAllowed())
            return reedsShepp(s1, s2);
        const DubinsCurve curve = shortestDubinsCurve(poseOf(s1), poseOf(s2), rho_);
        return ReedsSheppPath(reedsSheppWordFor(curve.word), curve.lengths[0], curve.lengths[1], curve.lengths[2]);
    }

    std::vector<CurveSegment> PushReedsSheppStateSpace::curveSegments(const ob::State *s1, const ob::State *s2) const
    {
        const ReedsSheppPath path = steeringPath(s1, s2);
        std::vector<CurveSegment> segments;
        for (int i = 0; i < 5 && path.type_[i] != RS_NOP; ++i)
            if (path.length_[i] != 0.0)
                segments.push_back({kindOf(path.type_[i]), path.length_[i] * rho_});
        return segments;
    }

    void PushReedsSheppStateSpace::stateAlongCurve(const ob::State *from, const std::vector<CurveSegment> &segments,
                                                   double arcLength, ob::State *out) const
    {
        Pose2 pose = poseOf(from);
        double remaining = std::max(arcLength, 0.0);
        for (const CurveSegment &segment : segments)
        {
            if (remaining <= 0.0)
                break;
            const double step = std::min(remaining, std::fabs(segment.length));
            pose = advanceAlongArc(pose, curvatureOf(segment.kind, rho_), std::copysign(step, segment.length));
            remaining -= step;
        }
        setPose(out, pose);
    }

    Pose2 PushReedsSheppStateSpace::poseAlongPath(const Pose2 &from, const ReedsSheppPath &path, double arcLength) const
    {
        Pose2 pose = from;
        double remaining = std::max(arcLength, 0.0);
        // Zero-length pieces are common (OMPL's words keep them), so skip them rather than stop.
        for (int i = 0; i < 5 && path.type_[i] != RS_NOP && remaining > 0.0; ++i)
        {
            const double step = std::min(remaining, std::fabs(path.length_[i]) * rho_);
            pose =
                advanceAlongArc(pose, curvatureOf(kindOf(path.type_[i]), rho_), std::copysign(step, path.length_[i]));
            remaining -= step;
        }
        return pose;
    }

    double PushReedsSheppStateSpace::distance(const ob::State *state1, const ob::State *state2) const
    {
        if (isReverseAllowed())
            return rho_ * reedsShepp(state1, state2).length();
        return rho_ * shortestDubinsCurve(poseOf(state1), poseOf(state2), rho_).length();
    }

    void PushReedsSheppStateSpace::interpolate(const ob::State *from, const ob::State *to, double t,
                                               ob::State *state) const
    {
        bool firstTime = true;
        ReedsSheppPath path;
        interpolate(from, to, t, firstTime, path, state);
    }

    void PushReedsSheppStateSpace::interpolate(const ob::State *from, const ob::State *to, double t, bool &firstTime,
                                               ReedsSheppPath &path, ob::State *state) const
    {
        // The end points are copied rather than walked to, so that a planner's new state is exactly the
        // sample it aimed at (a walked end point carries ~1e-15 of rounding, and the steering distance
        // back to the sample is not small in Dubins curves: a hair behind means a full loop).
        if (t >= 1.0)
        {
            if (state != to)
                copyState(state, to);
            return;
        }
        if (t <= 0.0)
        {
            if (state != from)
                copyState(state, from);
            return;
        }
        if (firstTime)
        {
            path = steeringPath(from, to);
            firstTime = false;
        }
        interpolate(from, path, t, state);
    }

    void PushReedsSheppStateSpace::interpolate(const ob::State *from, const ReedsSheppPath &path, double t,
                                               ob::State *state) const
    {
        setPose(state, poseAlongPath(poseOf(from), path, t * rho_ * path.length()));
    }

    unsigned int PushReedsSheppStateSpace::validSegmentCount(const ob::State *state1, const ob::State *state2) const
    {
        // OMPL 1.5.2 inherits the SE(2) count (max of the R^2 and SO(2) counts), which is far too low for a
        // parallel-parking curve between nearby poses; count along the curve instead (OMPL PR #820).
        const double pieces = std::ceil(distance(state1, state2) / longestValidSegment_);
        return longestValidSegmentCountFactor_ * std::max(1u, static_cast<unsigned int>(pieces));
    }

    double PushReedsSheppStateSpace::getMaximumExtent() const
    {
        const ob::RealVectorBounds &bounds = getBounds();
        double diagonalSquared = 0.0;
        for (std::size_t i = 0; i < bounds.low.size(); ++i)
            diagonalSquared += (bounds.high[i] - bounds.low[i]) * (bounds.high[i] - bounds.low[i]);
        // With C1, C2 the left circles of the two poses, |c1 - c2| <= d + 2 rho. With reverse, reach the
        // common tangent on C1 the short way round (<= pi), drive the tangent in either gear and go the
        // short way round C2 (<= pi). Forward-only, LSL and RSR turn by (dyaw mod 2pi) (+2pi) and
        // (-dyaw mod 2pi) (+2pi) in total, and the smaller of the two is at most 3 pi.
        const double turning = isReverseAllowed() ? 2.0 + 2.0 * M_PI : 2.0 + 3.0 * M_PI;
        return std::sqrt(diagonalSquared) + turning * rho_;
    }

    void PushReedsSheppStateSpace::sanityChecks() const
    {
        const double zero = std::numeric_limits<double>::epsilon();
        // Disabled for every mode: STATESPACE_INTERPOLATION checks that interpolating from the midpoint
        // onwards retraces the original curve, but shortest Reeds-Shepp and Dubins curves have ties
        // (e.g. L+R-L+ and R-L+R- of equal length), and the shortest curve from the midpoint may be the
        // other one; it also measures rounding-sized gaps with distance(), and the steering distance
        // between poses 1e-15 apart is not small (a sideways offset needs a manoeuvre). Our tests check
        // interpolated states against the curve directly instead.
        int flags = ~STATESPACE_INTERPOLATION;
        // Forward-only curves are not reversible: distance is not symmetric (this is also why
        // isMetricSpace() is false, and OMPL then avoids GNAT).
        if (!isReverseAllowed())
            flags &= ~STATESPACE_DISTANCE_SYMMETRIC;
        StateSpace::sanityChecks(zero, getDistanceAccuracy(), flags);
    }

    void PushReedsSheppStateSpace::printSettings(std::ostream &out) const
    {
        out << "PushReedsShepp state space '" << getName() << "': wheelbase " << parameters_.wheelbase
            << " m; free: radius " << getTurningRadius(Mode::Free) << " m, "
            << (parameters_.freeReverseAllowed ? "Reeds-Shepp" : "Dubins (forward only)") << "; pushing: radius "
            << getTurningRadius(Mode::Pushing) << " m, "
            << (parameters_.pushReverseAllowed ? "Reeds-Shepp" : "Dubins (forward only)") << "; current mode "
            << (mode_ == Mode::Free ? "free" : "pushing") << std::endl;
    }

    Pose2 PushReedsSheppStateSpace::poseOf(const ob::State *state)
    {
        const auto *se2 = state->as<StateType>();
        return {se2->getX(), se2->getY(), se2->getYaw()};
    }

    void PushReedsSheppStateSpace::setPose(ob::State *state, const Pose2 &pose)
    {
        auto *se2 = state->as<StateType>();
        se2->setXY(pose.x, pose.y);
        se2->setYaw(normalizeAngle(pose.yaw));
    }
}  // namespace ompl_pushr
