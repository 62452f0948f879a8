#include "ompl_pushr/multirobot/MultiRobotPlanner.h"

#include <algorithm>
#include <typeinfo>

#include <boost/core/demangle.hpp>
#include <ompl/base/PlannerData.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Exception.h>

#include "ompl_pushr/multirobot/MultiRobotGoal.h"
#include "ompl_pushr/multirobot/MultiRobotSetup.h"
#include "ompl_pushr/multirobot/MultiRobotShortcutter.h"
#include "ompl_pushr/multirobot/MultiRobotStateSpace.h"
#include "ompl_pushr/multirobot/MultiRobotValidityChecker.h"

namespace ob = ompl::base;

namespace ompl_pushr
{
    MultiRobotPlanner::MultiRobotPlanner(const ob::SpaceInformationPtr &si, const std::string &name)
        : ob::Planner(si, name)
    {
        const auto *space = dynamic_cast<const MultiRobotStateSpace *>(si->getStateSpace().get());
        if (space == nullptr)
            throw ompl::Exception(name, "needs a MultiRobotStateSpace (see MultiRobotSetup)");
        specs_.recognizedGoal = ob::GOAL_SAMPLEABLE_REGION;
        specs_.approximateSolutions = false;
        specs_.optimizingPaths = false;
        specs_.multithreaded = false;
        specs_.directed = true;
        // A weighted, node-limited search that gives up is no proof that no plan exists.
        specs_.provingSolutionNonExistence = false;

        for (const RobotModel &robot : space->getRobots())
            maxSteering_.push_back(robot.maxSteering);

        declareParam<double>("heuristic_weight", this, &MultiRobotPlanner::setHeuristicWeight,
                             &MultiRobotPlanner::getHeuristicWeight, "1.:0.1:5.");
        declareParam<double>("penalty_turning", this, &MultiRobotPlanner::setPenaltyTurning,
                             &MultiRobotPlanner::getPenaltyTurning, "1.:0.1:5.");
        declareParam<double>("penalty_hard_turning", this, &MultiRobotPlanner::setPenaltyHardTurning,
                             &MultiRobotPlanner::getPenaltyHardTurning, "1.:0.1:5.");
        declareParam<double>("penalty_reversing", this, &MultiRobotPlanner::setPenaltyReversing,
                             &MultiRobotPlanner::getPenaltyReversing, "1.:1.:500.");
        declareParam<double>("penalty_direction_change", this, &MultiRobotPlanner::setPenaltyDirectionChange,
                             &MultiRobotPlanner::getPenaltyDirectionChange, "1.:0.1:10.");
        declareParam<double>("footprint_inflation", this, &MultiRobotPlanner::setFootprintInflation,
                             &MultiRobotPlanner::getFootprintInflation, "0.:0.01:1.");
        declareParam<bool>("check_between_steps", this, &MultiRobotPlanner::setCheckBetweenSteps,
                           &MultiRobotPlanner::getCheckBetweenSteps, "0,1");
        declareParam<double>("analytic_expansion_factor", this, &MultiRobotPlanner::setAnalyticExpansionFactor,
                             &MultiRobotPlanner::getAnalyticExpansionFactor, "0.:0.5:20.");
        declareParam<double>("steering_heuristic_range", this, &MultiRobotPlanner::setSteeringHeuristicRange,
                             &MultiRobotPlanner::getSteeringHeuristicRange, "1.:1.:100.");
        declareParam<double>("sweep_tolerance", this, &MultiRobotPlanner::setSweepTolerance,
                             &MultiRobotPlanner::getSweepTolerance, "0.:0.005:0.5");
        declareParam<unsigned int>("low_level_node_limit", this, &MultiRobotPlanner::setLowLevelNodeLimit,
                                   &MultiRobotPlanner::getLowLevelNodeLimit, "1000:1000:100000000");
        declareParam<bool>("shortcut", this, &MultiRobotPlanner::setShortcut, &MultiRobotPlanner::getShortcut, "0,1");
        for (std::size_t i = 0; i < maxSteering_.size(); ++i)
        {
            const std::string key = "robot" + std::to_string(i) + "_max_steering";
            params_.declareParam<double>(
                key, [this, i](double steering) { setRobotMaxSteering(i, steering); },
                [this, i] { return getRobotMaxSteering(i); });
            params_[key].setRangeSuggestion("0.01:0.01:1.5");
        }
    }

