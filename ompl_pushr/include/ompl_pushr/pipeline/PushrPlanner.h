#ifndef OMPL_PUSHR_PIPELINE_PUSHR_PLANNER_H
#define OMPL_PUSHR_PIPELINE_PUSHR_PLANNER_H

#include <string>
#include <vector>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/util/ClassForward.h>

#include "ompl_pushr/pipeline/PushrPlannerParameters.h"
#include "ompl_pushr/plan/Plan.h"
#include "ompl_pushr/scenario/Scenario.h"

namespace ompl_pushr
{
    OMPL_CLASS_FORWARD(PushrPlanner);

    /** \brief The offline half of PuSHR: task assignment, then per round CL-CBS to the blocks and CL-CBS
        pushing them to their goals, as one synchronised, re-validated Plan.

        @par Short description
        Before any search, findInfeasibility() refuses scenarios no team of pushing cars can solve (a block
        no car can get behind or deliver, overlapping goals, blocks that must each come before the other),
        naming the blocks. ECBS-TA (or the scenario's given assignment) then decides which robot pushes which
        block in which round, and PushOrder splits a round whose pushes need the same place (a car delivering
        one block where another is pushed in) into consecutive rounds. Every round is planned by RoundPlanner
        as synchronised segments over all robots (Approach, FinalApproach, Push, FinalPush, Release; see
        there), appended by PlanAssembly: a segment starts for every robot only when the previous one is over,
        so what is executed is exactly what was verified (the original let each robot start its next segment
        on its own, docs/original-pushr.md §7). Robots without a task that stand in the way leave it (Parking):
        parking is a choice, never a reason for "infeasible". A segment whose joint search runs past
        PushrPlannerParameters::firstJointSearchLimit falls back on prioritized planning in a few orders, and a
        round of two or more pushes that fails within roundAttemptLimit is split in two and planned again from
        its start (PlanAssembly checkpoints). CL-CBS plans at
        PushrPlannerParameters::planningStepDuration() (no finer than 0.5 s whatever the scale). The whole
        plan is checked by checkPlan() against the scenario (Plan::valid).

        Each step has its own home, so that one can be swapped: SegmentPlanners (straight and CL-CBS
        segments), PreGoalSelection (the straight final stretches), PushOrder (which pushes share a round),
        Parking, RoundPlanner, PlanAssembly, ScenarioFeasibility.

        @par External documentation
        E. Talia, N. Thareja, C. Mavrogiannis, M. Schmittle, S. S. Srinivasa, PuSHR: A Multirobot
        System for Nonprehensile Rearrangement, IEEE/RSJ IROS 2023, Sec. IV.<br>
        L. Wen, Y. Liu, H. Li, CL-MAPF: Multi-Agent Path Finding for Car-Like Robots with Kinematic and
        Spatiotemporal Constraints, Robotics and Autonomous Systems 150, 2022.<br>
        W. Hönig, S. Kiesel, A. Tinka, J. W. Durham, N. Ayanian, Conflict-Based Search with Optimal
        Task Assignment, AAMAS 2018. */
    class PushrPlanner
    {
    public:
        explicit PushrPlanner(PushrPlannerParameters parameters = {});

        /** \brief "PushrPlanner", for log messages. */
        const std::string &getName() const { return name_; }

        /** \brief The parameters used by the next plan() call. */
        PushrPlannerParameters &parameters() { return parameters_; }
        /** \brief The parameters used by the next plan() call. */
        const PushrPlannerParameters &parameters() const { return parameters_; }

        /** \brief Plans the scenario within \e ptc and the parameters' totalTimeLimit. The result always
            comes back (never throws on an infeasible or timed-out problem): see Plan::status and
            Plan::message. Thread-safe: plan() keeps no state between calls. */
        Plan plan(const Scenario &scenario, const ompl::base::PlannerTerminationCondition &ptc) const;

        /** \brief Plans the scenario within the parameters' totalTimeLimit. */
        Plan plan(const Scenario &scenario) const;

    private:
        /** Fills plan.rounds (ECBS-TA's or the given assignment, with conflicting pushes split into
            consecutive rounds) and plan.blocksOfRobot; on failure returns why in plan.message. */
        PlanningStatus assignRounds(const Scenario &scenario, const ompl::base::PlannerTerminationCondition &ptc,
                                    Plan &plan) const;
        /** Checks the finished plan against the scenario (Plan::valid) and summarises it. */
        std::string checkedSummary(const Scenario &scenario, Plan &plan) const;

        std::string name_{"PushrPlanner"};
        PushrPlannerParameters parameters_;
    };

    /** \brief The assignment the scenario itself gives, as rounds (rounds[r][i] = block or -1): format A's
        per-car lists, or for format B task j to robot j mod n in file order (the original's baselines,
        docs/original-pushr.md §1.4). */
    std::vector<std::vector<int>> givenAssignmentRounds(const Scenario &scenario);
}  // namespace ompl_pushr

#endif
