#include "ompl_pushr/pipeline/PushrPlanner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <utility>

#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>

#include "ompl_pushr/assignment/ScenarioAssignment.h"
#include "ompl_pushr/multirobot/CLCBSSearch.h"
#include "ompl_pushr/pipeline/PendingBlocks.h"
#include "ompl_pushr/plan/TimeLimit.h"
#include "ompl_pushr/plan/PlanChecker.h"

namespace ompl_pushr
{
    namespace
    {
        namespace ob = ompl::base;
        using Clock = std::chrono::steady_clock;

        // Times on the plan clock are sums of step durations; points closer than this are one instant.
        constexpr double kSameInstant = 1e-9;
        // A push steering below this (a turning radius above 29 m) cannot line a block up with its goal.
        constexpr double kMinPushSteering = 0.01;

        double secondsSince(Clock::time_point start)
        {
            return std::chrono::duration<double>(Clock::now() - start).count();
        }

        bool samePose(const Pose2 &a, const Pose2 &b)
        {
            return distanceXY(a, b) < 1e-9 && std::fabs(angleDifference(a.yaw, b.yaw)) < 1e-9;
        }

        /** What one segment needs besides its problem: who moves, and how their motion is labelled. */
        struct SegmentRequest
        {
            SegmentKind kind{SegmentKind::Approach};
            unsigned round{0};
            MultiRobotProblem problem;
            std::vector<bool> moving;
            Phase phase{Phase::Approach};
            /** Label a reverse run the robots start with as BackOff (approaches of later rounds). */
            bool leadingReverseIsBackOff{false};
            /** The CL-CBS parameters, if the segment needs a search. */
            CLCBSParameters search;
        };

        struct SegmentResult
        {
            PlanningStatus status{PlanningStatus::Solved};
            std::string message;
            std::string planner;
            std::vector<Trajectory> trajectories;  // segment-local time, one per robot
            double duration{0.0};
        };

        std::string describe(const SegmentRequest &request)
        {
            return "round " + std::to_string(request.round + 1) + " " + toString(request.kind);
        }

        /** A robot that waits at \e pose for the whole segment. */
        Trajectory waitingTrajectory(const Pose2 &pose, double duration)
        {
            Trajectory trajectory{{0.0, pose, Direction::Stopped, Phase::Wait}};
            if (duration > kSameInstant)
                trajectory.push_back({duration, pose, Direction::Stopped, Phase::Wait});
            return trajectory;
        }

        /** Extends a trajectory with a wait at its last pose until \e duration. */
        void padTo(Trajectory &trajectory, double duration)
        {
            if (trajectory.empty() || trajectory.back().time >= duration - kSameInstant)
                return;
            trajectory.back().direction = Direction::Stopped;
            TrajectoryPoint last = trajectory.back();
            last.time = duration;
            trajectory.push_back(last);
        }

        /** The straight drive of every moving robot from its start to its goal, forwards or (when the goal
            lies behind) in reverse, in steps of the problem's step length (the last one shorter), all at the
            same speed and starting together. */
        SegmentResult straightSegment(const SegmentRequest &request)
        {
            const MultiRobotProblem &problem = request.problem;
            SegmentResult result;
            result.planner = "straight";
            for (std::size_t i = 0; i < problem.robotCount(); ++i)
                if (request.moving[i])
                    result.duration =
                        std::max(result.duration, distanceXY(problem.starts[i], problem.goals[i]) / problem.speed);
            for (std::size_t i = 0; i < problem.robotCount(); ++i)
            {
                if (!request.moving[i])
                {
                    result.trajectories.push_back(waitingTrajectory(problem.starts[i], result.duration));
                    continue;
                }
                const Pose2 &start = problem.starts[i];
                const double length = distanceXY(start, problem.goals[i]);
                const bool reverse = std::cos(start.yaw) * (problem.goals[i].x - start.x) +
                                         std::sin(start.yaw) * (problem.goals[i].y - start.y) <
                                     0.0;
                const Direction gear = reverse ? Direction::Reverse : Direction::Forward;
                Trajectory trajectory;
                for (double travelled = 0.0; travelled < length - 1e-9; travelled += problem.stepLength())
                    trajectory.push_back({travelled / problem.speed,
                                          offsetAlongHeading(start, reverse ? -travelled : travelled), gear,
                                          Phase::Wait});
                trajectory.push_back({length / problem.speed, problem.goals[i], Direction::Stopped, Phase::Wait});
                padTo(trajectory, result.duration);
                result.trajectories.push_back(std::move(trajectory));
            }
            return result;
        }

