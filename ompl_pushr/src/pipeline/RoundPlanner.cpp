#include "ompl_pushr/pipeline/RoundPlanner.h"

#include <algorithm>
#include <chrono>
#include <optional>
#include <utility>

#include <ompl/util/Console.h>

#include "ompl_pushr/pipeline/PreGoalSelection.h"
#include "ompl_pushr/plan/PlanValidator.h"
#include "ompl_pushr/plan/TimeLimit.h"

namespace ompl_pushr
{
    namespace ob = ompl::base;

    namespace
    {
        std::vector<Pose2> startPoses(const Scenario &scenario)
        {
            std::vector<Pose2> poses;
            for (const Robot &robot : scenario.robots)
                poses.push_back(robot.start);
            return poses;
        }

        RobotModel freeModelOf(const Scenario &scenario, const PushrPlannerParameters &p)
        {
            RobotModel model;
            model.wheelbase = scenario.physics.car.wheelbase;
            model.maxSteering = p.approachSteeringLimit;
            model.allowReverse = false;
            model.footprint = Footprint::planning(scenario.physics.car);
            return model;
        }

        RobotModel backOffModelOf(const Scenario &scenario, const PushrPlannerParameters &p)
        {
            RobotModel model = freeModelOf(scenario, p);
            model.maxSteering = p.backOffSteeringLimit;
            model.allowReverse = p.backOffReverse;
            return model;
        }

        RobotModel parkingModelOf(const Scenario &scenario, const PushrPlannerParameters &p)
        {
            RobotModel model = backOffModelOf(scenario, p);
            model.allowReverse = true;
            return model;
        }
    }  // namespace

    struct RoundPlanner::Context
    {
        unsigned round;
        const std::vector<std::vector<int>> &blocksOfRobot;
        const std::vector<int> &taskOf;
        const std::vector<bool> &delivered;
        PlanAssembly &assembly;
        const ob::PlannerTerminationCondition &ptc;
        PlanningStatus &status;
        std::string &message;

        std::vector<bool> idle() const
        {
            std::vector<bool> idle(taskOf.size());
            for (std::size_t i = 0; i < taskOf.size(); ++i)
                idle[i] = taskOf[i] < 0;
            return idle;
        }

        bool carried(std::size_t block) const
        {
            return std::find(taskOf.begin(), taskOf.end(), static_cast<int>(block)) != taskOf.end();
        }
    };

    RoundPlanner::RoundPlanner(const Scenario &scenario, const PushrPlannerParameters &parameters,
                               std::string plannerName, std::vector<double> pushSteering)
        : scenario_(scenario),
          parameters_(parameters),
          name_(std::move(plannerName)),
          pushSteering_(std::move(pushSteering)),
          order_(scenario, parameters.finalStraightLength),
          freeModel_(freeModelOf(scenario, parameters)),
          backOffModel_(backOffModelOf(scenario, parameters)),
          parking_(startPoses(scenario), parkingModelOf(scenario, parameters))
    {
        base_.environment = scenario.staticEnvironment();
        base_.speed = parameters.speed;
        base_.stepDuration = parameters.planningStepDuration(scenario.scale);
    }

    bool RoundPlanner::plan(unsigned round, const std::vector<std::vector<int>> &blocksOfRobot,
                            const std::vector<int> &taskOf, const std::vector<bool> &delivered, PlanAssembly &assembly,
                            const ob::PlannerTerminationCondition &ptc, PlanningStatus &status,
                            std::string &message) const
    {
        const Context context{round, blocksOfRobot, taskOf, delivered, assembly, ptc, status, message};
        if (!approach(context) || !push(context))
            return false;
        for (std::size_t i = 0; i < taskOf.size(); ++i)
            if (taskOf[i] >= 0)
                assembly.deliver(taskOf[i], scenario_.blocks[taskOf[i]].goal);
        release(context);
        return true;
    }

