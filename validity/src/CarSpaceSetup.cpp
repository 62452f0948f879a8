#include "ompl_pushr/validity/CarSpaceSetup.h"

#include "ompl_pushr/validity/FootprintValidityChecker.h"

namespace ompl_pushr
{
    void configureCarSpaceInformation(const ompl::base::SpaceInformationPtr &si, const Environment &environment,
                                      const Footprint &footprint, CollisionBackendType backend, double maxGap)
    {
        si->setStateValidityChecker(std::make_shared<FootprintValidityChecker>(si, environment, footprint, backend));
        si->setMotionValidator(std::make_shared<CurveMotionValidator>(si, maxGap, footprint.boundingRadiusAboutAxle()));
    }
}  // namespace ompl_pushr