    void MultiRobotPlanner::setParameters(const CLCBSParameters &parameters)
    {
        parameters_ = parameters;
    }

    double MultiRobotPlanner::getRobotMaxSteering(std::size_t robot) const
    {
        return maxSteering_.at(robot);
    }

    void MultiRobotPlanner::setRobotMaxSteering(std::size_t robot, double steering)
    {
        maxSteering_.at(robot) = steering;
    }

    std::string MultiRobotPlanner::checkerRefusal() const
    {
        const ob::StateValidityCheckerPtr &checker = si_->getStateValidityChecker();
        if (dynamic_cast<const MultiRobotValidityChecker *>(checker.get()) != nullptr)
            return "";
        const std::string type = checker ? boost::core::demangle(typeid(*checker).name()) : "none";
        return "the state validity checker is " + type + ", not a MultiRobotValidityChecker: " + getName() +
               " searches with that checker's environment and footprints. Install a MultiRobotValidityChecker "
               "(MultiRobotSetup does) or derive from it to add checks (plans are then verified against yours)";
    }

    void MultiRobotPlanner::setup()
    {
        ob::Planner::setup();
        const std::string refusal = checkerRefusal();
        if (!refusal.empty())
            throw ompl::Exception(getName(), refusal);
    }

    void MultiRobotPlanner::clear()
    {
        ob::Planner::clear();
        solution_ = MultiRobotSolution();
        path_.reset();
        checkerRejected_ = false;
    }

    std::shared_ptr<ompl::geometric::PathGeometric> MultiRobotPlanner::jointPath() const
    {
        const auto &space = *si_->getStateSpace()->as<MultiRobotStateSpace>();
        auto path = std::make_shared<ompl::geometric::PathGeometric>(si_);
        ob::State *state = si_->allocState();
        const std::size_t steps = solution_.trajectories.front().size();
        std::vector<Pose2> poses(solution_.trajectories.size());
        for (std::size_t k = 0; k < steps; ++k)
        {
            for (std::size_t i = 0; i < poses.size(); ++i)
                poses[i] = solution_.trajectories[i][k].pose;
            space.setPoses(state, poses);
            path->append(state);
        }
        si_->freeState(state);
        return path;
    }

    bool MultiRobotPlanner::passesInstalledChecker(const ompl::geometric::PathGeometric &path) const
    {
        if (!si_->isValid(path.getState(0)))
            return false;
        for (std::size_t k = 0; k + 1 < path.getStateCount(); ++k)
            if (!si_->checkMotion(path.getState(k), path.getState(k + 1)))
            {
                OMPL_WARN("%s: the installed state validity checker rejects the motion from step %zu to %zu",
                          getName().c_str(), k, k + 1);
                return false;
            }
        return true;
    }

    ob::PlannerStatus MultiRobotPlanner::unsolvedStatus(InfeasibilityReason reason) const
    {
        if (solution_.status == PlanningStatus::Timeout)
        {
            OMPL_INFORM("%s: no solution: %s", getName().c_str(), solution_.message.c_str());
            return ob::PlannerStatus::TIMEOUT;
        }
        OMPL_WARN("%s: infeasible: %s", getName().c_str(), solution_.message.c_str());
        switch (reason)
        {
            case InfeasibilityReason::InvalidStart:
                return ob::PlannerStatus::INVALID_START;
            case InfeasibilityReason::InvalidGoal:
                return ob::PlannerStatus::INVALID_GOAL;
            default:
                return ob::PlannerStatus::ABORT;
        }
    }