    SegmentRequest RoundPlanner::request(const Context &context, SegmentKind kind, Phase phase, bool carrying) const
    {
        SegmentRequest segment;
        segment.kind = kind;
        segment.round = context.round;
        segment.phase = phase;
        segment.problem = base_;
        // Every block is an obstacle for everyone, except the ones riding on a bumper.
        const std::vector<Pose2> &blocks = context.assembly.blockPoses();
        for (std::size_t b = 0; b < blocks.size(); ++b)
            if (!(carrying && context.carried(b)))
                segment.problem.environment.boxObstacles.push_back(
                    OrientedBox::square(blocks[b], scenario_.blocks[b].size));
        segment.problem.starts = context.assembly.robotPoses();
        segment.problem.goals = segment.problem.starts;
        const std::size_t n = segment.problem.starts.size();
        segment.moving.assign(n, false);
        segment.parking.assign(n, false);
        segment.search = parameters_.clcbs;
        for (std::size_t i = 0; i < n; ++i)
        {
            RobotModel model = freeModel_;
            if (context.taskOf[i] >= 0 && carrying)
            {
                const Block &block = scenario_.blocks[context.taskOf[i]];
                model.maxSteering = pushSteering_[context.taskOf[i]];
                model.footprint = Footprint::carrying(block.size, scenario_.physics.car);
            }
            segment.problem.robots.push_back(model);
        }
        return segment;
    }

    std::vector<std::vector<OrientedBox>> RoundPlanner::reservedPlaces(const Context &context) const
    {
        const std::size_t n = context.taskOf.size();
        std::vector<std::vector<OrientedBox>> places(n);
        for (std::size_t b = 0; b < scenario_.blockCount(); ++b)
        {
            if (context.delivered[b])
                continue;
            const PushPlaces &push = order_.places(static_cast<int>(b));
            for (std::size_t k = 0; k < n; ++k)
            {
                const std::vector<int> &own = context.blocksOfRobot[k];
                if (std::find(own.begin(), own.end(), static_cast<int>(b)) != own.end())
                    continue;
                places[k].insert(places[k].end(), push.pushCorridor.begin(), push.pushCorridor.end());
                if (!context.carried(b))
                    places[k].insert(places[k].end(), push.approachCorridor.begin(), push.approachCorridor.end());
            }
        }
        return places;
    }

