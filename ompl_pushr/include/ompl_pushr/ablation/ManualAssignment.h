#ifndef OMPL_PUSHR_ABLATION_MANUAL_ASSIGNMENT_H
#define OMPL_PUSHR_ABLATION_MANUAL_ASSIGNMENT_H

#include <vector>

#include <ompl/base/PlannerTerminationCondition.h>

#include "ompl_pushr/ablation/AblationAlgorithm.h"
#include "ompl_pushr/assignment/ScenarioAssignment.h"

namespace ompl_pushr
{
    /** \brief Per robot, the blocks it pushes in order, by \e rule: the median-ranked assignment of
        rankAssignments() (of the k complete assignments sorted by TA cost, ties in file order, the
        (floor(k/2)+1)-th; with rounds the complete multi-round assignments), or the scenario's own
        (givenAssignmentRounds()). Throws std::invalid_argument if the scenario cannot be ranked. */
    std::vector<std::vector<int>> manualAssignment(const Scenario &scenario, ManualAssignment rule,
                                                   const AssignmentOptions &options = {});

    /** \brief ECBS-TA's assignment (assignScenario()) per robot; throws std::runtime_error when it is not
        solved within \e ptc. */
    std::vector<std::vector<int>> optimalAssignment(const Scenario &scenario, const AssignmentOptions &options,
                                                    const ompl::base::PlannerTerminationCondition &ptc);
}  // namespace ompl_pushr

#endif
