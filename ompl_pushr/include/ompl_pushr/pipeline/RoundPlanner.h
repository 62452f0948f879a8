#ifndef OMPL_PUSHR_PIPELINE_ROUND_PLANNER_H
#define OMPL_PUSHR_PIPELINE_ROUND_PLANNER_H

#include <optional>
#include <string>
#include <vector>

#include <ompl/base/PlannerTerminationCondition.h>

#include "ompl_pushr/pipeline/Parking.h"
#include "ompl_pushr/pipeline/PlanAssembly.h"
#include "ompl_pushr/pipeline/PushOrder.h"
#include "ompl_pushr/pipeline/PushrPlannerParameters.h"

namespace ompl_pushr
{
    /** \brief Plans one round of PushrPlanner as its segments, appended to a PlanAssembly:
        - Approach: CL-CBS to the pre-goals behind the blocks (the back-off profile after the first round);
        - FinalApproach: the straight stretch until the bumper stands CarGeometry::pushStandoff() short of
          the block;
        - Push: CL-CBS with the blocks on the bumpers to the pre-goals before their goals;
        - FinalPush: the straight stretch onto the goals;
        - Release: the pushers back straight away from the blocks they delivered.
        Blocks that are not carried are box obstacles for everyone. In every CL-CBS segment the robots
        without a task that stand in the way leave it (Parking). A straight segment the validator rejects is
        planned with CL-CBS instead. */
    class RoundPlanner
    {
    public:
        /** \brief \e pushSteering[b]: the steering limit block b is pushed with. */
        RoundPlanner(const Scenario &scenario, const PushrPlannerParameters &parameters, std::string plannerName,
                     std::vector<double> pushSteering);

        /** \brief Plans round \e round (taskOf[i]: robot i's block or -1) within \e ptc. On failure returns
            false with \e status and \e message (naming the segment) set. */
        /** \e blocksOfRobot: every robot's blocks in all rounds; \e delivered[b]: block b was delivered in an
            earlier round. */
        bool plan(unsigned round, const std::vector<std::vector<int>> &blocksOfRobot, const std::vector<int> &taskOf,
                  const std::vector<bool> &delivered, PlanAssembly &assembly,
                  const ompl::base::PlannerTerminationCondition &ptc, PlanningStatus &status,
                  std::string &message) const;

    private:
        struct Context;

        SegmentRequest request(const Context &context, SegmentKind kind, Phase phase, bool carrying) const;
        bool run(const Context &context, SegmentRequest request, bool straight) const;
        /** CL-CBS for a while, prioritized planning in a few orders, then CL-CBS for the rest of \e ptc. */
        SegmentResult search(const SegmentRequest &request, const ompl::base::PlannerTerminationCondition &ptc) const;
        bool approach(const Context &context) const;
        /** Picks the pre-goals \e contacts less their final straights (selectPreGoals()), parks the idle robots,
            runs \e segment to the pre-goals and then the straights (a segment of \e finalKind) to the contacts. */
        bool runWithFinalStraights(const Context &context, SegmentRequest segment,
                                   const std::vector<std::optional<Pose2>> &contacts, SegmentKind finalKind,
                                   bool carrying) const;
        bool push(const Context &context) const;
        void release(const Context &context) const;
        /** For each robot, the places the other robots' pending pushes still need (the straight stretches
            of PushPlaces), where it may not park. */
        std::vector<std::vector<OrientedBox>> reservedPlaces(const Context &context) const;

        const Scenario &scenario_;
        const PushrPlannerParameters &parameters_;
        std::string name_;
        std::vector<double> pushSteering_;
        PushOrder order_;
        MultiRobotProblem base_;
        RobotModel freeModel_;
        RobotModel backOffModel_;
        Parking parking_;
    };
}  // namespace ompl_pushr

#endif
