#ifndef OMPL_PUSHR_MULTIROBOT_CLCBS_SEARCH_H
#define OMPL_PUSHR_MULTIROBOT_CLCBS_SEARCH_H

#include <ompl/base/PlannerTerminationCondition.h>

#include "ompl_pushr/multirobot/CLCBSParameters.h"
#include "ompl_pushr/multirobot/MultiRobotProblem.h"

namespace ompl_pushr
{
    /** \brief Why a multi-robot search declared its problem infeasible (PlanningStatus::Infeasible). */
    enum class InfeasibilityReason
    {
        None,          ///< not infeasible
        InvalidStart,  ///< a start collides, leaves the workspace or overlaps another start
        InvalidGoal,   ///< a goal collides, leaves the workspace or overlaps another goal
        Unreachable,   ///< a goal cannot be reached (proved on the obstacle grid, or the robot's search alone ran out of states)
    };

    /** \brief The I/O-free core of CL-CBS (Wen, Liu, Li, "CL-MAPF: Multi-Agent Path Finding for
        Car-Like robots with kinematic and spatiotemporal constraints", RAS 150, 2022), as PuSHR uses it.

        Low level: hybrid A* in space-time (x, y, yaw, t) over one-step primitives (forward straight,
        left and right arcs of the robot's own turning radius, the three reverse ones when allowed,
        and a wait), with an analytic Reeds-Shepp or Dubins shot to the goal. High level: best-first
        conflict-based search on the sum of costs; the first conflict is the earliest overlap of two
        footprints; each branch forbids one robot the other's footprint for a few steps and replans
        that robot only. Optional batch mode plans groups of robots one after the other.

        Every plan is collision-free under swept checks (obstacles always; robots between steps with
        CLCBSParameters::checkBetweenSteps) that are exact, no tolerance, except between two robots
        that turn by different angles in a step (CLCBSParameters::sweepTolerance). Same input, same
        plan. */
    class CLCBSSearch
    {
    public:
        /** \brief Takes the problem and parameters; throws ompl::Exception on a malformed problem
            (no robots, size mismatch, non-finite values, non-positive speed or step) or bad parameters. */
        CLCBSSearch(MultiRobotProblem problem, CLCBSParameters parameters = {});
        ~CLCBSSearch();

        /** \brief Plans until solved, proved infeasible or \e ptc fires (checked inside both levels). */
        MultiRobotSolution solve(const ompl::base::PlannerTerminationCondition &ptc);

        /** \brief Plans with a wall-clock limit, seconds. */
        MultiRobotSolution solve(double timeLimit);

        /** \brief The reason behind the last Infeasible result. */
        InfeasibilityReason infeasibilityReason() const { return reason_; }

        /** \brief The problem being solved. */
        const MultiRobotProblem &problem() const { return problem_; }

        /** \brief The parameters in use. */
        const CLCBSParameters &parameters() const { return parameters_; }

    private:
        MultiRobotProblem problem_;
        CLCBSParameters parameters_;
        InfeasibilityReason reason_{InfeasibilityReason::None};
    };
}  // namespace ompl_pushr

#endif
