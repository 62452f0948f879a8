#include "ompl_pushr/multirobot/MultiRobotSetup.h"

#include <ompl/util/Exception.h>

#include "ompl_pushr/multirobot/CLCBS.h"
#include "ompl_pushr/multirobot/MultiRobotGoal.h"
#include "ompl_pushr/multirobot/MultiRobotMotionValidator.h"
#include "ompl_pushr/multirobot/MultiRobotPathLengthObjective.h"
#include "ompl_pushr/multirobot/MultiRobotStateSpace.h"
#include "ompl_pushr/multirobot/MultiRobotValidityChecker.h"
#include "ompl_pushr/multirobot/PlannerRegistry.h"

namespace ob = ompl::base;

namespace ompl_pushr
{
    MultiRobotSetup::MultiRobotSetup(MultiRobotProblem problem, double footprintInflation, double maxGap)
        : ompl::geometric::SimpleSetup(std::make_shared<MultiRobotStateSpace>(problem)), problem_(std::move(problem))
    {
        setStateValidityChecker(
            std::make_shared<MultiRobotValidityChecker>(si_, problem_.environment, footprintInflation));
        // Set before SpaceInformation::setup(), which would otherwise install a DiscreteMotionValidator.
        si_->setMotionValidator(std::make_shared<MultiRobotMotionValidator>(si_, maxGap));
        const auto &space = *si_->getStateSpace()->as<MultiRobotStateSpace>();
        ob::ScopedState<> start(si_);
        space.setPoses(start.get(), problem_.starts);
        setStartState(start);
        setGoal(std::make_shared<MultiRobotGoal>(si_, problem_.goals, problem_.goalPositionTolerance,
                                                 problem_.goalYawTolerance));
        setOptimizationObjective(std::make_shared<MultiRobotPathLengthObjective>(si_));
    }

    void MultiRobotSetup::setup()
    {
        if (!planner_)
            planner_ = pa_ ? pa_(si_) : std::make_shared<CLCBS>(si_);
        const std::string refusal = plannerRefusal(*planner_, getGoal().get());
        if (!refusal.empty())
            throw ompl::Exception("MultiRobotSetup", refusal);
        ompl::geometric::SimpleSetup::setup();
    }

    MultiRobotProblem multiRobotProblemFrom(const ob::SpaceInformationPtr &si, const ob::ProblemDefinitionPtr &pdef,
                                            const char *who)
    {
        const auto *space = dynamic_cast<const MultiRobotStateSpace *>(si->getStateSpace().get());
        if (space == nullptr)
            throw ompl::Exception(who, "the state space must be a MultiRobotStateSpace");
        const auto *checker = dynamic_cast<const MultiRobotValidityChecker *>(si->getStateValidityChecker().get());
        if (checker == nullptr)
            throw ompl::Exception(who, "the state validity checker must be a MultiRobotValidityChecker");
        if (!pdef || pdef->getStartStateCount() == 0)
            throw ompl::Exception(who, "no start state");
        const auto *goal = dynamic_cast<const MultiRobotGoal *>(pdef->getGoal().get());
        if (goal == nullptr)
            throw ompl::Exception(who, "the goal must be a MultiRobotGoal");
        if (pdef->getStartStateCount() > 1)
            OMPL_WARN("%s: %u start states given; planning from the first", who, pdef->getStartStateCount());

        MultiRobotProblem problem;
        problem.environment = checker->getEnvironment();
        problem.robots = space->getRobots();
        problem.starts = space->getPoses(pdef->getStartState(0));
        problem.goals = goal->getGoalPoses();
        problem.speed = space->getSpeed();
        problem.stepDuration = space->getStepDuration();
        problem.goalPositionTolerance = goal->getPositionTolerance();
        problem.goalYawTolerance = goal->getYawTolerance();
        return problem;
    }
}  // namespace ompl_pushr
