#include "ompl_pushr/multirobot/MultiRobotPlanner.h"

#include <algorithm>

#include <ompl/base/PlannerData.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Exception.h>

#include "ompl_pushr/multirobot/MultiRobotSetup.h"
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
        specs_.provingSolutionNonExistence = true;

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

    void MultiRobotPlanner::clear()
    {
        ob::Planner::clear();
        solution_ = MultiRobotSolution();
        path_.reset();
    }

    ob::PlannerStatus MultiRobotPlanner::solve(const ob::PlannerTerminationCondition &ptc)
    {
        checkValidity();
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
        const auto *checker = dynamic_cast<const MultiRobotValidityChecker *>(si_->getStateValidityChecker().get());
        parameters.footprintInflation = std::max(parameters.footprintInflation, checker->getFootprintInflation());

        InfeasibilityReason reason = InfeasibilityReason::None;
        path_.reset();
        OMPL_INFORM("%s: planning for %zu robots", getName().c_str(), problem.robots.size());
        solution_ = plan(problem, parameters, ptc, reason);

        switch (solution_.status)
        {
            case PlanningStatus::Solved:
            {
                auto path = std::make_shared<ompl::geometric::PathGeometric>(si_);
                ob::State *state = si_->allocState();
                const std::size_t steps = solution_.trajectories.front().size();
                std::vector<Pose2> poses(problem.robots.size());
                for (std::size_t k = 0; k < steps; ++k)
                {
                    for (std::size_t i = 0; i < poses.size(); ++i)
                        poses[i] = solution_.trajectories[i][k].pose;
                    space.setPoses(state, poses);
                    path->append(state);
                }
                si_->freeState(state);
                path_ = path;
                pdef_->addSolutionPath(path, false, 0.0, getName());
                OMPL_INFORM("%s: solved in %.3f s (makespan %.2f s, flowtime %.2f s, %zu conflicts)", getName().c_str(),
                            solution_.runtime, solution_.makespan, solution_.flowtime, solution_.conflicts);
                return ob::PlannerStatus::EXACT_SOLUTION;
            }
            case PlanningStatus::Timeout:
                OMPL_INFORM("%s: no solution: %s", getName().c_str(), solution_.message.c_str());
                return ob::PlannerStatus::TIMEOUT;
            case PlanningStatus::Approximate:
            case PlanningStatus::Infeasible:
                break;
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

    void MultiRobotPlanner::getPlannerData(ob::PlannerData &data) const
    {
        ob::Planner::getPlannerData(data);
        data.properties["high level expansions INTEGER"] = std::to_string(solution_.highLevelExpansions);
        data.properties["conflicts INTEGER"] = std::to_string(solution_.conflicts);
        data.properties["low level expansions INTEGER"] = std::to_string(solution_.lowLevelExpansions);
        data.properties["makespan REAL"] = std::to_string(solution_.makespan);
        data.properties["flowtime REAL"] = std::to_string(solution_.flowtime);
        data.properties["cost REAL"] = std::to_string(solution_.cost);
        if (!path_)
            return;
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
