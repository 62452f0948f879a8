#ifndef OMPL_PUSHR_ASSIGNMENT_SCENARIO_ASSIGNMENT_H
#define OMPL_PUSHR_ASSIGNMENT_SCENARIO_ASSIGNMENT_H

#include <memory>
#include <string>
#include <vector>

#include <ompl/base/PlannerTerminationCondition.h>

#include "ompl_pushr/assignment/GridMap.h"
#include "ompl_pushr/multirobot/MultiRobotProblem.h"
#include "ompl_pushr/scenario/Scenario.h"

namespace ompl_pushr
{
    /** \brief How a scenario is turned into grid task assignment. */
    struct AssignmentOptions
    {
        double suboptimality{1.3};  ///< ECBS-TA's w (PuSHR's launch files use 1.3)
        double cellSize{0.0};       ///< metres; 0 = 1 / scenario.scale, as the original
        /** \brief A block's cell is an obstacle for the other robots until it is collected. */
        bool blocksAreObstacles{true};
        /** \brief The original library's objective: waiting at the goal is free
            (TaskAssignmentProblem::goalWaitsFree); off = a robot costs the time it comes to rest. */
        bool goalWaitsFree{false};
        /** \brief Assignments (ECBS-TA root nodes) opened per round at most; 0 = no limit. */
        unsigned int maxAssignments{0};
    };

    /** \brief One ECBS-TA run: every robot gets at most one block. */
    struct AssignmentRound
    {
        std::vector<int> taskOfRobot;  ///< block index per robot, -1 = idle this round
        double cost{0.0};              ///< ECBS-TA's sum of grid path costs (steps)
        /** \brief Sum over the pairs of shortest grid distance start -> block -> goal (the Manhattan
            cost of docs/original-pushr.md §4 on an obstacle-free grid). */
        double assignmentCost{0.0};
        double lowerBound{0.0};                    ///< proven lower bound of the round's optimal cost
        std::vector<GridCell> startCells;          ///< where the robots start this round
        std::vector<std::vector<GridCell>> paths;  ///< grid path per robot (the original discards them)
    };

    /** \brief The outcome of assignScenario(). */
    struct ScenarioAssignment
    {
        PlanningStatus status{PlanningStatus::Timeout};
        std::string message;
        std::vector<AssignmentRound> rounds;
        std::vector<std::vector<int>> blocksOfRobot;  ///< per robot, the blocks it pushes in order
        double cost{0.0};                             ///< sum of the rounds' costs
        double runtime{0.0};                          ///< s
        /** \brief The grid the rounds were planned on. */
        std::shared_ptr<const GridMap> grid;
    };

    /** \brief The grid task assignment runs on for a scenario: the workspace bounds covered by cells
        of \e cellSize metres (0 = 1 / scale), the static obstacles blocked except the cells of the robots'
        starts and the blocks' starts and goals (those poses are free in a valid scenario). */
    std::shared_ptr<GridMap> scenarioGrid(const Scenario &scenario, double cellSize = 0.0);

    /** \brief PuSHR's task assignment (paper Sec. IV-B, docs/original-pushr.md §1.4): robots and blocks are
        mapped to grid cells; each block is a task [block cell, block goal cell]; ECBS-TA assigns them.
        - n > m: one round; the min-cost matching gives the m tasks to the robots that are cheapest
          together, the other robots stay idle.
        - n < m: rounds; each assigns n of the remaining blocks, then the busy robots restart at their
          blocks' goal cells (idle robots where they were) until every block is assigned. Each round
          is optimised on its own, as in the original.
        Ties as in ECBSTA (equal-cost assignments nearest robot k -> block k first). The termination
        condition covers all rounds. A round that is not solved ends the run with its status. */
    ScenarioAssignment assignScenario(const Scenario &scenario, const AssignmentOptions &options,
                                      const ompl::base::PlannerTerminationCondition &ptc);
}  // namespace ompl_pushr

#endif
