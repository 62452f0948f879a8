#ifndef OMPL_PUSHR_VALIDITY_CAR_SPACE_SETUP_H
#define OMPL_PUSHR_VALIDITY_CAR_SPACE_SETUP_H

#include <ompl/base/SpaceInformation.h>

#include "ompl_pushr/validity/CollisionBackend.h"
#include "ompl_pushr/validity/CurveMotionValidator.h"
#include "ompl_pushr/validity/Environment.h"
#include "ompl_pushr/validity/Footprint.h"

namespace ompl_pushr
{
    /** \brief Installs a FootprintValidityChecker for \e footprint in \e environment and a
        CurveMotionValidator (gap \e maxGap metres, the footprint's circumradius about the axle) on \e si.

        Call it before SpaceInformation::setup() (SimpleSetup::setup() calls that), which keeps a motion
        validator that is already set. Without this, OMPL 1.5.2's setup() picks ReedsSheppMotionValidator
        by dynamic_cast for any ReedsSheppStateSpace: its resolution is a fraction of the space's extent
        rather than metres, and it ignores how far the footprint's corners swing on tight arcs. */
    void configureCarSpaceInformation(const ompl::base::SpaceInformationPtr &si, const Environment &environment,
                                      const Footprint &footprint,
                                      CollisionBackendType backend = CollisionBackendType::Sat2D,
                                      double maxGap = CurveMotionValidator::kDefaultMaxGap);
}  // namespace ompl_pushr

#endif
