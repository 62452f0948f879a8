#include "ompl_pushr/ablation/ManualAssignment.h"

#include <stdexcept>

#include "ompl_pushr/assignment/AssignmentRanking.h"
#include "ompl_pushr/pipeline/PushrPlanner.h"

namespace ompl_pushr
{
    std::vector<std::vector<int>> manualAssignment(const Scenario &scenario, ManualAssignment rule,
                                                   const AssignmentOptions &options)
    {
        if (rule == ManualAssignment::Median)
            return medianAssignment(rankAssignments(scenario, options)).blocksOfRobot;
        std::vector<std::vector<int>> blocksOfRobot(scenario.robotCount());
        for (const std::vector<int> &round : givenAssignmentRounds(scenario))
            for (std::size_t i = 0; i < round.size(); ++i)
                if (round[i] >= 0)
                    blocksOfRobot[i].push_back(round[i]);
        return blocksOfRobot;
    }

    std::vector<std::vector<int>> optimalAssignment(const Scenario &scenario, const AssignmentOptions &options,
                                                    const ompl::base::PlannerTerminationCondition &ptc)
    {
        const ScenarioAssignment assignment = assignScenario(scenario, options, ptc);
        if (assignment.status != PlanningStatus::Solved)
            throw std::runtime_error(std::string("task assignment ") + toString(assignment.status) +
                                     (assignment.message.empty() ? "" : ": " + assignment.message));
        return assignment.blocksOfRobot;
    }
}  // namespace ompl_pushr