        /** CL-CBS over the moving robots; the others are box obstacles of their footprint (they stay put)
            and get a waiting trajectory. */
        SegmentResult clcbsSegment(const SegmentRequest &request, const CLCBSParameters &parameters,
                                   const ob::PlannerTerminationCondition &ptc)
        {
            const MultiRobotProblem &problem = request.problem;
            MultiRobotProblem moving = problem;
            moving.robots.clear();
            moving.starts.clear();
            moving.goals.clear();
            std::vector<std::size_t> movingIndex;
            for (std::size_t i = 0; i < problem.robotCount(); ++i)
            {
                if (request.moving[i])
                {
                    movingIndex.push_back(i);
                    moving.robots.push_back(problem.robots[i]);
                    moving.starts.push_back(problem.starts[i]);
                    moving.goals.push_back(problem.goals[i]);
                }
                else
                    moving.environment.boxObstacles.push_back(problem.robots[i].footprint.at(problem.starts[i]));
            }

            SegmentResult result;
            result.planner = "CL-CBS";
            MultiRobotSolution solution;
            try
            {
                CLCBSSearch search(std::move(moving), parameters);
                solution = search.solve(ptc);
            }
            catch (const ompl::Exception &e)
            {
                result.status = PlanningStatus::Infeasible;
                result.message = std::string("CL-CBS rejects the segment: ") + e.what();
                return result;
            }
            if (!solution.solved())
            {
                result.status =
                    solution.status == PlanningStatus::Approximate ? PlanningStatus::Timeout : solution.status;
                result.message = std::string("CL-CBS ") + toString(solution.status) +
                                 (solution.message.empty() ? std::string() : ": " + solution.message);
                return result;
            }
            if (solution.trajectories.size() != movingIndex.size())
            {
                result.status = PlanningStatus::Infeasible;
                result.message = "CL-CBS returned " + std::to_string(solution.trajectories.size()) +
                                 " trajectories for " + std::to_string(movingIndex.size()) + " robots";
                return result;
            }
            for (const Trajectory &trajectory : solution.trajectories)
                if (!trajectory.empty())
                    result.duration = std::max(result.duration, trajectory.back().time);
            result.trajectories.resize(problem.robotCount());
            for (std::size_t i = 0; i < problem.robotCount(); ++i)
                if (!request.moving[i])
                    result.trajectories[i] = waitingTrajectory(problem.starts[i], result.duration);
            for (std::size_t k = 0; k < movingIndex.size(); ++k)
            {
                Trajectory &trajectory = result.trajectories[movingIndex[k]];
                trajectory = std::move(solution.trajectories[k]);
                padTo(trajectory, result.duration);
            }
            return result;
        }

        /** Phases by what each robot does: the segment's phase while it still has motion ahead (waits
            in between included), Wait once it has arrived; with \e leadingReverseIsBackOff, BackOff for a
            reverse run the robot starts with (leaving the block it delivered). */
        void labelPhases(Trajectory &trajectory, Phase phase, bool leadingReverseIsBackOff)
        {
            std::size_t firstMotion = trajectory.size();
            std::size_t lastMotion = trajectory.size();
            for (std::size_t j = 0; j < trajectory.size(); ++j)
                if (trajectory[j].direction != Direction::Stopped)
                {
                    firstMotion = std::min(firstMotion, j);
                    lastMotion = j;
                }
            std::size_t backOffEnd = 0;  // one past the last BackOff point
            if (leadingReverseIsBackOff && firstMotion < trajectory.size() &&
                trajectory[firstMotion].direction == Direction::Reverse)
            {
                backOffEnd = firstMotion;
                while (backOffEnd < trajectory.size() && trajectory[backOffEnd].direction == Direction::Reverse)
                    ++backOffEnd;
            }
            for (std::size_t j = 0; j < trajectory.size(); ++j)
            {
                if (lastMotion == trajectory.size() || j > lastMotion)
                    trajectory[j].phase = Phase::Wait;
                else if (j >= firstMotion && j < backOffEnd)
                    trajectory[j].phase = Phase::BackOff;
                else
                    trajectory[j].phase = phase;
            }
        }

