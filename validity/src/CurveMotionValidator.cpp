#include "ompl_pushr/validity/CurveMotionValidator.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/base/spaces/ReedsSheppStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/util/Exception.h>

#include "ompl_pushr/state_spaces/Pose2.h"
#include "ompl_pushr/state_spaces/PushReedsSheppStateSpace.h"

namespace ompl_pushr
{
    namespace ob = ompl::base;

    namespace
    {
        /** Steps of at most maxGap over \e length; a ratio within 1e-9 of an integer counts as that integer
            (a 2 m straight takes 40 steps of 0.05 m, not 41; the excess is below 1e-10 m). */
        unsigned int piecesFor(double length, double maxGap)
        {
            return std::max(1u, static_cast<unsigned int>(std::ceil(length / maxGap - 1e-9)));
        }
    }  // namespace

    /** The checked states of one motion: N states at increasing arc lengths, the last one being s2. Arc
        pieces are split finer than straights, by the corner-swing factor 1 + r / rho. */
    class CurveMotionValidator::Curve
    {
    public:
        Curve(const CurveMotionValidator &validator, const ob::State *s1, const ob::State *s2)
            : validator_(validator), space_(validator.si_->getStateSpace().get()), s1_(s1), s2_(s2)
        {
            const double maxGap = validator.maxGap_;
            const double radius = validator.footprintRadius_;
            switch (validator.family_)
            {
                case CurveFamily::PushCurve:
                {
                    const auto *space = static_cast<const PushReedsSheppStateSpace *>(space_);
                    segments_ = space->curveSegments(s1, s2);
                    const double swing = 1.0 + radius / space->getTurningRadius();
                    // Each piece starts from its own first state, so a sample costs one arc step instead of a
                    // walk along every earlier segment.
                    single_.resize(1);
                    const ob::State *start = s1;
                    for (const CurveSegment &segment : segments_)
                    {
                        const double length = std::abs(segment.length);
                        const double effective = segment.kind == CurveSegment::Kind::Straight ? length : length * swing;
                        if (!addPiece(length, piecesFor(effective, maxGap)))
                            continue;
                        Piece &piece = pieces_.back();
                        piece.segment = segment;
                        piece.startState = space->allocState();
                        space->copyState(piece.startState, start);
                        if (start != s1)
                        {
                            // `start` is the previous piece's start: step it to that piece's end.
                            const Piece &previous = pieces_[pieces_.size() - 2];
                            single_[0] = previous.segment;
                            space->stateAlongCurve(previous.startState, single_, previous.length, piece.startState);
                        }
                        start = piece.startState;
                    }
                    break;
                }
                case CurveFamily::ReedsShepp:
                {
                    const auto *space = static_cast<const ob::ReedsSheppStateSpace *>(space_);
                    reedsSheppPath_ = space->reedsShepp(s1, s2);
                    bool hasArc = false;
                    for (int i = 0; i < 5; ++i)
                        hasArc |= reedsSheppPath_.type_[i] != ob::ReedsSheppStateSpace::RS_STRAIGHT &&
                                  reedsSheppPath_.type_[i] != ob::ReedsSheppStateSpace::RS_NOP &&
                                  reedsSheppPath_.length_[i] != 0.0;
                    addUniformPiece(validator.stockTurningRadius_ * reedsSheppPath_.length(), hasArc);
                    break;
                }
                case CurveFamily::Dubins:
                {
                    // The caching interpolate() picks the path (including the reversed one of a symmetric
                    // space) exactly as the space's distance() does.
                    const auto *space = static_cast<const ob::DubinsStateSpace *>(space_);
                    ob::State *scratch = space->allocState();
                    bool firstTime = true;
                    space->interpolate(s1, s2, 0.5, firstTime, dubinsPath_, scratch);
                    space->freeState(scratch);
                    bool hasArc = false;
                    for (int i = 0; i < 3; ++i)
                        hasArc |= dubinsPath_.type_[i] != ob::DubinsStateSpace::DUBINS_STRAIGHT &&
                                  dubinsPath_.length_[i] != 0.0;
                    addUniformPiece(validator.stockTurningRadius_ * dubinsPath_.length(), hasArc);
                    break;
                }
                case CurveFamily::Straight:
                {
                    // SE(2) interpolation moves and turns at constant rates: a point at r moves by at most
                    // (|dxy| + r |dyaw|) / N per step.
                    const Pose2 a = poseOf(s1);
                    const Pose2 b = poseOf(s2);
                    const double travel = distanceXY(a, b);
                    const double swing = travel + radius * std::abs(angleDifference(b.yaw, a.yaw));
                    pieces_.push_back({0.0, travel, piecesFor(swing, maxGap)});
                    count_ = pieces_.back().count;
                    totalLength_ = travel;
                    break;
                }
            }
            if (count_ == 0)
            {
                // Identical states (empty curve): only s2 is checked.
                count_ = 1;
                pieces_.push_back({0.0, 0.0, 1});
            }
        }

