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
        ECBS-TA (or the scenario's given assignment) decides which robot pushes which block in which
        round. Every round is then planned as four segments, each a multi-robot problem over all robots
        (idle robots stay put):
        - Approach: CL-CBS, approach profile (phi 0.314 rad, forward only; in later rounds the back-off
          profile with reverse allowed), from the robots' poses to pre-goals finalStraightLength behind
          the contact poses;
        - FinalApproach: the straight last stretch until the bumper meets the block face (rear axle
          front + size/2 + contactGap behind the block centre, 0.45 m + gap for MuSHR);
        - Push: CL-CBS, push profile (the stable-pushing limit 0.17 rad, forward only, footprint
          including the block), to pre-goals before the goal contact poses;
        - FinalPush: the straight last stretch of the push.
        Blocks that are not carried are box obstacles for everyone in every segment. A segment starts
        for every robot only when the previous segment's makespan is over, so what is executed is
        exactly what was verified; the original let each robot start its next segment on its own
        (docs/original-pushr.md §7). Every straight segment is re-checked by validatePlan() of its problem
        (a straight segment the validator rejects is planned with CL-CBS instead), and the whole plan by
        checkPlan() against the scenario (Plan::valid).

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
        std::string name_{"PushrPlanner"};
        PushrPlannerParameters parameters_;
    };

    /** \brief The assignment the scenario itself gives, as rounds (rounds[r][i] = block or -1): format A's
        per-car lists, or for format B task j to robot j mod n in file order (the original's baselines,
        docs/original-pushr.md §1.4). */
    std::vector<std::vector<int>> givenAssignmentRounds(const Scenario &scenario);
}  // namespace ompl_pushr

#endif