        bool validRounds(const std::vector<std::vector<int>> &rounds, std::size_t robots, std::size_t blocks,
                         std::string &problem)
        {
            std::vector<int> seen(blocks, 0);
            for (std::size_t r = 0; r < rounds.size(); ++r)
            {
                if (rounds[r].size() != robots)
                {
                    problem = "round " + std::to_string(r + 1) + " lists " + std::to_string(rounds[r].size()) +
                              " robots instead of " + std::to_string(robots);
                    return false;
                }
                for (int block : rounds[r])
                {
                    if (block < 0)
                        continue;
                    if (static_cast<std::size_t>(block) >= blocks)
                    {
                        problem = "round " + std::to_string(r + 1) + " names block " + std::to_string(block) + " of " +
                                  std::to_string(blocks);
                        return false;
                    }
                    ++seen[block];
                }
            }
            for (std::size_t b = 0; b < blocks; ++b)
                if (seen[b] != 1)
                {
                    problem = "block " + std::to_string(b) + " is assigned " + std::to_string(seen[b]) + " times";
                    return false;
                }
            return true;
        }
        void setGoal(SegmentRequest &segment, std::size_t i, const Pose2 &goal)
        {
            segment.problem.goals[i] = goal;
            segment.moving[i] = !samePose(goal, segment.problem.starts[i]);
        }

        /** How long robot \e i alone needs to reach \e goal in the segment's world (the robots that stay
            put are obstacles, the moving ones ignored); infinity if it cannot. */
        double soloDuration(const SegmentRequest &request, std::size_t i, const Pose2 &goal,
                            const CLCBSParameters &parameters, const ob::PlannerTerminationCondition &ptc)
        {
            const MultiRobotProblem &problem = request.problem;
            MultiRobotProblem solo = problem;
            solo.robots = {problem.robots[i]};
            solo.starts = {problem.starts[i]};
            solo.goals = {goal};
            for (std::size_t k = 0; k < problem.robotCount(); ++k)
                if (k != i && !request.moving[k])
                    solo.environment.boxObstacles.push_back(problem.robots[k].footprint.at(problem.starts[k]));
            try
            {
                CLCBSSearch search(std::move(solo), parameters);
                const MultiRobotSolution solution = search.solve(ptc);
                return solution.solved() ? solution.makespan : std::numeric_limits<double>::infinity();
            }
            catch (const ompl::Exception &)
            {
                return std::numeric_limits<double>::infinity();
            }
        }