        ~Curve()
        {
            for (Piece &piece : pieces_)
                if (piece.startState)
                    space_->freeState(piece.startState);
        }

        Curve(const Curve &) = delete;
        Curve &operator=(const Curve &) = delete;

        /** Number of checked states, s2 included. */
        unsigned int count() const { return count_; }

        double totalLength() const { return totalLength_; }

        /** Arc length of checked state k (1-based; k = count() is s2). */
        double arcLength(unsigned int k) const
        {
            double offset;
            const Piece *piece = locate(k, offset);
            return piece ? piece->start + offset : totalLength_;
        }

        /** Fraction of the motion at checked state k (k = 0 is s1): of the curve length, or of the
            interpolation for straight SE(2) motions (which may turn on the spot). */
        double fraction(unsigned int k) const
        {
            if (validator_.family_ == CurveFamily::Straight)
                return static_cast<double>(k) / count_;
            return k == 0 || totalLength_ <= 0.0 ? 0.0 : std::min(1.0, arcLength(k) / totalLength_);
        }

        /** Writes checked state k (1-based) into \e out. */
        void stateAt(unsigned int k, ob::State *out)
        {
            if (k >= count_)
            {
                space_->copyState(out, s2_);
                return;
            }
            const double t = fraction(k);
            switch (validator_.family_)
            {
                case CurveFamily::PushCurve:
                {
                    double offset;
                    const Piece *piece = locate(k, offset);
                    single_[0] = piece->segment;
                    static_cast<const PushReedsSheppStateSpace *>(space_)->stateAlongCurve(piece->startState, single_,
                                                                                           offset, out);
                    break;
                }
                case CurveFamily::ReedsShepp:
                {
                    bool firstTime = false;
                    static_cast<const ob::ReedsSheppStateSpace *>(space_)->interpolate(s1_, s2_, t, firstTime,
                                                                                       reedsSheppPath_, out);
                    break;
                }
                case CurveFamily::Dubins:
                {
                    bool firstTime = false;
                    static_cast<const ob::DubinsStateSpace *>(space_)->interpolate(s1_, s2_, t, firstTime, dubinsPath_,
                                                                                   out);
                    break;
                }
                case CurveFamily::Straight:
                    space_->interpolate(s1_, s2_, t, out);
                    break;
            }
        }

    private:
        /** A stretch of curve checked at \e count evenly spaced states, its end included. */
        struct Piece
        {
            double start;
            double length;
            unsigned int count;
            /** For PushReedsSheppStateSpace curves: the segment and the state it starts from. */
            CurveSegment segment{CurveSegment::Kind::Straight, 0.0};
            ob::State *startState{nullptr};
        };

        /** The piece holding checked state k and the arc length into it; null past the end. */
        const Piece *locate(unsigned int k, double &offset) const
        {
            for (const Piece &piece : pieces_)
            {
                if (k <= piece.count)
                {
                    offset = piece.length * k / piece.count;
                    return &piece;
                }
                k -= piece.count;
            }
            offset = 0.0;
            return nullptr;
        }

        static Pose2 poseOf(const ob::State *state)
        {
            const auto *se2 = state->as<ob::SE2StateSpace::StateType>();
            return {se2->getX(), se2->getY(), se2->getYaw()};
        }

        bool addPiece(double length, unsigned int count)
        {
            if (length <= 0.0)
                return false;
            pieces_.push_back({totalLength_, length, count});
            totalLength_ += length;
            count_ += count;
            return true;
        }

        /** Stock spaces interpolate by fraction of the whole path, so the densest (arc) spacing applies
            throughout. */
        void addUniformPiece(double length, bool hasArc)
        {
            const double swing = hasArc ? 1.0 + validator_.footprintRadius_ / validator_.stockTurningRadius_ : 1.0;
            addPiece(length, piecesFor(length * swing, validator_.maxGap_));
        }

        const CurveMotionValidator &validator_;
        const ob::StateSpace *space_;
        const ob::State *s1_;
        const ob::State *s2_;
        std::vector<CurveSegment> segments_;
        /** One segment at a time for stateAlongCurve(). */
        std::vector<CurveSegment> single_;
        ob::ReedsSheppStateSpace::ReedsSheppPath reedsSheppPath_;
        ob::DubinsStateSpace::DubinsPath dubinsPath_;
        std::vector<Piece> pieces_;
        double totalLength_{0.0};
        unsigned int count_{0};
    };

    CurveMotionValidator::CurveMotionValidator(ob::SpaceInformation *si, double maxGap, double footprintRadius)
        : ob::MotionValidator(si), maxGap_(maxGap), footprintRadius_(footprintRadius)
    {
        setMaxGap(maxGap);
        setFootprintRadius(footprintRadius);
        detectCurveFamily();
    }

