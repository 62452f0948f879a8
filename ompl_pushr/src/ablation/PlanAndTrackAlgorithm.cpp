#include "ompl_pushr/ablation/PlanAndTrackAlgorithm.h"

#include <algorithm>
#include <exception>

#include "ompl_pushr/ablation/ManualAssignment.h"
#include "ompl_pushr/pipeline/PushrPlanner.h"

namespace ompl_pushr
{
    PlanAndTrackAlgorithm::PlanAndTrackAlgorithm(std::string name, std::string label, AssignmentRule assignment,
                                                 bool interRobotAvoidance)
        : name_(std::move(name)),
          label_(std::move(label)),
          assignment_(assignment),
          interRobotAvoidance_(interRobotAvoidance)
    {
    }

    std::string PlanAndTrackAlgorithm::description() const
    {
        return std::string(assignment_ == AssignmentRule::Optimal ? "ECBS-TA" : "manual TA") + " + CL-CBS + MPC" +
               (interRobotAvoidance_ ? "" : " without inter-robot avoidance (a_col = 0)");
    }

    MPCParameters PlanAndTrackAlgorithm::mpcParameters(const AlgorithmContext &context) const
    {
        MPCParameters parameters = context.trial.mpc;
        if (!interRobotAvoidance_)
            parameters.disableInterRobotAvoidance();
        return parameters;
    }

    PreparedAlgorithm PlanAndTrackAlgorithm::prepare(const Scenario &scenario, const AlgorithmContext &context) const
    {
        PreparedAlgorithm prepared;
        try
        {
            Scenario planned = scenario;
            PushrPlannerParameters parameters = context.planner;
            std::string key = scenario.sourcePath + "|" + scenario.name + "|";
            if (assignment_ == AssignmentRule::Optimal)
                key += "ecbs-ta";
            else
            {
                key += toString(context.manualAssignment);
                planned.givenAssignment = manualAssignment(scenario, context.manualAssignment, parameters.assignment);
                parameters.useGivenAssignment = true;
            }
            const auto makePlan = [&] { return PushrPlanner(parameters).plan(planned); };
            prepared.plan =
                context.plans ? context.plans->get(key, makePlan) : std::make_shared<const Plan>(makePlan());
            const Plan &plan = *prepared.plan;
            prepared.blocksOfRobot = plan.blocksOfRobot;
            if (!plan.solved())
            {
                prepared.failure = std::string("planning ") + toString(plan.status) + ": " + plan.message;
                return prepared;
            }
            if (!plan.valid)
            {
                prepared.failure = "the plan fails validation" +
                                   (plan.violations.empty() ? std::string() : ": " + plan.violations.front());
                return prepared;
            }
            TrialOptions options = context.trial;
            options.physics = scenario.physics;
            options.mpc = mpcParameters(context);
            if (context.timePerRound > 0.0)
            {
                std::size_t rounds = 1;
                for (const std::vector<int> &blocks : plan.blocksOfRobot)
                    rounds = std::max(rounds, blocks.size());
                options.timeLimit = context.trialTimeLimit(rounds);
            }
            prepared.runner = std::make_shared<const TrialRunner>(plan.trajectories, scenario.blocks,
                                                                  scenario.staticEnvironment(), options);
        }
        catch (const std::exception &e)
        {
            prepared.runner.reset();
            prepared.failure = e.what();
        }
        return prepared;
    }
}  // namespace ompl_pushr
