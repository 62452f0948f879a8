#ifndef OMPL_PUSHR_MULTIROBOT_CLCBS_H
#define OMPL_PUSHR_MULTIROBOT_CLCBS_H

#include "ompl_pushr/multirobot/MultiRobotPlanner.h"

namespace ompl_pushr
{
    OMPL_CLASS_FORWARD(CLCBS);

    /**
       @anchor gCLCBS
       @par Short description
       Car-Like Conflict-Based Search plans a team of car-like robots in space-time. A
       hybrid A* per robot (x, y, yaw, t; forward and reverse straight and arc primitives of one step,
       waits, and an analytic Reeds-Shepp or Dubins shot to the goal) finds each robot's path; a
       best-first constraint tree on the sum of costs resolves the earliest footprint overlap by
       forbidding one of the two robots the other's footprint for a few steps and replanning only that
       robot. Batch mode (batch_size > 0) plans groups of robots one after the other. The low level and
       the plan checks are swept and conservative, so every returned plan is collision-free between
       time steps too. It runs on a MultiRobotStateSpace (see MultiRobotSetup) and returns one
       time-synchronised joint path; see MultiRobotPlanner for the outputs and statuses.
       @par External documentation
       L. Wen, Y. Liu, H. Li, CL-MAPF: Multi-Agent Path Finding for Car-Like robots with kinematic and
       spatiotemporal constraints, Robotics and Autonomous Systems 150, 2022.
       [[DOI]](https://doi.org/10.1016/j.robot.2021.103997)
       E. Talia et al., PuSHR: A Multirobot System for Nonprehensile Rearrangement (CL-CBS as its global
       planner).
    */
    class CLCBS : public MultiRobotPlanner
    {
    public:
        explicit CLCBS(const ompl::base::SpaceInformationPtr &si);
        ~CLCBS() override = default;

        void setConstraintSteps(unsigned int steps) { parameters_.constraintSteps = steps; }
        unsigned int getConstraintSteps() const { return parameters_.constraintSteps; }
        void setBatchSize(unsigned int size) { parameters_.batchSize = size; }
        unsigned int getBatchSize() const { return parameters_.batchSize; }
        void setMemoryLimit(double megabytes) { parameters_.memoryLimitMB = megabytes; }
        double getMemoryLimit() const { return parameters_.memoryLimitMB; }
        /** \brief Constraint-tree expansions of a group before the priority-based search takes over
            (CLCBSParameters::priorityAfterExpansions; 0 = never). */
        void setPriorityAfterExpansions(unsigned int expansions) { parameters_.priorityAfterExpansions = expansions; }
        unsigned int getPriorityAfterExpansions() const
        {
            return static_cast<unsigned int>(parameters_.priorityAfterExpansions);
        }
        /** \brief Expansion budget of the priority-based search (CLCBSParameters::priorityNodeBudget). */
        void setPriorityNodeBudget(unsigned int expansions) { parameters_.priorityNodeBudget = expansions; }
        unsigned int getPriorityNodeBudget() const { return static_cast<unsigned int>(parameters_.priorityNodeBudget); }

    protected:
        MultiRobotSolution plan(const MultiRobotProblem &problem, const CLCBSParameters &parameters,
                                const ompl::base::PlannerTerminationCondition &ptc,
                                InfeasibilityReason &reason) override;
    };
}  // namespace ompl_pushr

#endif
