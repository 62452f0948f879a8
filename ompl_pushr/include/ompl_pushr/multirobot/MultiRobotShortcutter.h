#ifndef OMPL_PUSHR_MULTIROBOT_MULTI_ROBOT_SHORTCUTTER_H
#define OMPL_PUSHR_MULTIROBOT_MULTI_ROBOT_SHORTCUTTER_H

#include <cstddef>
#include <memory>
#include <string>

#include <ompl/base/PlannerTerminationCondition.h>

#include "ompl_pushr/multirobot/CLCBSParameters.h"
#include "ompl_pushr/multirobot/MultiRobotProblem.h"

namespace ompl_pushr
{
    /** \brief What the last MultiRobotShortcutter::shortcut() call did. */
    struct ShortcutStatistics
    {
        std::size_t attempts{0};     ///< steering curves computed (each a candidate shortcut)
        std::size_t accepted{0};     ///< shortcuts kept
        std::size_t stepsSaved{0};   ///< time steps saved over all robots (flowtime before - after, in steps)
        double makespanBefore{0.0};  ///< s
        double makespanAfter{0.0};   ///< s
        double flowtimeBefore{0.0};  ///< s
        double flowtimeAfter{0.0};   ///< s
        double runtime{0.0};         ///< s of wall clock, the final validation included
        /** \brief The plan validator rejected the shortened plan and the input was returned (never
            expected: every candidate passes the search's exact swept checks). */
        bool reverted{false};
        /** \brief Why nothing was tried ("" when the pass ran): the input is not a solved plan on the
            searches' time grid. */
        std::string skipped;
    };

    /** \brief Shortens the timed plans of CLCBSSearch and PrioritizedSearch (and of the OMPL planners built
        on them) after the search, without leaving the searches' guarantees.

        Per robot, latest arrival first (ties by index), and in fixed order along its path (start step a
        ascending, end step b descending), it replaces the stretch from step a to step b by the robot's
        steering curve between the two poses (Reeds-Shepp with reverse, Dubins without: the curve the
        analytic shot of the low level drives), split into steps of at most one step length with whole
        curve pieces each, exactly as the shot is; a Reeds-Shepp curve with a reverse piece is followed by
        the Dubins curve between the same poses. A candidate is tried only if those steps are fewer
        than b - a; the rest of the path then runs that many steps earlier (re-timed), or, if that
        collides, with waits at pose b inserted to give back some of the gain (never all of it). It is
        kept only if the new steps clear the obstacles and bounds and the whole re-timed remainder,
        parking at the goal included, clears every other robot at every instant, under the low level's
        exact swept checks with its margins (CLCBSParameters::footprintInflation plus 0.5 mm a robot,
        0.2 mm to obstacles), whatever CLCBSParameters::checkBetweenSteps says. From each start step the
        candidate that saves most is kept (the longest of equals), before the next start step. Other robots
        are never changed by a robot's shortcut, so no robot arrives later and makespan and flowtime never
        rise; every accepted shortcut lowers the flowtime by at least one step. By default (setKeepCost())
        a shortcut must not raise the robot's search cost either (the curve's reverse pieces and gear
        changes pay CLCBSParameters' penalties), so the plan gets no worse in any statistic it reports.

        The shortened plan is finally re-checked with validatePlan() (the independent continuous plan
        validator); should it fail, the input is returned unchanged (ShortcutStatistics::reverted).
        Deterministic: no randomness, the same input gives the same plan. Bounded by the termination
        condition (checked between candidates) and by the maximum number of attempts; a pass over all
        robots is repeated while it shortens something, at most the maximum number of passes. */
    class MultiRobotShortcutter
    {
    public:
        /** \brief Shortcuts plans of \e problem searched with \e parameters (their penalties price the new
            steps in MultiRobotSolution::cost, their inflation is kept between robots); throws
            ompl::Exception on a malformed problem or bad parameters. */
        MultiRobotShortcutter(MultiRobotProblem problem, CLCBSParameters parameters = {});
        ~MultiRobotShortcutter();

        /** \brief The shortened \e solution: trajectories (every point in Phase::Wait, as the searches write
            them), makespan, flowtime and cost updated, the search statistics and runtime kept. A solution that
            is not solved, or whose trajectories are not on the searches' grid (one point per step duration, each
            step one arc, straight or wait), is returned as it is (ShortcutStatistics::skipped says why). */
        MultiRobotSolution shortcut(const MultiRobotSolution &solution,
                                    const ompl::base::PlannerTerminationCondition &ptc);

        /** \brief The same with a wall-clock limit, seconds. */
        MultiRobotSolution shortcut(const MultiRobotSolution &solution, double timeLimit);

        /** \brief Candidate shortcuts (steering curves) tried at most per call; 0 = no limit. */
        void setMaxAttempts(std::size_t attempts) { maxAttempts_ = attempts; }
        std::size_t getMaxAttempts() const { return maxAttempts_; }

        /** \brief Passes over all robots at most per call (at least 1). */
        void setMaxPasses(unsigned passes) { maxPasses_ = passes; }
        unsigned getMaxPasses() const { return maxPasses_; }

        /** \brief Whether a shortcut must also keep each robot's search cost (CLCBSParameters' penalties on
            turning, reversing and gear changes; a wait costs a step length) from rising. */
        void setKeepCost(bool keep) { keepCost_ = keep; }
        bool getKeepCost() const { return keepCost_; }

        /** \brief What the last call did. */
        const ShortcutStatistics &getStatistics() const { return statistics_; }

        const MultiRobotProblem &problem() const { return problem_; }

    private:
        class Pass;

        MultiRobotProblem problem_;
        CLCBSParameters parameters_;
        std::size_t maxAttempts_{200000};
        unsigned maxPasses_{3};
        bool keepCost_{true};
        ShortcutStatistics statistics_;
    };
}  // namespace ompl_pushr

#endif
