#ifndef OMPL_PUSHR_ASSIGNMENT_TASK_ASSIGNMENT_PROBLEM_H
#define OMPL_PUSHR_ASSIGNMENT_TASK_ASSIGNMENT_PROBLEM_H

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "ompl_pushr/assignment/GridMap.h"
#include "ompl_pushr/multirobot/MultiRobotProblem.h"

namespace ompl_pushr
{
    /** \brief Joint task assignment and path finding on a grid, in plain values: robots start in
        cells; a task is an ordered list of cells to visit (PuSHR: [block cell, block goal cell];
        ECBS-TA instances: [goal cell]). Each robot takes at most one task and each task at most one
        robot; a solution assigns min(robots, tasks) tasks (fewer only if \e eligible forbids more).

        Timing model: one move or wait per unit time step. By default every step costs 1, so a robot's
        path cost is the time at which it comes to rest for good at its task's last cell (the sum of
        these is the objective, "sum of costs"). A robot without a task may come to rest anywhere; it
        costs the time of its last move (0 if it never has to make way). With goalWaitsFree, waiting
        in the last cell once the task is done costs nothing (a robot without a task waits for free
        anywhere): the objective of the original library, under which stepping aside to let another
        robot pass costs 2 instead of the delay. */
    struct TaskAssignmentProblem
    {
        std::shared_ptr<const GridMap> grid;
        std::vector<GridCell> starts;
        std::vector<std::vector<GridCell>> tasks;
        /** \brief eligible[robot][task]: may the robot take the task? Empty = every robot may take
            every task. */
        std::vector<std::vector<bool>> eligible;
        /** \brief The first cell of a task with two or more cells holds a block that nobody else may
            enter until the assigned robot has collected it (PuSHR's "slider" conflict). */
        bool pickupBlocksCell{true};
        /** \brief The original library's objective (see above); off = sum of rest times. */
        bool goalWaitsFree{false};

        std::size_t robotCount() const { return starts.size(); }
        std::size_t taskCount() const { return tasks.size(); }
        bool isEligible(std::size_t robot, std::size_t task) const { return eligible.empty() || eligible[robot][task]; }
    };

    /** \brief What ECBSTA::solve returns. */
    struct TaskAssignmentSolution
    {
        PlanningStatus status{PlanningStatus::Timeout};
        std::string message;           ///< why it is not solved, or a one-line summary
        std::vector<int> taskOfRobot;  ///< task index per robot, -1 = no task
        /** \brief One cell per time step from t = 0 to the robot's rest time (then it stays). */
        std::vector<std::vector<GridCell>> paths;
        std::vector<int> pathCosts;  ///< per robot: its rest time, or its paid steps with goalWaitsFree
        long cost{0};                ///< sum of pathCosts
        /** \brief Proven lower bound on the optimal cost over all assignments; cost <= w * lowerBound. */
        long lowerBound{0};
        /** \brief Sum of the chosen pairs' shortest-path costs (the assignment's own lower bound, what
            the original's min-cost matching minimises). */
        long assignmentCost{0};
        double runtime{0.0};  ///< s of wall-clock time
        std::size_t highLevelExpansions{0};
        std::size_t lowLevelExpansions{0};
        std::size_t assignmentsOpened{0};  ///< root nodes created, one per assignment tried
        /** \brief Whether the solution came from a priority repair (ECBSTA::setRepairAfter) rather than
            from a conflict-free search node. */
        bool repaired{false};
        /** \brief Cost the improvement after the search saved (ECBSTA::setImprovementSweeps). */
        long improvementSaved{0};

        bool solved() const { return status == PlanningStatus::Solved; }
        /** \brief Largest path cost. */
        int makespan() const;
    };
}  // namespace ompl_pushr

#endif
