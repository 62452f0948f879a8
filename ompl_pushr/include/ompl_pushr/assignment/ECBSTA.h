#ifndef OMPL_PUSHR_ASSIGNMENT_ECBSTA_H
#define OMPL_PUSHR_ASSIGNMENT_ECBSTA_H

#include <cstddef>
#include <memory>
#include <string>

#include <ompl/base/GenericParam.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/util/ClassForward.h>

#include "ompl_pushr/assignment/TaskAssignmentProblem.h"

namespace ompl_pushr
{
    OMPL_CLASS_FORWARD(ECBSTA);

    /**
       @anchor gECBSTA
       @par Short description
       Enhanced Conflict-Based Search with optimal Task Assignment: assigns tasks to robots and finds
       their grid paths jointly, bounded-suboptimal in the sum of costs. It searches a forest whose
       roots are assignments in order of their cost (from AssignmentEnumerator); below a root, CBS
       splits on the first conflict between two robots' paths and replans one robot under the new
       constraint. Both levels are focal searches with suboptimality w: the low level (A*_epsilon over
       cell, time and visited waypoints, with exact shortest-path distances as heuristic) and the high
       level expand, among the candidates within w of their level's lower bound, the one with the
       fewest conflicts. The returned cost is at most w times the optimum over all assignments.

       The lower bound B is min(smallest lower bound of an open node, cost of the next assignment not
       yet opened). A new root is opened when no open node has a cost within w * B, i.e. when the
       next assignment is what holds the bound down (the original's rule, with the bound kept exact).

       Conflicts: vertex (two robots in one cell at one time), edge (two robots swap cells), and
       PuSHR's block conflict (a robot in the cell of a block another robot has not collected yet).
       A block conflict at time t is resolved either by keeping the intruder out of the cell at t, or
       by making the owner collect the block before t.

       Two refinements keep the search small: a child whose replanned path has fewer conflicts and a
       cost within the bound is taken over by its parent instead of splitting (bypass, Boyarski et al.
       2015), and the low level counts, for coming to rest in a cell, the conflicts with robots that
       pass that cell later. Target reasoning (Li et al. 2020) is available, off by default
       (setTargetReasoning).

       Where focal search stalls (every node within the bound keeps a few conflicts), a priority repair
       (setRepairAfter) replans the conflicting robots of the node taken from focal one at a time, each
       optimally against all the others as obstacles, and returns the result when it is conflict-free
       and within the focal threshold; large-neighbourhood steps (groups of robots replanned together,
       as in MAPF-LNS, Li et al. 2021) help it fit. Every solution is then improved by best-response
       sweeps and a few such steps (setImprovementSweeps, setImprovementIterations); they keep the
       assignment and only lower the cost, so the bound holds throughout.

       Determinism and ties: assignments of equal cost come in AssignmentEnumerator's order (nearest
       the identity robot k -> task k first); the first conflict is the earliest, vertex before block
       before edge, lower robot indices first; the high-level focal list prefers fewer conflicts, then
       lower cost, then the older node; the low-level focal list fewer conflicts, then lower f, then
       later time.

       @par External documentation
       W. Hönig, S. Kiesel, A. Tinka, J. W. Durham, N. Ayanian, Conflict-Based Search with Optimal Task
       Assignment, AAMAS 2018.
       M. Barer, G. Sharon, R. Stern, A. Felner, Suboptimal Variants of the Conflict-Based Search
       Algorithm for the Multi-Agent Pathfinding Problem, SoCS 2014 (ECBS).
       J. Li, Z. Chen, D. Harabor, P. J. Stuckey, S. Koenig, Anytime Multi-Agent Path Finding via Large
       Neighborhood Search, IJCAI 2021 (the neighbourhood steps).
       Z. Talia et al., PuSHR: A Multirobot System for Nonprehensile Rearrangement (the block conflict).
    */
    class ECBSTA
    {
    public:
        /** \brief Takes the problem by value; the grid is shared, not copied. */
        explicit ECBSTA(TaskAssignmentProblem problem);
        ~ECBSTA();

        ECBSTA(const ECBSTA &) = delete;
        ECBSTA &operator=(const ECBSTA &) = delete;