        /** Sets the goals of a CL-CBS segment to pre-goals behind \e contacts (the poses where the straight
            final stretch ends) and returns each robot's straight length. The paper-faithful 0.5 m straight
            can force a pushing car (turning radius 1.69 m) into a loop or make the goal unreachable for
            the lattice search when the goal hugs a wall (ex5, ex6); so every robot alone tries the lengths
            from finalStraightLength down in steps of finalStraightStep, and keeps the longest whose solo
            duration (search plus straight) is within straightSlack of the fastest. */
        std::vector<double> selectPreGoals(SegmentRequest &request, const std::vector<std::optional<Pose2>> &contacts,
                                           const PushrPlannerParameters &p, const CLCBSParameters &parameters,
                                           const ob::PlannerTerminationCondition &ptc)
        {
            const std::size_t n = request.problem.robotCount();
            std::vector<double> lengths(n, 0.0);
            for (std::size_t i = 0; i < n; ++i)
                if (contacts[i])
                    setGoal(request, i, *contacts[i]);
            if (p.finalStraightLength <= 0.0)
                return lengths;

            std::vector<double> candidates;
            for (double length = p.finalStraightLength; length > p.minFinalStraightLength - 1e-9;
                 length -= std::max(p.finalStraightStep, 1e-3))
                candidates.push_back(length);
            for (std::size_t i = 0; i < n; ++i)
            {
                if (!contacts[i])
                    continue;
                lengths[i] = candidates.front();
                if (candidates.size() == 1)
                    continue;
                std::vector<double> durations;
                for (double length : candidates)
                {
                    const ob::PlannerTerminationCondition soloPtc =
                        ob::plannerOrTerminationCondition(ptc, timeLimitCondition(p.soloTimeLimit));
                    durations.push_back(
                        soloDuration(request, i, offsetAlongHeading(*contacts[i], -length), parameters, soloPtc) +
                        length / request.problem.speed);
                    // The longest straight that is already as fast as a straight line allows needs no rivals.
                    if (durations.size() == 1 && std::isfinite(durations.front()) &&
                        durations.front() <=
                            distanceXY(request.problem.starts[i], *contacts[i]) / request.problem.speed +
                                p.straightSlack)
                        break;
                }
                const double fastest = *std::min_element(durations.begin(), durations.end());
                if (!std::isfinite(fastest))
                    continue;  // the joint search will report why
                for (std::size_t c = 0; c < durations.size(); ++c)
                    if (durations[c] <= fastest + p.straightSlack)
                    {
                        lengths[i] = candidates[c];
                        break;
                    }
            }
            for (std::size_t i = 0; i < n; ++i)
                if (contacts[i])
                    setGoal(request, i, offsetAlongHeading(*contacts[i], -lengths[i]));
            return lengths;
        }
    }  // namespace

