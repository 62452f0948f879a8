#ifndef OMPL_PUSHR_PLAN_DETAIL_CONTINUOUS_CHECK_H
#define OMPL_PUSHR_PLAN_DETAIL_CONTINUOUS_CHECK_H

#include <string>

#include "detail/MotionModel.h"
#include "detail/ViolationLog.h"
#include "ompl_pushr/plan/PlanValidator.h"

namespace ompl_pushr::plan_check
{
    /** What is wrong with \e options, or "" if they are usable. */
    std::string optionsProblem(const PlanValidatorOptions &options);

    /** The continuous core both plan checks share: every mover's swept shapes stay inside the arena (exact
        swept extents per step), and no two movers, nor a mover and an obstacle, ever come within
        contactTolerance of each other (PairCheck on the pairs WindowBroadphase keeps). The movers' step boxes
        must be computed. Returns the least distance between two robots (PlanValidationReport::minRobotDistance). */
    double checkScene(const Scene &scene, const PlanValidatorOptions &options, ViolationLog &log);
}  // namespace ompl_pushr::plan_check

#endif
