#ifndef OMPL_PUSHR_MULTIROBOT_MULTI_ROBOT_SETUP_H
#define OMPL_PUSHR_MULTIROBOT_MULTI_ROBOT_SETUP_H

#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/ClassForward.h>

#include "ompl_pushr/multirobot/MultiRobotProblem.h"

namespace ompl_pushr
{
    OMPL_CLASS_FORWARD(MultiRobotSetup);

    /** \brief An ompl::geometric::SimpleSetup for a MultiRobotProblem: the MultiRobotStateSpace, the
        joint validity checker and motion validator, the joint start and a MultiRobotGoal. Use it with
        CLCBS or PrioritizedPlanner, or with a stock OMPL planner as a centralised baseline:

        \code
        ompl_pushr::MultiRobotSetup setup(problem);
        setup.setPlanner(ompl_pushr::allocatePlanner("CLCBS", setup.getSpaceInformation()));
        if (setup.solve(10.0) == ompl::base::PlannerStatus::EXACT_SOLUTION) ...
        \endcode

        setup() (which solve() calls) refuses, with an ompl::Exception that says what to use instead, a
        planner whose paths would not be valid on this problem (plannerRefusal(): roadmap planners on
        forward-only robots). Without a planner it uses CLCBS rather than OMPL's default choice. */
    class MultiRobotSetup : public ompl::geometric::SimpleSetup
    {
    public:
        /** \brief \e footprintInflation grows every footprint in robot-robot checks (metres); \e maxGap
            is the motion validator's largest unchecked robot displacement (0 = automatic). */
        explicit MultiRobotSetup(MultiRobotProblem problem, double footprintInflation = 0.0, double maxGap = 0.0);

        /** \brief The problem this setup was built from. */
        const MultiRobotProblem &getMultiRobotProblem() const { return problem_; }

        /** \brief SimpleSetup::setup() with CLCBS as the default planner; throws ompl::Exception when
            plannerRefusal() refuses the planner. */
        void setup() override;

    private:
        MultiRobotProblem problem_;
    };

    /** \brief The MultiRobotProblem an OMPL multi-robot setup describes: robots and timing from the
        MultiRobotStateSpace, the environment from the MultiRobotValidityChecker, the first start state
        and the MultiRobotGoal. Throws ompl::Exception (origin \e who) if a piece is missing or of
        another type. */
    MultiRobotProblem multiRobotProblemFrom(const ompl::base::SpaceInformationPtr &si,
                                            const ompl::base::ProblemDefinitionPtr &pdef, const char *who);
}  // namespace ompl_pushr

#endif