    std::vector<std::vector<int>> givenAssignmentRounds(const Scenario &scenario)
    {
        const std::size_t n = scenario.robotCount();
        std::vector<std::vector<int>> blocksOfRobot(n);
        if (scenario.givenAssignment)
            blocksOfRobot = *scenario.givenAssignment;
        else if (n > 0)
            for (std::size_t j = 0; j < scenario.blockCount(); ++j)
                blocksOfRobot[j % n].push_back(static_cast<int>(j));
        blocksOfRobot.resize(n);
        std::size_t roundCount = 0;
        for (const auto &blocks : blocksOfRobot)
            roundCount = std::max(roundCount, blocks.size());
        std::vector<std::vector<int>> rounds(roundCount, std::vector<int>(n, -1));
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t r = 0; r < blocksOfRobot[i].size(); ++r)
                rounds[r][i] = blocksOfRobot[i][r];
        return rounds;
    }

    PushrPlanner::PushrPlanner(PushrPlannerParameters parameters) : parameters_(std::move(parameters)) {}

    Plan PushrPlanner::plan(const Scenario &scenario) const
    {
        return plan(scenario, ob::plannerNonTerminatingCondition());
    }

    Plan PushrPlanner::plan(const Scenario &scenario, const ob::PlannerTerminationCondition &ptc) const
    {
        // Blocks that start on their goals are done: plan the others around them.
        if (const PendingScenario pending = pendingBlocks(scenario); !pending.delivered.empty())
            return pending.scenario.blocks.empty() ? nothingToMovePlan(scenario)
                                                   : withOriginalBlocks(plan(pending.scenario, ptc), pending);
        const Clock::time_point started = Clock::now();
        const PushrPlannerParameters &p = parameters_;
        const ob::PlannerTerminationCondition total =
            ob::plannerOrTerminationCondition(ptc, timeLimitCondition(p.totalTimeLimit));
        const std::size_t n = scenario.robotCount();

        Plan plan;
        plan.scenarioName = scenario.name;
        plan.status = PlanningStatus::Infeasible;
        auto finish = [&](PlanningStatus status, std::string message) -> Plan
        {
            plan.status = status;
            plan.message = std::move(message);
            plan.planningTime = secondsSince(started);
            if (plan.status != PlanningStatus::Solved)
                OMPL_WARN("%s: %s: %s", name_.c_str(), scenario.name.c_str(), plan.message.c_str());
            return std::move(plan);
        };
        if (n == 0)
            return finish(PlanningStatus::Infeasible, "the scenario has no robots");

        // Task assignment.
        if (total.eval())
            return finish(PlanningStatus::Timeout, "the time limit was over before the task assignment");
        const Clock::time_point assignmentStarted = Clock::now();
        if (p.useGivenAssignment)
        {
            plan.assignmentSource = "given";
            plan.rounds = givenAssignmentRounds(scenario);
        }
        else
        {
            plan.assignmentSource = "ecbs-ta";
            const ScenarioAssignment assignment = assignScenario(scenario, p.assignment, total);
            if (assignment.status != PlanningStatus::Solved)
            {
                plan.assignmentTime = secondsSince(assignmentStarted);
                return finish(
                    assignment.status == PlanningStatus::Approximate ? PlanningStatus::Timeout : assignment.status,
                    std::string("task assignment ") + toString(assignment.status) +
                        (assignment.message.empty() ? std::string() : ": " + assignment.message));
            }
            for (const AssignmentRound &round : assignment.rounds)
                plan.rounds.push_back(round.taskOfRobot);
        }
        plan.assignmentTime = secondsSince(assignmentStarted);
        std::string roundsProblem;
        if (!validRounds(plan.rounds, n, scenario.blockCount(), roundsProblem))
            return finish(PlanningStatus::Infeasible, "unusable task assignment: " + roundsProblem);
        // Pushes are planned below the stable-pushing limit by the control margin.
        plan.physics = scenario.physics;
        for (const Block &block : scenario.blocks)
        {
            const double stable = scenario.physics.stableSteeringLimit(block.size);
            plan.pushSteering.push_back(stable - p.pushSteeringMargin);
            if (plan.pushSteering.back() < kMinPushSteering)
            {
                char reason[200];
                std::snprintf(reason, sizeof reason,
                              "%s: the stable push steering %.4f rad minus the control margin %.4f rad leaves no "
                              "turn to push with (bumper friction %.3f)",
                              block.name.c_str(), stable, p.pushSteeringMargin,
                              scenario.physics.contact.bumperFriction);
                return finish(PlanningStatus::Infeasible, reason);
            }
        }
        plan.blocksOfRobot.assign(n, {});
        for (const auto &round : plan.rounds)
            for (std::size_t i = 0; i < n; ++i)
                if (round[i] >= 0)
                    plan.blocksOfRobot[i].push_back(round[i]);

        // The evolving world: where the robots and the blocks are at the start of the next segment.
        std::vector<Pose2> robotPoses(n);
        for (std::size_t i = 0; i < n; ++i)
            robotPoses[i] = scenario.robots[i].start;
        std::vector<Pose2> blockPoses(scenario.blockCount());
        for (std::size_t b = 0; b < scenario.blockCount(); ++b)
            blockPoses[b] = scenario.blocks[b].start;
        plan.trajectories.assign(n, {});
        for (std::size_t i = 0; i < n; ++i)
            plan.trajectories[i].push_back({0.0, robotPoses[i], Direction::Stopped, Phase::Wait});

        const CarGeometry &car = scenario.physics.car;
        MultiRobotProblem base;
        base.environment = scenario.staticEnvironment();
        base.speed = p.speed;
        base.stepDuration = p.stepDuration > 0.0 ? p.stepDuration : 1.0 / scenario.scale;

        RobotModel freeModel;
        freeModel.wheelbase = car.wheelbase;
        freeModel.maxSteering = p.approachSteeringLimit;
        freeModel.allowReverse = false;
        freeModel.footprint = Footprint::planning(car);
        RobotModel backOffModel = freeModel;
        backOffModel.maxSteering = p.backOffSteeringLimit;
        backOffModel.allowReverse = p.backOffReverse;

        double clock = 0.0;
        // Plans one segment (if anyone moves), checks it, and appends it to the plan.
        auto runSegment = [&](SegmentRequest request, bool straight) -> bool
        {
            if (std::none_of(request.moving.begin(), request.moving.end(), [](bool m) { return m; }))
                return true;
            const Clock::time_point segmentStarted = Clock::now();
            const std::string label = describe(request);
            if (total.eval())
            {
                plan.status = PlanningStatus::Timeout;
                plan.message = label + ": the time limit is over";
                return false;
            }
            SegmentResult result;
            bool validated = false;
            if (straight)
            {
                result = straightSegment(request);
                const PlanValidationReport report = validatePlan(request.problem, result.trajectories, p.validation);
                validated = report.valid;
                if (!validated)
                    OMPL_INFORM("%s: %s: the straight stretch is not free (%s); planning it with CL-CBS", name_.c_str(),
                                label.c_str(), report.violations.empty() ? "?" : report.violations.front().c_str());
            }
            if (!validated)
            {
                const ob::PlannerTerminationCondition segmentPtc =
                    ob::plannerOrTerminationCondition(total, timeLimitCondition(p.segmentTimeLimit));
                result = clcbsSegment(request, request.search, segmentPtc);
                if (result.status != PlanningStatus::Solved)
                {
                    plan.status = total.eval() ? PlanningStatus::Timeout : result.status;
                    plan.message = label + ": " + result.message;
                    return false;
                }
            }
            for (Trajectory &trajectory : result.trajectories)
                labelPhases(trajectory, request.phase, request.leadingReverseIsBackOff);

            PlanSegment segment;
            segment.kind = request.kind;
            segment.round = request.round;
            segment.startTime = clock;
            segment.duration = result.duration;
            segment.planner = result.planner;
            segment.problem = std::move(request.problem);
            for (std::size_t i = 0; i < n; ++i)
            {
                Trajectory &global = plan.trajectories[i];
                for (TrajectoryPoint point : result.trajectories[i])
                {
                    point.time += clock;
                    if (!global.empty() && std::fabs(global.back().time - point.time) < kSameInstant)
                        global.back() = point;  // the boundary instant now starts this segment's motion
                    else
                        global.push_back(point);
                }
                robotPoses[i] = global.back().pose;
            }
            clock += result.duration;
            OMPL_INFORM("%s: %s by %s: %.2f s long, planned in %.3f s", name_.c_str(), label.c_str(),
                        segment.planner.c_str(), segment.duration, secondsSince(segmentStarted));
            plan.segments.push_back(std::move(segment));
            return true;
        };

        for (unsigned r = 0; r < plan.rounds.size(); ++r)
        {
            const std::vector<int> &taskOf = plan.rounds[r];
            // Every block is an obstacle for everyone, except the ones riding on a bumper.
            auto environmentFor = [&](bool carrying)
            {
                Environment environment = base.environment;
                for (std::size_t b = 0; b < blockPoses.size(); ++b)
                {
                    const bool carried =
                        carrying && std::find(taskOf.begin(), taskOf.end(), static_cast<int>(b)) != taskOf.end();
                    if (!carried)
                        environment.boxObstacles.push_back(OrientedBox::square(blockPoses[b], scenario.blocks[b].size));
                }
                return environment;
            };
            auto request = [&](SegmentKind kind, Phase phase, bool carrying)
            {
                SegmentRequest segment;
                segment.kind = kind;
                segment.round = r;
                segment.phase = phase;
                segment.problem = base;
                segment.problem.environment = environmentFor(carrying);
                segment.problem.starts = robotPoses;
                segment.problem.goals = robotPoses;
                segment.moving.assign(n, false);
                segment.search = p.clcbs;
                for (std::size_t i = 0; i < n; ++i)
                {
                    RobotModel model = freeModel;
                    if (taskOf[i] >= 0 && carrying)
                    {
                        const Block &block = scenario.blocks[taskOf[i]];
                        model.maxSteering = plan.pushSteering[taskOf[i]];
                        model.allowReverse = false;
                        model.footprint = Footprint::carrying(block.size, car);
                    }
                    segment.problem.robots.push_back(model);
                }
                return segment;
            };

            // Approach: to the pre-goals behind the blocks (with a back-off after the first round).
            SegmentRequest approach = request(SegmentKind::Approach, Phase::Approach, false);
            approach.leadingReverseIsBackOff = r > 0;
            std::vector<std::optional<Pose2>> contacts(n);
            for (std::size_t i = 0; i < n; ++i)
            {
                if (taskOf[i] < 0)
                    continue;
                const Block &block = scenario.blocks[taskOf[i]];
                if (r > 0)
                    approach.problem.robots[i] = backOffModel;
                contacts[i] = car.standoffPose(blockPoses[taskOf[i]], block.size);
            }
            if (r > 0 && p.backOffReverse)
                approach.search = p.clcbsBackOff;
            std::vector<double> straights = selectPreGoals(approach, contacts, p, approach.search, total);
            if (!runSegment(std::move(approach), false))
                return finish(plan.status, plan.message);

            // The straight final approach until the bumper stands pushStandoff() short of the block face.
            SegmentRequest finalApproach = request(SegmentKind::FinalApproach, Phase::Approach, false);
            for (std::size_t i = 0; i < n; ++i)
                if (straights[i] > 0.0)
                    setGoal(finalApproach, i, offsetAlongHeading(robotPoses[i], straights[i]));
            if (!runSegment(std::move(finalApproach), true))
                return finish(plan.status, plan.message);

            // Push: the blocks ride on the bumpers to the pre-goals before their goals.
            SegmentRequest push = request(SegmentKind::Push, Phase::Push, true);
            for (std::size_t i = 0; i < n; ++i)
            {
                contacts[i].reset();
                if (taskOf[i] >= 0)
                {
                    const Block &block = scenario.blocks[taskOf[i]];
                    contacts[i] = car.contactPose(block.goal, block.size);
                }
            }
            straights = selectPreGoals(push, contacts, p, p.clcbs, total);
            if (!runSegment(std::move(push), false))
                return finish(plan.status, plan.message);

            SegmentRequest finalPush = request(SegmentKind::FinalPush, Phase::Push, true);
            for (std::size_t i = 0; i < n; ++i)
                if (straights[i] > 0.0)
                    setGoal(finalPush, i, offsetAlongHeading(robotPoses[i], straights[i]));
            if (!runSegment(std::move(finalPush), true))
                return finish(plan.status, plan.message);

            for (std::size_t i = 0; i < n; ++i)
                if (taskOf[i] >= 0)
                    blockPoses[taskOf[i]] = scenario.blocks[taskOf[i]].goal;

            // Release: the pushing cars back straight away from the blocks they delivered, so that the next
            // segments start clear of them. The delivered blocks stay covered by their pushers' carrying
            // footprints at the start; a release that is not free is skipped (the car stays on its block).
            if (p.releaseDistance > 0.0)
            {
                SegmentRequest release = request(SegmentKind::Release, Phase::BackOff, true);
                for (std::size_t i = 0; i < n; ++i)
                    if (taskOf[i] >= 0)
                    {
                        release.problem.robots[i].allowReverse = true;
                        setGoal(release, i, offsetAlongHeading(robotPoses[i], -p.releaseDistance));
                    }
                if (validatePlan(release.problem, straightSegment(release).trajectories, p.validation).valid)
                {
                    if (!runSegment(std::move(release), true))
                        return finish(plan.status, plan.message);
                }
                else
                    OMPL_INFORM("%s: round %u: the straight release is not free; the cars stay on their blocks",
                                name_.c_str(), r + 1);
            }
        }

        plan.makespan = clock;
        for (Trajectory &trajectory : plan.trajectories)
        {
            trajectory.back().direction = Direction::Stopped;
            trajectory.back().phase = Phase::Wait;
        }
        const PlanValidationReport report = validatePlan(scenario, plan, p.validation);
        plan.valid = report.valid;
        plan.violations = report.violations;
        plan.minRobotDistance = report.minRobotDistance;
        if (!plan.valid)
            OMPL_WARN("%s: %s: the plan fails validation: %s", name_.c_str(), scenario.name.c_str(),
                      plan.violations.empty() ? "?" : plan.violations.front().c_str());
        char summary[160];
        std::snprintf(summary, sizeof summary, "%zu round(s), %zu segments, makespan %.2f s, %s", plan.rounds.size(),
                      plan.segments.size(), plan.makespan, plan.valid ? "validated" : "FAILS validation");
        return finish(PlanningStatus::Solved, summary);
    }
}  // namespace ompl_pushr
