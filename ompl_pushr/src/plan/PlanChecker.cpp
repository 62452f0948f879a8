#include "ompl_pushr/plan/PlanChecker.h"

#include <algorithm>
#include <cmath>

#include "detail/BlockTracker.h"
#include "detail/ContinuousCheck.h"
#include "detail/TrajectoryKinematics.h"
#include "ompl_pushr/validity/Footprint.h"

namespace ompl_pushr
{
    namespace
    {
        using namespace plan_check;

        void compare(const char *name, double planned, double checked, std::string &differences)
        {
            if (std::fabs(planned - checked) > 1e-9 * std::max(1.0, std::fabs(checked)))
                differences += formatText("%s%s %.4g (checked against %.4g)", differences.empty() ? "" : ", ", name,
                                          planned, checked);
        }

        /** The physical values of the plan's physics must be those it is checked against (the planning
            paddings are the planner's choice, not physics). */
        void checkPhysics(const PushingPhysics &planned, const PushingPhysics &checked, ViolationLog &log)
        {
            std::string differences;
            compare("bumper friction", planned.contact.bumperFriction, checked.contact.bumperFriction, differences);
            compare("floor friction", planned.contact.floorFriction, checked.contact.floorFriction, differences);
            compare("block weight", planned.contact.blockWeight, checked.contact.blockWeight, differences);
            compare("wheelbase", planned.car.wheelbase, checked.car.wheelbase, differences);
            compare("bumper distance", planned.car.bumperAhead, checked.car.bumperAhead, differences);
            compare("rear overhang", planned.car.rearOverhang, checked.car.rearOverhang, differences);
            compare("half width", planned.car.halfWidth, checked.car.halfWidth, differences);
            if (planned.contact.pressure != checked.contact.pressure)
                differences += std::string(differences.empty() ? "" : ", ") + "support " +
                               toString(planned.contact.pressure) + " (checked against " +
                               toString(checked.contact.pressure) + ")";
            if (!differences.empty())
                log.add(PlanViolationKind::PhysicsMismatch, -1, std::nan(""),
                        "the plan was made for another physics: " + differences);
        }

        void malformed(ViolationLog &log, const std::string &what)
        {
            log.add(PlanViolationKind::MalformedPlan, -1, std::nan(""), what);
        }

        /** rounds and blocksOfRobot agree, name existing blocks and robots, and push every block exactly once. */
        void checkAssignment(const Scenario &scenario, const Plan &plan, ViolationLog &log)
        {
            const std::size_t robots = scenario.robotCount();
            std::vector<int> pushes(scenario.blockCount(), 0);
            std::vector<std::vector<int>> blocksOfRobot(robots);
            for (std::size_t r = 0; r < plan.rounds.size(); ++r)
            {
                if (plan.rounds[r].size() != robots)
                    malformed(log, "round " + std::to_string(r + 1) + " lists " +
                                       std::to_string(plan.rounds[r].size()) + " robots, the scenario has " +
                                       std::to_string(robots));
                for (std::size_t i = 0; i < std::min(robots, plan.rounds[r].size()); ++i)
                {
                    const int block = plan.rounds[r][i];
                    if (block >= static_cast<int>(scenario.blockCount()))
                        malformed(log, "round " + std::to_string(r + 1) + " names block " + std::to_string(block) +
                                           " of " + std::to_string(scenario.blockCount()));
                    else if (block >= 0)
                    {
                        ++pushes[block];
                        blocksOfRobot[i].push_back(block);
                    }
                }
            }
            for (std::size_t b = 0; b < pushes.size(); ++b)
                if (pushes[b] != 1)
                    malformed(log, blockLabel(scenario, static_cast<int>(b)) + " is assigned " +
                                       std::to_string(pushes[b]) + " times instead of once");
            if (plan.blocksOfRobot != blocksOfRobot)
                malformed(log, "blocks_of_robot does not list the blocks of the rounds in order");
        }

        void checkMakespan(const Plan &plan, double tolerance, ViolationLog &log)
        {
            double last = 0.0;
            for (const Trajectory &trajectory : plan.trajectories)
                if (!trajectory.empty())
                    last = std::max(last, trajectory.back().time);
            if (std::fabs(last - plan.makespan) > std::max(tolerance, 1e-6))
                malformed(log,
                          formatText("the makespan is %.3f s but the trajectories end at %.3f s", plan.makespan, last));
        }

        /** Robot \e robot as a mover: its body, plus the block of each push while it pushes, with the limits of
            what it is doing. */
        class RobotMoverBuilder
        {
        public:
            RobotMoverBuilder(const Scenario &scenario, const PushingPhysics &physics, const BlockTracker &blocks,
                              const PlanCheckerOptions &options)
                : scenario_(scenario), physics_(physics), blocks_(blocks), options_(options)
            {
            }

