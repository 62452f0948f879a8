#ifndef OMPL_PUSHR_STATE_SPACES_PUSH_REEDS_SHEPP_STATE_SPACE_H
#define OMPL_PUSHR_STATE_SPACES_PUSH_REEDS_SHEPP_STATE_SPACE_H

#include <algorithm>
#include <array>
#include <ostream>
#include <vector>

#include <ompl/base/spaces/ReedsSheppStateSpace.h>
#include <ompl/util/ClassForward.h>

#include "ompl_pushr/state_spaces/CarKinematics.h"
#include "ompl_pushr/state_spaces/CurveSegment.h"
#include "ompl_pushr/state_spaces/Pose2.h"

namespace ompl_pushr
{
    OMPL_CLASS_FORWARD(PushReedsSheppStateSpace);

    /** \brief The SE(2) space of a car-like robot that either drives freely or pushes a block on its
        front bumper (PuSHR, Talia et al., Sec. IV-E).

        Each mode has its own turning radius (wheelbase / tan(steering limit)) and its own choice of
        gear: with reverse allowed the steering curves are Reeds-Shepp curves, with reverse forbidden
        (a pushed block would be left behind) they are forward-only Dubins curves. distance(),
        interpolate(), curveSegments() and stateAlongCurve() all follow the same curve, so a planner's
        edges are exactly what the car can drive.

        Fixes against OMPL 1.5.2: validSegmentCount() counts along the curve length (the inherited SE(2)
        count under-samples nearby poses such as parallel parking, fixed upstream in 1.6); the maximum
        extent bounds the longest curve in the workspace (the SE(2) extent is shorter); the metric and
        symmetry flags follow the mode, so OMPL picks a nearest-neighbour structure that tolerates the
        asymmetric Dubins distance; interpolate(..., firstTime, path, ...) (used by OMPL's default
        ReedsSheppMotionValidator) follows the Dubins curve in forward-only modes; forward-only curves come
        from shortestDubinsCurve(), because OMPL 1.5.2's Dubins solver aborts the process (an assertion
        Debian keeps) on some nearly straight pairs. The default projection is SE(2)'s (x, y), which
        projection-based planners such as KPIECE1 need.

        The mode is part of the space's configuration: set it before SpaceInformation::setup(), since
        planners cache nearest-neighbour choices and ranges there. Use one space per mode for planning
        problems that mix modes. The resolution set with SpaceInformation::setStateValidityCheckingResolution()
        is a fraction of getMaximumExtent(), which is larger than the SE(2) one; prefer a motion validator
        with an absolute gap in metres (ompl_pushr::CurveMotionValidator). */
    class PushReedsSheppStateSpace : public ompl::base::ReedsSheppStateSpace
    {
    public:
        /** \brief Driving phase of the car. */
        enum class Mode
        {
            Free,
            Pushing
        };

        /** \brief Car geometry and per-mode limits; defaults are the paper's MuSHR values. */
        struct Parameters
        {
            /** \brief Rear axle to front axle, metres. */
            double wheelbase{kMushrWheelbase};
            /** \brief Steering limit while driving freely, radians (0.314: paper Sec. V). */
            double freeSteeringLimit{kPaperFreeSteeringLimit};
            /** \brief Steering limit while pushing, radians (0.17: paper Sec. IV-E; see StablePushing). */
            double pushSteeringLimit{kPaperPushSteeringLimit};
            /** \brief Whether the car may reverse while driving freely (Reeds-Shepp vs Dubins curves). */
            bool freeReverseAllowed{true};
            /** \brief Whether the car may reverse while pushing; reversing leaves the block behind. */
            bool pushReverseAllowed{false};
        };

        /** \brief The paper's MuSHR car in Mode::Free. */
        PushReedsSheppStateSpace();

        /** \brief A car with the given geometry and limits; throws ompl::Exception on a non-positive
            wheelbase or a steering limit outside (0, pi/2). */
        explicit PushReedsSheppStateSpace(const Parameters &parameters, Mode mode = Mode::Free);

        ~PushReedsSheppStateSpace() override = default;

        /** \brief Switches the driving phase (turning radius, gear policy and curve family). */
        void setMode(Mode mode);

        /** \brief The current driving phase. */
        Mode getMode() const { return mode_; }

        /** \brief Turning radius of the current mode, metres. */
        double getTurningRadius() const { return rho_; }

        /** \brief Turning radius of a mode, metres. */
        double getTurningRadius(Mode mode) const;

        /** \brief Whether the current mode may reverse (Reeds-Shepp curves) or not (Dubins curves). */
        bool isReverseAllowed() const { return isReverseAllowed(mode_); }

        /** \brief Whether a mode may reverse. */
        bool isReverseAllowed(Mode mode) const;