    bool RoundPlanner::run(const Context &context, SegmentRequest request, bool straight) const
    {
        if (!request.anyoneMoves())
            return true;
        const auto started = std::chrono::steady_clock::now();
        const std::string label = request.label();
        if (context.ptc.eval())
        {
            context.status = PlanningStatus::Timeout;
            context.message = label + ": the time limit is over";
            return false;
        }
        SegmentResult result;
        bool validated = false;
        if (straight)
        {
            result = planStraightSegment(request);
            const PlanValidationReport report =
                validatePlan(request.problem, result.trajectories, parameters_.validation);
            validated = report.valid;
            if (!validated)
                OMPL_INFORM("%s: %s: the straight stretch is not free (%s); planning it with CL-CBS", name_.c_str(),
                            label.c_str(), report.violations.empty() ? "?" : report.violations.front().c_str());
        }
        if (!validated)
        {
            const ob::PlannerTerminationCondition segmentPtc =
                ob::plannerOrTerminationCondition(context.ptc, timeLimitCondition(parameters_.segmentTimeLimit));
            result = search(request, segmentPtc);
            // A world made impossible by waiting robots: send every idle one out of the way and try again.
            if (result.status == PlanningStatus::Infeasible && !context.ptc.eval() &&
                parking_.assign(request, context.idle(), reservedPlaces(context), true) > 0)
            {
                OMPL_INFORM("%s: %s: %s; trying again with the idle robots parked elsewhere", name_.c_str(),
                            label.c_str(), result.message.c_str());
                result = search(request, segmentPtc);
            }
            if (result.status != PlanningStatus::Solved)
            {
                context.status = context.ptc.eval() ? PlanningStatus::Timeout : result.status;
                context.message = label + ": " + result.message;
                return false;
            }
        }
        OMPL_INFORM("%s: %s by %s: %.2f s long, planned in %.3f s", name_.c_str(), label.c_str(),
                    result.planner.c_str(), result.duration,
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
        context.assembly.append(std::move(request), std::move(result));
        return true;
    }

    SegmentResult RoundPlanner::search(const SegmentRequest &request, const ob::PlannerTerminationCondition &ptc) const
    {
        const SegmentResult joint = planSegmentWithCLCBS(
            request, ob::plannerOrTerminationCondition(ptc, timeLimitCondition(parameters_.firstJointSearchLimit)));
        if (joint.status != PlanningStatus::Timeout || ptc.eval())
            return joint;
        OMPL_INFORM("%s: %s: no joint plan in %.1f s; prioritized planning", name_.c_str(), request.label().c_str(),
                    parameters_.firstJointSearchLimit);
        std::string prioritizedFailure;
        for (const std::vector<std::size_t> &order : priorityOrders(request))
        {
            SegmentResult prioritized = planSegmentPrioritized(
                request, order,
                ob::plannerOrTerminationCondition(ptc, timeLimitCondition(parameters_.prioritizedTimeLimit)));
            if (prioritized.status == PlanningStatus::Solved)
                return prioritized;
            OMPL_DEBUG("%s: %s: %s", name_.c_str(), request.label().c_str(), prioritized.message.c_str());
            if (prioritizedFailure.empty())
                prioritizedFailure = prioritized.message;
            if (ptc.eval())
                break;
        }
        SegmentResult last = ptc.eval() ? joint : planSegmentWithCLCBS(request, ptc);
        if (last.status != PlanningStatus::Solved && !prioritizedFailure.empty())
            last.message += "; " + prioritizedFailure;
        return last;
    }

    bool RoundPlanner::approach(const Context &context) const
    {
        const std::size_t n = context.taskOf.size();
        const CarGeometry &car = scenario_.physics.car;
        SegmentRequest approach = request(context, SegmentKind::Approach, Phase::Approach, false);
        approach.leadingReverseIsBackOff = context.round > 0;
        std::vector<std::optional<Pose2>> contacts(n);
        for (std::size_t i = 0; i < n; ++i)
        {
            const int b = context.taskOf[i];
            if (b < 0)
                continue;
            if (context.round > 0)
                approach.problem.robots[i] = backOffModel_;
            contacts[i] = car.standoffPose(context.assembly.blockPoses()[b], scenario_.blocks[b].size);
        }
        if (context.round > 0 && parameters_.backOffReverse)
            approach.search = parameters_.clcbsBackOff;
        return runWithFinalStraights(context, std::move(approach), contacts, SegmentKind::FinalApproach, false);
    }

    bool RoundPlanner::push(const Context &context) const
    {
        const std::size_t n = context.taskOf.size();
        SegmentRequest push = request(context, SegmentKind::Push, Phase::Push, true);
        std::vector<std::optional<Pose2>> contacts(n);
        for (std::size_t i = 0; i < n; ++i)
            if (context.taskOf[i] >= 0)
            {
                const Block &block = scenario_.blocks[context.taskOf[i]];
                contacts[i] = scenario_.physics.car.contactPose(block.goal, block.size);
            }
        return runWithFinalStraights(context, std::move(push), contacts, SegmentKind::FinalPush, true);
    }

    bool RoundPlanner::runWithFinalStraights(const Context &context, SegmentRequest segment,
                                             const std::vector<std::optional<Pose2>> &contacts, SegmentKind finalKind,
                                             bool carrying) const
    {
        const std::vector<double> straights = selectPreGoals(segment, contacts, parameters_, context.ptc);
        parking_.assign(segment, context.idle(), reservedPlaces(context));
        const Phase phase = segment.phase;
        if (!run(context, std::move(segment), false))
            return false;
        SegmentRequest final = request(context, finalKind, phase, carrying);
        for (std::size_t i = 0; i < straights.size(); ++i)
            if (straights[i] > 0.0)
                final.setGoal(i, offsetAlongHeading(context.assembly.robotPoses()[i], straights[i]));
        return run(context, std::move(final), true);
    }

    void RoundPlanner::release(const Context &context) const
    {
        // The pushing cars back straight away from the blocks they delivered, so that the next segments start
        // clear of them. The delivered blocks stay covered by their pushers' carrying footprints at the start; a
        // release that is not free is skipped (the car stays on its block, and parks when in the way).
        if (parameters_.releaseDistance <= 0.0)
            return;
        SegmentRequest release = request(context, SegmentKind::Release, Phase::BackOff, true);
        for (std::size_t i = 0; i < context.taskOf.size(); ++i)
            if (context.taskOf[i] >= 0)
            {
                release.problem.robots[i].allowReverse = true;
                release.setGoal(i, offsetAlongHeading(context.assembly.robotPoses()[i], -parameters_.releaseDistance));
            }
        if (validatePlan(release.problem, planStraightSegment(release).trajectories, parameters_.validation).valid)
            run(context, std::move(release), true);
        else
            OMPL_INFORM("%s: round %u: the straight release is not free; the cars stay on their blocks", name_.c_str(),
                        context.round + 1);
    }
}  // namespace ompl_pushr