    CurveMotionValidator::CurveMotionValidator(const ob::SpaceInformationPtr &si, double maxGap, double footprintRadius)
        : CurveMotionValidator(si.get(), maxGap, footprintRadius)
    {
    }

    void CurveMotionValidator::setMaxGap(double maxGap)
    {
        if (!(maxGap > 0.0) || !std::isfinite(maxGap))
            throw ompl::Exception("CurveMotionValidator", "the largest gap must be a positive length");
        maxGap_ = maxGap;
    }

    void CurveMotionValidator::setFootprintRadius(double footprintRadius)
    {
        if (!(footprintRadius >= 0.0) || !std::isfinite(footprintRadius))
            throw ompl::Exception("CurveMotionValidator", "the footprint radius must be a non-negative length");
        footprintRadius_ = footprintRadius;
    }

    void CurveMotionValidator::detectCurveFamily()
    {
        const ob::StateSpace *space = si_ ? si_->getStateSpace().get() : nullptr;
        if (!dynamic_cast<const ob::SE2StateSpace *>(space))
            throw ompl::Exception("CurveMotionValidator", "the state space must be an SE(2) state space");
        if (dynamic_cast<const PushReedsSheppStateSpace *>(space))
        {
            family_ = CurveFamily::PushCurve;
            return;
        }
        family_ = dynamic_cast<const ob::ReedsSheppStateSpace *>(space) ? CurveFamily::ReedsShepp
                  : dynamic_cast<const ob::DubinsStateSpace *>(space)   ? CurveFamily::Dubins
                                                                        : CurveFamily::Straight;
        if (family_ == CurveFamily::Straight)
            return;
        // The stock spaces keep their radius protected; a 1 m straight ahead is the shortest curve of both,
        // and its length in units of the radius is 1 / rho.
        ob::State *origin = space->allocState();
        ob::State *ahead = space->allocState();
        origin->as<ob::SE2StateSpace::StateType>()->setXY(0.0, 0.0);
        origin->as<ob::SE2StateSpace::StateType>()->setYaw(0.0);
        ahead->as<ob::SE2StateSpace::StateType>()->setXY(1.0, 0.0);
        ahead->as<ob::SE2StateSpace::StateType>()->setYaw(0.0);
        const double normalisedLength =
            family_ == CurveFamily::ReedsShepp
                ? static_cast<const ob::ReedsSheppStateSpace *>(space)->reedsShepp(origin, ahead).length()
                : static_cast<const ob::DubinsStateSpace *>(space)->dubins(origin, ahead).length();
        space->freeState(origin);
        space->freeState(ahead);
        stockTurningRadius_ = 1.0 / normalisedLength;
    }

    unsigned int CurveMotionValidator::checkedStateCount(const ob::State *s1, const ob::State *s2) const
    {
        return Curve(*this, s1, s2).count();
    }

    bool CurveMotionValidator::checkMotion(const ob::State *s1, const ob::State *s2) const
    {
        if (!si_->isValid(s2))
        {
            ++invalid_;
            return false;
        }
        Curve curve(*this, s1, s2);
        const unsigned int last = curve.count();  // = s2, checked above
        bool valid = true;
        if (last > 1)
        {
            ob::State *state = si_->allocState();
            // Coarse to fine: every index below `last` once, by its lowest set bit from the highest down,
            // so a blocked curve is usually rejected after a few checks.
            unsigned int step = 1;
            while (step * 2 < last)
                step *= 2;
            for (; step >= 1 && valid; step /= 2)
                for (unsigned int k = step; k < last && valid; k += 2 * step)
                {
                    curve.stateAt(k, state);
                    valid = si_->isValid(state);
                }
            si_->freeState(state);
        }
        if (valid)
            ++valid_;
        else
            ++invalid_;
        return valid;
    }

    bool CurveMotionValidator::checkMotion(const ob::State *s1, const ob::State *s2,
                                           std::pair<ob::State *, double> &lastValid) const
    {
        Curve curve(*this, s1, s2);
        const unsigned int last = curve.count();
        ob::State *state = si_->allocState();
        ob::State *previous = si_->allocState();
        si_->copyState(previous, s1);
        unsigned int firstInvalid = 0;
        for (unsigned int k = 1; k <= last; ++k)
        {
            curve.stateAt(k, state);
            if (!si_->isValid(state))
            {
                firstInvalid = k;
                break;
            }
            std::swap(state, previous);
        }
        if (firstInvalid != 0)
        {
            if (lastValid.first)
                si_->copyState(lastValid.first, previous);
            lastValid.second = curve.fraction(firstInvalid - 1);
            ++invalid_;
        }
        else
            ++valid_;
        si_->freeState(state);
        si_->freeState(previous);
        return firstInvalid == 0;
    }
}  // namespace ompl_pushr
