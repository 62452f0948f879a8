#ifndef OMPL_PUSHR_MULTIROBOT_MULTI_ROBOT_VALIDITY_CHECKER_H
#define OMPL_PUSHR_MULTIROBOT_MULTI_ROBOT_VALIDITY_CHECKER_H

#include <ompl/base/StateValidityChecker.h>
#include <ompl/util/ClassForward.h>

#include "ompl_pushr/multirobot/MultiRobotStateSpace.h"
#include "ompl_pushr/validity/Environment.h"

namespace ompl_pushr
{
    OMPL_CLASS_FORWARD(MultiRobotValidityChecker);

    /** \brief A joint state is valid when every robot's footprint is inside the workspace (per the
        bounds policy) and clear of the obstacles, and no two footprints overlap (each grown by the
        footprint inflation). Exact 2-D geometry (Collision2D.h); stateless, so thread-safe. */
    class MultiRobotValidityChecker : public ompl::base::StateValidityChecker
    {
    public:
        /** \brief Checks states of \e si, whose space must be a MultiRobotStateSpace. */
        MultiRobotValidityChecker(const ompl::base::SpaceInformationPtr &si, Environment environment,
                                  double footprintInflation = 0.0);

        /** \brief Every robot valid and no pair overlapping. */
        bool isValid(const ompl::base::State *state) const override;

        /** \brief The least signed clearance: to the obstacles and bounds, and between two robots
            (negative = penetration). */
        double clearance(const ompl::base::State *state) const override;

        /** \brief The static world the robots move in. */
        const Environment &getEnvironment() const { return environment_; }

        /** \brief Metres added on every side of each footprint in robot-robot checks. */
        double getFootprintInflation() const { return footprintInflation_; }

    private:
        const MultiRobotStateSpace *space_;
        Environment environment_;
        double footprintInflation_;
    };
}  // namespace ompl_pushr

#endif