            Mover build(int robot, const Trajectory &trajectory, std::size_t points, double begin, double end,
                        ViolationLog &log) const
            {
                Mover mover;
                mover.kind = Mover::Kind::Robot;
                mover.index = robot;
                mover.name = "robot " + std::to_string(robot);
                const OrientedBox body = Footprint::body(physics_.car).at({});
                mover.shapeSets.emplace_back().add(body, "body");
                for (const Carry &carry : blocks_.carriesOf(robot))
                {
                    ShapeSet &shapes = mover.shapeSets.emplace_back();
                    shapes.add(body, "body");
                    shapes.add(OrientedBox::square(carry.offset, scenario_.blocks[carry.block].size),
                               "carried " + blockLabel(scenario_, carry.block));
                }
                const StepRules rules{[&](std::size_t point) { return limits(robot, point); },
                                      [&](std::size_t point, MotionStep &step) { decorate(robot, point, step); }};
                mover.steps = robotSteps(robot, trajectory, points, rules, options_.tolerance, begin, end, log);
                mover.computeStepBoxes();
                return mover;
            }

        private:
            StepLimits limits(int robot, std::size_t point) const
            {
                StepLimits limits;
                limits.minRadius = turningRadius(physics_.car.wheelbase, options_.freeSteeringLimit);
                limits.radiusSlack = options_.radiusTolerance;
                limits.maxSpeed = options_.maxSpeed;
                if (const Carry *carry = blocks_.carryAt(robot, point))
                {
                    const Block &block = scenario_.blocks[carry->block];
                    limits.minRadius = std::max(limits.minRadius, physics_.stableTurningRadius(block.size));
                    limits.mayReverse = false;
                    limits.context = ", while pushing " + blockLabel(scenario_, carry->block);
                }
                return limits;
            }

            void decorate(int robot, std::size_t point, MotionStep &step) const
            {
                if (const Carry *carry = blocks_.carryAt(robot, point))
                {
                    step.shapes = 1 + static_cast<int>(carry - blocks_.carriesOf(robot).data());
                    return;
                }
                const std::array<int, 2> touchable = blocks_.touchableAt(robot, point);
                const int robots = static_cast<int>(scenario_.robotCount());
                for (std::size_t k = 0; k < touchable.size(); ++k)
                    step.touchable[k] = touchable[k] >= 0 ? robots + touchable[k] : -1;
            }

            const Scenario &scenario_;
            const PushingPhysics &physics_;
            const BlockTracker &blocks_;
            const PlanCheckerOptions &options_;
        };

        /** The robots' checked point counts (0 for an unusable trajectory), and the span they cover. */
        std::vector<std::size_t> usablePoints(const Scenario &scenario, const Plan &plan, double tolerance,
                                              double &begin, double &end, ViolationLog &log)
        {
            std::vector<std::size_t> points(plan.trajectories.size(), 0);
            begin = 0.0;
            end = 0.0;
            for (std::size_t i = 0; i < plan.trajectories.size(); ++i)
            {
                const int robot = static_cast<int>(i);
                const Trajectory &trajectory = plan.trajectories[i];
                if (!usableTrajectory(robot, trajectory, log))
                    continue;
                checkStart(robot, trajectory, scenario.robots[i].start, tolerance, log);
                points[i] = orderedPrefix(robot, trajectory, log);
                begin = std::min(begin, trajectory.front().time);
                end = std::max(end, trajectory[points[i] - 1].time);
            }
            return points;
        }
    }  // namespace

    PlanValidationReport checkPlan(const Scenario &scenario, const Plan &plan, const PlanCheckerOptions &options)
    {
        ViolationLog log(options.maxReportedViolations);
        const std::string problemWithOptions = optionsProblem(options);
        if (!problemWithOptions.empty())
            malformed(log, "checker options: " + problemWithOptions);
        if (plan.trajectories.size() != scenario.robotCount())
            malformed(log, std::to_string(plan.trajectories.size()) + " trajectories for the scenario's " +
                               std::to_string(scenario.robotCount()) + " robots");
        if (log.count() > 0)
            return log.finish(std::numeric_limits<double>::infinity());

        const PushingPhysics &physics = options.physics ? *options.physics : scenario.physics;
        checkPhysics(plan.physics, physics, log);
        checkAssignment(scenario, plan, log);
        checkMakespan(plan, options.tolerance, log);
        double begin = 0.0, end = 0.0;
        const std::vector<std::size_t> points = usablePoints(scenario, plan, options.tolerance, begin, end, log);
        const BlockTracker blocks(scenario, plan, points, options, log);

        Scene scene;
        const Environment environment = scenario.staticEnvironment();
        scene.arena = arenaOf(environment);
        scene.obstacles = staticObstacles(environment);
        scene.begin = begin;
        scene.end = end;
        const RobotMoverBuilder robots(scenario, physics, blocks, options);
        // Every robot is a mover, so that mover i is robot i and block b mover robotCount() + b.
        for (std::size_t i = 0; i < points.size(); ++i)
            scene.movers.push_back(
                points[i] > 0 ? robots.build(static_cast<int>(i), plan.trajectories[i], points[i], begin, end, log)
                              : absentRobot(static_cast<int>(i), begin, end));
        for (std::size_t b = 0; b < scenario.blockCount(); ++b)
            scene.movers.push_back(blocks.blockMover(static_cast<int>(b), begin, end, options.contactTolerance));
        const double closest = checkScene(scene, options, log);
        blocks.checkGoals(options.blockGoalTolerance, end, log);
        return log.finish(closest);
    }
}  // namespace ompl_pushr
