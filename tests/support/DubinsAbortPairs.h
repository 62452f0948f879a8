#ifndef OMPL_PUSHR_TESTS_SUPPORT_DUBINS_ABORT_PAIRS_H
#define OMPL_PUSHR_TESTS_SUPPORT_DUBINS_ABORT_PAIRS_H

// Pose pairs on which OMPL 1.5.2's Dubins solver aborts the process (found by benchmarks/dubins_robustness):
// in dubinsLSL's "fabs(p * sin(alpha + t) + ca - cb) < 2 * DUBINS_EPS" the left turn, snapped from 2 pi - 3e-7
// to 0, moves the end of the ~5-80 radii straight sideways by more than 2e-6 radii. One list for every test
// that guards against them.
#include <array>

#include "ompl_pushr/state_spaces/Pose2.h"

namespace ompl_pushr::test
{
    inline const std::array<std::array<Pose2, 2>, 3> &dubinsAbortPairs()
    {
        static const std::array<std::array<Pose2, 2>, 3> pairs{
            {{{{1.0718138484720618, -0.069241188516374619, -0.72918962551151589},
               {64.238319261744039, -56.505962568392185, -0.7291791278221601}}},
             {{{-2.6790603245550049, 0.45700973314867444, 2.36623728295723},
               {-5.9707822714480923, 3.6832739287518712, 2.3662276209006246}}},
             {{{1.1764870198688226, -2.0303829727566356, -1.0543247408555638},
               {8.195862954888689, -14.39092255730672, -1.0543662423521309}}}}};
        return pairs;
    }
}  // namespace ompl_pushr::test

#endif
