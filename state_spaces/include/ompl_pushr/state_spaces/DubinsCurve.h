#ifndef OMPL_PUSHR_STATE_SPACES_DUBINS_CURVE_H
#define OMPL_PUSHR_STATE_SPACES_DUBINS_CURVE_H

#include <array>
#include <vector>

#include "ompl_pushr/state_spaces/CurveSegment.h"
#include "ompl_pushr/state_spaces/Pose2.h"

namespace ompl_pushr
{
    /** \brief The six words of forward-only (Dubins) curves, in the order of OMPL's
        ompl::base::DubinsStateSpace::dubinsPathType. */
    enum class DubinsWord
    {
        LSL,
        RSR,
        RSL,
        LSR,
        RLR,
        LRL
    };

    /** \brief The three letters of a word, first to last. */
    std::array<CurveSegment::Kind, 3> lettersOf(DubinsWord word);

    /** \brief A forward-only curve of one Dubins word: its three pieces' lengths in units of the turning
        radius (arcs: radians turned, each in [0, 2 pi); the straight: metres / radius). */
    struct DubinsCurve
    {
        DubinsWord word{DubinsWord::LSL};
        std::array<double, 3> lengths{{0.0, 0.0, 0.0}};

        /** \brief Total length in units of the turning radius. */
        double length() const { return lengths[0] + lengths[1] + lengths[2]; }

        /** \brief The pieces in metres for turning radius \e radius, zero-length pieces left out. */
        std::vector<CurveSegment> segments(double radius) const;
    };

    /** \brief The shortest forward-only curve from \e from to \e to for the turning radius \e radius (metres).

        Why not OMPL's: ompl::base::DubinsStateSpace::dubins() of OMPL 1.5.2 snaps every arc angle within
        5e-7 rad below 2 pi to 0 (and within 1e-7 below 0 to 0), and then asserts that the word still ends
        at the goal within 2e-6 radii. The snap moves the end of the following straight sideways by its
        length times the snapped angle, so any pair for which one of the six words starts or ends with an
        almost full loop and has a straight longer than about 4 radii fails the assertion -- for instance a
        goal almost straight ahead with almost the same heading (yaws written with six decimals, such as
        1.570796 for pi / 2, land in that window) -- and Debian keeps OMPL's assertions, so the process
        aborts. All six words are evaluated whichever is shortest, so a pair can abort even when the
        shortest word is harmless.

        This solver builds each word from the circles' centres (no cancellation in the existence tests),
        snaps only angles within 1e-10 rad of 2 pi (rounding, not geometry), and before returning checks
        that the chosen word ends at the goal (in closed form, within 1e-8 radii per radius of length and
        1e-8 rad): a word that does not is dropped for the next shortest. So the result always ends at the
        goal, and it never aborts, whatever the input. Like OMPL, poses closer than 1e-6 radii with headings
        within 1e-6 rad are joined by a straight of their distance (the honest curve to a point beside the
        car is a loop). Non-finite poses give an infinite length. Agrees with OMPL's word and lengths on
        every pair OMPL does not snap (tests/state_spaces/DubinsCurveTest.cpp). */
    DubinsCurve shortestDubinsCurve(const Pose2 &from, const Pose2 &to, double radius);

    /** \brief Every word that joins \e from to \e to, each with its own shortest lengths (for checks and
        diagnostics; shortestDubinsCurve() is the shortest of these that ends at the goal). */
    std::vector<DubinsCurve> dubinsCurves(const Pose2 &from, const Pose2 &to, double radius);

    /** \brief Where \e curve, driven from \e from with turning radius \e radius, ends (closed form). */
    Pose2 endOfDubinsCurve(const Pose2 &from, const DubinsCurve &curve, double radius);
}  // namespace ompl_pushr

#endif
