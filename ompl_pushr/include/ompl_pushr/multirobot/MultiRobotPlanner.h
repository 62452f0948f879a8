#ifndef OMPL_PUSHR_MULTIROBOT_MULTI_ROBOT_PLANNER_H
#define OMPL_PUSHR_MULTIROBOT_MULTI_ROBOT_PLANNER_H

#include <vector>

#include <ompl/base/Planner.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/ClassForward.h>

#include "ompl_pushr/multirobot/CLCBSSearch.h"
#include "ompl_pushr/multirobot/MultiRobotProblem.h"

namespace ompl_pushr
{
    OMPL_CLASS_FORWARD(MultiRobotPlanner);

    /** \brief Common base of the OMPL planners built on CL-CBS's low level (CLCBS,
        PrioritizedPlanner): it reads the MultiRobotProblem out of the space information (a
        MultiRobotStateSpace with a MultiRobotValidityChecker) and the problem definition (a
        MultiRobotGoal), runs the search, and reports

        - one time-synchronised ompl::geometric::PathGeometric on the joint space: waypoint k has
          every robot at time k * step duration, robots that arrived wait at their goals;
        - the per-robot timed trajectories (getSolution());
        - PlannerData properties, which ompl::tools::Benchmark turns into columns: always
          "high level expansions INTEGER", "conflicts INTEGER", "low level expansions INTEGER" and
          "infeasible BOOLEAN" (1 when the search ended without a plan before the termination
          condition: an invalid start or goal, a goal unreachable on the obstacle grid, or a search
          that ran out of options); with a plan only, "makespan REAL", "flowtime REAL" and
          "cost REAL" (absent, i.e. NULL in the database, rather than 0 when unsolved).

        Statuses: EXACT_SOLUTION; TIMEOUT when the termination condition fired (also when the
        constraint tree hit its memory limit); INVALID_START / INVALID_GOAL for a colliding,
        out-of-bounds or overlapping start / goal; ABORT when the search gave up otherwise ("infeasible"
        is then 1; OMPL 1.5.2 has no "infeasible" status); UNRECOGNIZED_GOAL_TYPE for a goal that is not
        a MultiRobotGoal (such as the GoalState of setStartAndGoalStates()).

        The search checks states with the environment, footprints and inflation of the space
        information's MultiRobotValidityChecker. A checker of a class derived from it is honoured as
        well: the plan is then verified against its isValid() along every joint motion, and a plan it
        rejects is not returned (ABORT, "checker rejected BOOLEAN" 1). Any other checker is refused:
        setup() throws, naming it. PlannerSpecs are honest: directed, no approximate solutions, and no
        proof of non-existence (the low level is a weighted, node-limited search).
        With the "shortcut" parameter the plan is shortened by a MultiRobotShortcutter before it is reported
        (makespan and flowtime never rise; the properties are the shortened plan's).
        Every tunable is a declared parameter, including "robot<i>_max_steering" per robot. */
    class MultiRobotPlanner : public ompl::base::Planner
    {
    public:
        MultiRobotPlanner(const ompl::base::SpaceInformationPtr &si, const std::string &name);
        ~MultiRobotPlanner() override = default;

        /** \brief Sets the planner up; throws ompl::Exception when the state validity checker is neither a
            MultiRobotValidityChecker nor derived from one (see the class description). */
        void setup() override;

        ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;
        void clear() override;
        void getPlannerData(ompl::base::PlannerData &data) const override;

        /** \brief The last result: status, message, per-robot trajectories (pose, time, direction) and
            statistics. */
        const MultiRobotSolution &getSolution() const { return solution_; }

        /** \brief All search parameters at once. */
        const CLCBSParameters &getParameters() const { return parameters_; }
        void setParameters(const CLCBSParameters &parameters);

        /** \brief Steering limit of robot \e robot used for planning (defaults to the space's). */
        double getRobotMaxSteering(std::size_t robot) const;
        void setRobotMaxSteering(std::size_t robot, double steering);

        void setHeuristicWeight(double weight) { parameters_.heuristicWeight = weight; }
        double getHeuristicWeight() const { return parameters_.heuristicWeight; }
        void setPenaltyTurning(double penalty) { parameters_.penaltyTurning = penalty; }
        double getPenaltyTurning() const { return parameters_.penaltyTurning; }
        void setPenaltyHardTurning(double penalty) { parameters_.penaltyHardTurning = penalty; }
        double getPenaltyHardTurning() const { return parameters_.penaltyHardTurning; }
        void setPenaltyReversing(double penalty) { parameters_.penaltyReversing = penalty; }
        double getPenaltyReversing() const { return parameters_.penaltyReversing; }
        void setPenaltyDirectionChange(double penalty) { parameters_.penaltyDirectionChange = penalty; }
        double getPenaltyDirectionChange() const { return parameters_.penaltyDirectionChange; }
        void setFootprintInflation(double margin) { parameters_.footprintInflation = margin; }
        double getFootprintInflation() const { return parameters_.footprintInflation; }
        void setCheckBetweenSteps(bool check) { parameters_.checkBetweenSteps = check; }
        bool getCheckBetweenSteps() const { return parameters_.checkBetweenSteps; }
        void setAnalyticExpansionFactor(double factor) { parameters_.analyticExpansionFactor = factor; }
        double getAnalyticExpansionFactor() const { return parameters_.analyticExpansionFactor; }
        void setSteeringHeuristicRange(double radii) { parameters_.steeringHeuristicRange = radii; }
        double getSteeringHeuristicRange() const { return parameters_.steeringHeuristicRange; }
        void setSweepTolerance(double metres) { parameters_.sweepTolerance = metres; }
        double getSweepTolerance() const { return parameters_.sweepTolerance; }
        void setLowLevelNodeLimit(unsigned int nodes) { parameters_.lowLevelNodeLimit = nodes; }
        unsigned int getLowLevelNodeLimit() const { return static_cast<unsigned int>(parameters_.lowLevelNodeLimit); }
        /** \brief Whether solve() shortens the plan it found with a MultiRobotShortcutter (within the same
            termination condition) before reporting it; off by default. */
        void setShortcut(bool shortcut) { shortcut_ = shortcut; }
        bool getShortcut() const { return shortcut_; }

    protected:
        /** \brief Runs the search of the concrete planner. */
        virtual MultiRobotSolution plan(const MultiRobotProblem &problem, const CLCBSParameters &parameters,
                                        const ompl::base::PlannerTerminationCondition &ptc,
                                        InfeasibilityReason &reason) = 0;

        CLCBSParameters parameters_;
        bool shortcut_{false};
        std::vector<double> maxSteering_;
        MultiRobotSolution solution_;
        /** The joint path of the last solution (its states back getPlannerData()'s vertices). */
        std::shared_ptr<ompl::geometric::PathGeometric> path_;

    private:
        /** Why the installed state validity checker cannot be used (empty if it can). */
        std::string checkerRefusal() const;

        /** The joint path of the last solution's trajectories. */
        std::shared_ptr<ompl::geometric::PathGeometric> jointPath() const;

        /** Whether \e path passes the installed (derived) checker along every joint motion. */
        bool passesInstalledChecker(const ompl::geometric::PathGeometric &path) const;

        /** The status of an unsolved search. */
        ompl::base::PlannerStatus unsolvedStatus(InfeasibilityReason reason) const;

        /** Whether a derived checker rejected the last plan (reported only with such a checker). */
        bool checkerRejected_{false};
        bool derivedChecker_{false};
    };
}  // namespace ompl_pushr

#endif