        const std::string &getName() const { return name_; }

        const TaskAssignmentProblem &getProblem() const { return problem_; }

        /** \brief Suboptimality bound w >= 1 of both search levels (default 1.3, PuSHR's value). */
        void setSuboptimality(double w);
        double getSuboptimality() const { return suboptimality_; }

        /** \brief At most this many assignments (root nodes) are opened; 0 = no limit (default). With a
            limit the reported lower bound still covers the assignments left unopened, so cost /
            lowerBound may then exceed w. */
        void setMaxAssignments(unsigned int maxAssignments) { maxAssignments_ = maxAssignments; }
        unsigned int getMaxAssignments() const { return maxAssignments_; }

        /** \brief Target reasoning (default off): a vertex conflict with a robot that already rests in
            the cell for good splits into "it comes to rest there only after that time" and "the other
            robot keeps out of the cell from then on", instead of one time step at a time. Sound (the
            optimum at w = 1 is kept), but measured on the original's instances it is slower (worst
            case 0.03 s -> 1 s at w = 1.3) and solves no more at w = 1.1, so it is off by default. */
        void setTargetReasoning(bool on) { targetReasoning_ = on; }
        bool getTargetReasoning() const { return targetReasoning_; }

        /** \brief Priority repair (default after 64 high-level expansions; 0 = never): when the search
            has expanded this many nodes, the node taken from focal has its conflicting robots replanned
            one at a time, each optimally against all the others as obstacles (in a few orders, then all
            robots). A conflict-free result within the focal threshold is returned; the bound still
            holds. Further attempts come after twice as many expansions each time. */
        void setRepairAfter(unsigned int expansions) { repairAfter_ = expansions; }
        unsigned int getRepairAfter() const { return repairAfter_; }

        /** \brief Large-neighbourhood iterations of a repair (default 200): when the repaired plans cost
            more than the focal threshold, groups of robots are replanned to bring the cost down. */
        void setRepairIterations(unsigned int iterations) { repairIterations_ = iterations; }
        unsigned int getRepairIterations() const { return repairIterations_; }

        /** \brief Best-response sweeps over the solution (default 2; 0 = none): each robot in turn takes
            its optimal path against the others when that is cheaper. The cost only falls, the paths stay
            conflict-free. */
        void setImprovementSweeps(unsigned int sweeps) { improvementSweeps_ = sweeps; }
        unsigned int getImprovementSweeps() const { return improvementSweeps_; }

        /** \brief Large-neighbourhood iterations on the solution after the sweeps (default 100; 0 =
            none): groups of robots are replanned together and kept when the cost falls. */
        void setImprovementIterations(unsigned int iterations) { improvementIterations_ = iterations; }
        unsigned int getImprovementIterations() const { return improvementIterations_; }

        /** \brief The tunable parameters by name ("suboptimality", "max_assignments",
            "target_reasoning", "repair_after", "repair_iterations", "improvement_sweeps", "improvement_iterations"),
           for OMPL-style configuration and benchmark logs. */
        ompl::base::ParamSet &params() { return params_; }
        const ompl::base::ParamSet &params() const { return params_; }

        /** \brief Runs the search until a solution is found, the problem is shown infeasible, or \e ptc
            fires (checked at every high-level step and every 64 low-level expansions). Problems that
            are infeasible in an obvious way (a cell outside the grid or blocked, a task nobody can
            reach, two robots in one start cell, two tasks ending or starting in one cell) return
            Infeasible at once. May be called again; each call starts afresh. */
        TaskAssignmentSolution solve(const ompl::base::PlannerTerminationCondition &ptc);

    private:
        class Search;

        std::string name_{"ECBS-TA"};
        TaskAssignmentProblem problem_;
        double suboptimality_{1.3};
        unsigned int maxAssignments_{0};
        bool targetReasoning_{false};
        unsigned int repairAfter_{64};
        unsigned int improvementSweeps_{2};
        unsigned int repairIterations_{200};
        unsigned int improvementIterations_{100};
        ompl::base::ParamSet params_;
    };
}  // namespace ompl_pushr

#endif