    ob::PlannerStatus MultiRobotPlanner::solve(const ob::PlannerTerminationCondition &ptc)
    {
        checkValidity();
        if (dynamic_cast<const MultiRobotGoal *>(pdef_->getGoal().get()) == nullptr)
        {
            OMPL_ERROR(
                "%s: unrecognized goal type: the goal must be a MultiRobotGoal (every robot at its own pose "
                "within tolerances; MultiRobotSetup installs one)",
                getName().c_str());
            return ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
        }
        const std::string refusal = checkerRefusal();
        if (!refusal.empty())
        {
            OMPL_ERROR("%s: %s", getName().c_str(), refusal.c_str());
            return ob::PlannerStatus::ABORT;
        }
        const auto &checker = static_cast<const MultiRobotValidityChecker &>(*si_->getStateValidityChecker());
        derivedChecker_ = typeid(checker) != typeid(MultiRobotValidityChecker);
        checkerRejected_ = false;

        MultiRobotProblem problem = multiRobotProblemFrom(si_, pdef_, getName().c_str());
        const auto &space = *si_->getStateSpace()->as<MultiRobotStateSpace>();
        for (std::size_t i = 0; i < problem.robots.size(); ++i)
        {
            if (maxSteering_[i] > space.getRobot(i).maxSteering)
                OMPL_WARN("%s: robot %zu plans with steering %.3f rad, above its space's %.3f rad", getName().c_str(),
                          i, maxSteering_[i], space.getRobot(i).maxSteering);
            problem.robots[i].maxSteering = maxSteering_[i];
        }
        // Plans must pass the space information's own checker, whatever margin it adds.
        CLCBSParameters parameters = parameters_;
        parameters.footprintInflation = std::max(parameters.footprintInflation, checker.getFootprintInflation());

        InfeasibilityReason reason = InfeasibilityReason::None;
        path_.reset();
        OMPL_INFORM("%s: planning for %zu robots", getName().c_str(), problem.robots.size());
        solution_ = plan(problem, parameters, ptc, reason);
        if (!solution_.solved())
            return unsolvedStatus(reason);
        if (shortcut_)
            solution_ = MultiRobotShortcutter(problem, parameters).shortcut(solution_, ptc);

        auto path = jointPath();
        if (derivedChecker_ && !passesInstalledChecker(*path))
        {
            checkerRejected_ = true;
            solution_.status = PlanningStatus::Infeasible;
            solution_.message = "the plan is collision-free in the environment, but the installed " +
                                boost::core::demangle(typeid(checker).name()) + " rejects it";
            OMPL_WARN("%s: %s", getName().c_str(), solution_.message.c_str());
            return ob::PlannerStatus::ABORT;
        }
        path_ = path;
        pdef_->addSolutionPath(path, false, 0.0, getName());
        OMPL_INFORM("%s: solved in %.3f s (makespan %.2f s, flowtime %.2f s, %zu conflicts)", getName().c_str(),
                    solution_.runtime, solution_.makespan, solution_.flowtime, solution_.conflicts);
        return ob::PlannerStatus::EXACT_SOLUTION;
    }

    void MultiRobotPlanner::getPlannerData(ob::PlannerData &data) const
    {
        ob::Planner::getPlannerData(data);
        data.properties["high level expansions INTEGER"] = std::to_string(solution_.highLevelExpansions);
        data.properties["conflicts INTEGER"] = std::to_string(solution_.conflicts);
        data.properties["low level expansions INTEGER"] = std::to_string(solution_.lowLevelExpansions);
        const bool gaveUp = solution_.status == PlanningStatus::Infeasible && !checkerRejected_;
        data.properties["infeasible BOOLEAN"] = gaveUp ? "1" : "0";
        if (derivedChecker_)
            data.properties["checker rejected BOOLEAN"] = checkerRejected_ ? "1" : "0";
        if (!path_)
            return;
        data.properties["makespan REAL"] = std::to_string(solution_.makespan);
        data.properties["flowtime REAL"] = std::to_string(solution_.flowtime);
        data.properties["cost REAL"] = std::to_string(solution_.cost);
        // The joint plan as a chain of vertices, start to goal (the states stay owned by path_).
        const std::size_t steps = path_->getStateCount();
        for (std::size_t k = 0; k < steps; ++k)
        {
            const ob::PlannerDataVertex vertex(path_->getState(k), static_cast<int>(k));
            if (k == 0)
                data.addStartVertex(vertex);
            else if (k + 1 == steps)
                data.addGoalVertex(vertex);
            else
                data.addVertex(vertex);
            if (k > 0)
                data.addEdge(k - 1, k);
        }
    }
}  // namespace ompl_pushr
