#include "ompl_pushr/ablation/LocalControlAlgorithm.h"

#include <algorithm>
#include <exception>

#include "ompl_pushr/ablation/ManualAssignment.h"
#include "ompl_pushr/plan/TimeLimit.h"

namespace ompl_pushr
{
    LocalControlAlgorithm::LocalControlAlgorithm(std::string name, std::string label, AssignmentRule assignment)
        : name_(std::move(name)), label_(std::move(label)), assignment_(assignment)
    {
    }

    std::string LocalControlAlgorithm::description() const
    {
        return std::string(assignment_ == AssignmentRule::Optimal ? "ECBS-TA" : "manual TA") +
               " + a decentralised NH-TTC-style local controller per robot, no global plan";
    }

    PreparedAlgorithm LocalControlAlgorithm::prepare(const Scenario &scenario, const AlgorithmContext &context) const
    {
        PreparedAlgorithm prepared;
        try
        {
            const AssignmentOptions &options = context.planner.assignment;
            prepared.blocksOfRobot =
                assignment_ == AssignmentRule::Optimal
                    ? optimalAssignment(scenario, options, timeLimitCondition(context.planner.totalTimeLimit))
                    : manualAssignment(scenario, context.manualAssignment, options);
            std::size_t rounds = 1;
            for (const std::vector<int> &blocks : prepared.blocksOfRobot)
                rounds = std::max(rounds, blocks.size());

            TrialOptions trial = context.trial;
            trial.physics = scenario.physics;
            // Without a plan there is no makespan to measure a budget by: the original's 50 s per round.
            constexpr double kOriginalTimePerRound = 50.0;
            trial.timeLimit = context.timePerRound > 0.0 ? context.trialTimeLimit(rounds)
                                                         : kOriginalTimePerRound * static_cast<double>(rounds);
            const Environment environment = scenario.staticEnvironment();
            std::vector<Pose2> starts;
            for (const Robot &robot : scenario.robots)
                starts.push_back(robot.start);
            // Fails here, not in a trial, on unusable parameters.
            LocalController(context.local, scenario.physics, environment, scenario.blocks, {});
            TrialControllerFactory factory = [local = context.local, physics = scenario.physics, environment,
                                              blocks = scenario.blocks,
                                              assigned = prepared.blocksOfRobot](std::size_t robot)
            {
                return std::make_unique<LocalController>(
                    local, physics, environment, blocks,
                    robot < assigned.size() ? assigned[robot] : std::vector<int>{});
            };
            prepared.runner =
                std::make_shared<const TrialRunner>(starts, std::move(factory), scenario.blocks, environment, trial);
        }
        catch (const std::exception &e)
        {
            prepared.runner.reset();
            prepared.failure = e.what();
        }
        return prepared;
    }
}  // namespace ompl_pushr
