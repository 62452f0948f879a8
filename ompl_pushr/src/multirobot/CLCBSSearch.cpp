#include "ompl_pushr/multirobot/CLCBSSearch.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <ompl/util/Exception.h>

#include "detail/GroupedSearch.h"
#include "detail/PlanningContext.h"

namespace ompl_pushr
{
    CLCBSSearch::CLCBSSearch(MultiRobotProblem problem, CLCBSParameters parameters)
        : problem_(std::move(problem)), parameters_(parameters)
    {
        detail::checkProblem(problem_, "CLCBSSearch");
        const std::string invalid = parameters_.validate();
        if (!invalid.empty())
            throw ompl::Exception("CLCBSSearch", invalid);
    }

    CLCBSSearch::~CLCBSSearch() = default;

    namespace
    {
        MultiRobotSolution runOnce(const MultiRobotProblem &problem, const CLCBSParameters &parameters,
                                   const ompl::base::PlannerTerminationCondition &ptc, InfeasibilityReason &reason)
        {
            detail::PlanningContext context(problem, parameters, "CLCBSSearch");
            // Batches keep robots whose start lies on another's goal ahead of it and merge a batch that
            // finds no way through the fixed robots with its neighbour.
            return detail::runGroupedSearch(context, context.planningGroups(parameters.batchSize, true),
                                            parameters.batchSize > 0, ptc, reason);
        }
    }  // namespace

    MultiRobotSolution CLCBSSearch::solve(const ompl::base::PlannerTerminationCondition &ptc)
    {
        const auto begin = std::chrono::steady_clock::now();
        MultiRobotSolution solution = runOnce(problem_, parameters_, ptc, reason_);
        if (solution.status == PlanningStatus::Infeasible && reason_ == InfeasibilityReason::Unreachable && !ptc)
        {
            // The swept checks count a near-touch within sweepTolerance as contact, so a robot that
            // starts or must pass closer than that to an obstacle looks cut off. That is not a proof:
            // retry once with a twenty times finer tolerance before calling the problem infeasible.
            double shortest = INFINITY;
            for (const RobotModel &robot : problem_.robots)
                shortest = std::min(shortest, robot.footprint.length());
            CLCBSParameters finer = parameters_;
            finer.sweepTolerance =
                (parameters_.sweepTolerance > 0.0 ? parameters_.sweepTolerance : 0.02 * shortest) / 20.0;
            InfeasibilityReason finerReason = InfeasibilityReason::None;
            MultiRobotSolution retry = runOnce(problem_, finer, ptc, finerReason);
            if (retry.status != PlanningStatus::Infeasible)
            {
                solution = std::move(retry);
                reason_ = finerReason;
            }
        }
        solution.runtime = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
        return solution;
    }

    MultiRobotSolution CLCBSSearch::solve(double timeLimit)
    {
        return solve(ompl::base::timedPlannerTerminationCondition(timeLimit));
    }
}  // namespace ompl_pushr