        /** \brief The geometry and limits the space was built with. */
        const Parameters &getParameters() const { return parameters_; }

        /** \brief The steering curve from \e s1 to \e s2 in the current mode: the shortest Reeds-Shepp
            curve, or the shortest Dubins curve when reverse is forbidden. Zero-length pieces are left
            out, so identical states give an empty curve. */
        std::vector<CurveSegment> curveSegments(const ompl::base::State *s1, const ompl::base::State *s2) const;

        /** \brief The state at arc length \e arcLength (metres, clamped to 0..curveLength(segments)) along
            \e segments, starting at \e from; arcs use the current mode's radius. \e out may alias
            \e from. The yaw is in [-pi, pi). */
        void stateAlongCurve(const ompl::base::State *from, const std::vector<CurveSegment> &segments, double arcLength,
                             ompl::base::State *out) const;

        /** \brief Length of the steering curve from \e state1 to \e state2, metres. Asymmetric when
            reverse is forbidden. */
        double distance(const ompl::base::State *state1, const ompl::base::State *state2) const override;

        /** \brief The state a fraction \e t of the way along the steering curve; t = 0 and t = 1 give
            copies of \e from and \e to. */
        void interpolate(const ompl::base::State *from, const ompl::base::State *to, double t,
                         ompl::base::State *state) const override;

        /** \brief The caching variant OMPL's ReedsSheppMotionValidator calls: the Reeds-Shepp path is
            cached as usual when reverse is allowed; in forward-only modes this follows the Dubins
            curve (the cached Reeds-Shepp path would not be the curve the car drives). */
        void interpolate(const ompl::base::State *from, const ompl::base::State *to, double t, bool &firstTime,
                         ReedsSheppPath &path, ompl::base::State *state) const override;

        /** \brief Number of collision-checked pieces of the motion: curve length / longest valid
            segment (at least 1), times the count factor. */
        unsigned int validSegmentCount(const ompl::base::State *state1, const ompl::base::State *state2) const override;

        /** \brief An upper bound of the curve length between any two states in the bounds:
            diagonal + (2 + 2 pi) rho with reverse (a CSC path with both arcs at most pi), diagonal +
            (2 + 3 pi) rho forward-only (the shorter of LSL and RSR). */
        double getMaximumExtent() const override;

        /** \brief True with reverse allowed (Reeds-Shepp length is a metric); false for Dubins. */
        bool isMetricSpace() const override { return isReverseAllowed(); }

        /** \brief True with reverse allowed; Dubins curves are not reversible. */
        bool hasSymmetricDistance() const override { return isReverseAllowed(); }

        /** \brief True with reverse allowed; Dubins curves are not reversible. */
        bool hasSymmetricInterpolate() const override { return isReverseAllowed(); }

        /** \brief OMPL's state space checks, minus the ones the curve family cannot meet (see the
            implementation for why each is disabled), with getDistanceAccuracy() as their tolerance. */
        void sanityChecks() const override;

        /** \brief How accurate distance() is, metres: OMPL's Reeds-Shepp solver accepts a word that misses
            the goal by up to 1e-6 radii, so 1e-5 max(1, rho). */
        double getDistanceAccuracy() const { return 1e-5 * std::max(1.0, rho_); }

        /** \brief Prints the mode, radii and gear policies. */
        void printSettings(std::ostream &out) const override;

        /** \brief The pose held by an SE(2) state. */
        static Pose2 poseOf(const ompl::base::State *state);

        /** \brief Writes a pose into an SE(2) state, normalising its yaw to [-pi, pi). */
        static void setPose(ompl::base::State *state, const Pose2 &pose);

    protected:
        /** \brief Walks \e path (lengths in units of the current radius) a fraction \e t of its length. */
        void interpolate(const ompl::base::State *from, const ReedsSheppPath &path, double t,
                         ompl::base::State *state) const override;

    private:
        static std::size_t indexOf(Mode mode) { return mode == Mode::Free ? 0 : 1; }

        /** The steering curve of the current mode in OMPL's Reeds-Shepp representation; a Dubins curve
            is stored as the Reeds-Shepp word with the same letters and non-negative lengths, so the
            caching interpolate() of OMPL's ReedsSheppMotionValidator carries it too. */
        ReedsSheppPath steeringPath(const ompl::base::State *s1, const ompl::base::State *s2) const;

        /** The pose \e arcLength metres (clamped to the path) along \e path from \e from. */
        Pose2 poseAlongPath(const Pose2 &from, const ReedsSheppPath &path, double arcLength) const;

        Parameters parameters_;
        Mode mode_;
        std::array<double, 2> turningRadius_;
    };
}  // namespace ompl_pushr

#endif
