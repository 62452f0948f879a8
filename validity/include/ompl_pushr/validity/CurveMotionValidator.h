#ifndef OMPL_PUSHR_VALIDITY_CURVE_MOTION_VALIDATOR_H
#define OMPL_PUSHR_VALIDITY_CURVE_MOTION_VALIDATOR_H

#include <utility>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/SpaceInformation.h>

namespace ompl_pushr
{
    OMPL_CLASS_FORWARD(CurveMotionValidator);

    /** \brief Checks a motion at states along the space's true steering curve, spaced so that no point of
        the footprint moves more than \e maxGap metres between two checked states.

        A footprint point at distance r from the rear axle travels at most (1 + r / rho) times the axle's
        arc length on an arc of radius rho, so arcs are sampled more densely than straights; r is the
        footprint's circumradius about the axle (Footprint::boundingRadiusAboutAxle()), 0 checks the
        reference point's path only.

        The curve is the space's own: PushReedsSheppStateSpace::curveSegments() and stateAlongCurve() in
        its current mode, the shortest Reeds-Shepp or Dubins path of a stock ReedsSheppStateSpace or
        DubinsStateSpace (via their path-caching interpolate()), or the straight interpolation of any
        other SE(2) space. Unlike a single screw-motion continuous check between the end poses (which
        reproduces an arc only when it turns less than pi, and otherwise takes the short way round), this
        follows arcs of any length; unlike a resolution given as a fraction of the space's extent, the gap
        is absolute. The start state is assumed valid, as OMPL specifies; the end state is always checked. */
    class CurveMotionValidator : public ompl::base::MotionValidator
    {
    public:
        /** \brief The default largest gap between checked states, metres: a fifth of a 0.1 m block. */
        static constexpr double kDefaultMaxGap = 0.05;

        /** \brief A validator for the states of \e si; throws ompl::Exception if they are not SE(2) states
            or if \e maxGap is not positive or \e footprintRadius negative. */
        CurveMotionValidator(ompl::base::SpaceInformation *si, double maxGap = kDefaultMaxGap,
                             double footprintRadius = 0.0);

        /** \brief As above, from a SpaceInformationPtr. */
        CurveMotionValidator(const ompl::base::SpaceInformationPtr &si, double maxGap = kDefaultMaxGap,
                             double footprintRadius = 0.0);

        /** \brief Whether every checked state of the motion from \e s1 to \e s2 is valid; checks \e s2 first,
            then coarse-to-fine along the curve so that collisions are found early. */
        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const override;

        /** \brief Checks from \e s1 towards \e s2 in order; on failure sets lastValid.first (if not null) to
            the last valid checked state and lastValid.second to its fraction of the curve length in [0, 1);
            on success leaves \e lastValid untouched. */
        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                         std::pair<ompl::base::State *, double> &lastValid) const override;

        /** \brief Number of states checked for a valid motion from \e s1 to \e s2, \e s2 included. */
        unsigned int checkedStateCount(const ompl::base::State *s1, const ompl::base::State *s2) const;

        /** \brief Largest gap between checked states, metres. */
        double getMaxGap() const { return maxGap_; }

        /** \brief Sets the largest gap between checked states, metres (positive). */
        void setMaxGap(double maxGap);

        /** \brief Circumradius of the footprint about the reference point, metres. */
        double getFootprintRadius() const { return footprintRadius_; }

        /** \brief Sets the circumradius of the footprint about the reference point, metres (non-negative). */
        void setFootprintRadius(double footprintRadius);

    private:
        class Curve;

        /** How the space steers between two states. */
        enum class CurveFamily
        {
            PushCurve,
            ReedsShepp,
            Dubins,
            Straight
        };

        void detectCurveFamily();

        double maxGap_;
        double footprintRadius_;
        CurveFamily family_{CurveFamily::Straight};
        /** Turning radius of a stock Reeds-Shepp or Dubins space (PushReedsSheppStateSpace reports its own,
            which follows its mode). */
        double stockTurningRadius_{1.0};
    };
}  // namespace ompl_pushr

#endif
