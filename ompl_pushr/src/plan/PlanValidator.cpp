#include "ompl_pushr/plan/PlanValidator.h"

#include <algorithm>
#include <cmath>

#include "detail/ContinuousCheck.h"
#include "detail/TrajectoryKinematics.h"

namespace ompl_pushr
{
    namespace
    {
        using namespace plan_check;

        bool problemShapeIsUsable(const MultiRobotProblem &problem, const std::vector<Trajectory> &trajectories,
                                  ViolationLog &log)
        {
            const std::size_t robots = problem.robots.size();
            bool usable = true;
            if (problem.starts.size() != robots || problem.goals.size() != robots)
            {
                log.add(PlanViolationKind::MalformedPlan, -1, std::nan(""),
                        "problem: " + std::to_string(robots) + " robots but " + std::to_string(problem.starts.size()) +
                            " starts and " + std::to_string(problem.goals.size()) + " goals");
                usable = false;
            }
            if (trajectories.size() != robots)
            {
                log.add(
                    PlanViolationKind::MalformedPlan, -1, std::nan(""),
                    std::to_string(trajectories.size()) + " trajectories for " + std::to_string(robots) + " robots");
                usable = false;
            }
            return usable;
        }

        void checkGoal(int robot, const MultiRobotProblem &problem, const TrajectoryPoint &last, double tolerance,
                       ViolationLog &log)
        {
            const Pose2 &goal = problem.goals[robot];
            const double miss = distanceXY(last.pose, goal);
            const double yawMiss = std::fabs(angleDifference(last.pose.yaw, goal.yaw));
            if (miss > problem.goalPositionTolerance + tolerance || yawMiss > problem.goalYawTolerance + tolerance)
                log.add(PlanViolationKind::GoalMissed, robot, last.time,
                        "ends at " + formatPose(last.pose.x, last.pose.y, last.pose.yaw) + ", " +
                            formatText("%.4f m and %.4f rad from its goal", miss, yawMiss));
        }

        /** Robot \e robot as a mover with its footprint, kinematics checked against its model. */
        Mover robotMover(int robot, const MultiRobotProblem &problem, const Trajectory &trajectory, std::size_t points,
                         const PlanValidatorOptions &options, double begin, double end, ViolationLog &log)
        {
            const RobotModel &model = problem.robots[robot];
            Mover mover;
            mover.kind = Mover::Kind::Robot;
            mover.index = robot;
            mover.name = "robot " + std::to_string(robot);
            mover.shapeSets.emplace_back().add(model.footprint.at({}), "footprint");
            StepLimits limits;
            limits.minRadius = model.minTurningRadius();
            limits.mayReverse = model.allowReverse;
            limits.maxSpeed = problem.speed;
            const StepRules rules{[&](std::size_t) { return limits; }, [](std::size_t, MotionStep &) {}};
            mover.steps = robotSteps(robot, trajectory, points, rules, options.tolerance, begin, end, log);
            mover.computeStepBoxes();
            return mover;
        }
    }  // namespace

    PlanValidationReport validatePlan(const MultiRobotProblem &problem, const std::vector<Trajectory> &trajectories,
                                      const PlanValidatorOptions &options)
    {
        ViolationLog log(options.maxReportedViolations);
        const std::string problemWithOptions = optionsProblem(options);
        if (!problemWithOptions.empty())
            log.add(PlanViolationKind::MalformedPlan, -1, std::nan(""), "validator options: " + problemWithOptions);
        if (!problemWithOptions.empty() || !problemShapeIsUsable(problem, trajectories, log))
            return log.finish(std::numeric_limits<double>::infinity());

        std::vector<std::size_t> points(trajectories.size(), 0);
        double begin = 0.0, end = 0.0;
        for (std::size_t i = 0; i < trajectories.size(); ++i)
        {
            const int robot = static_cast<int>(i);
            if (!usableTrajectory(robot, trajectories[i], log))
                continue;
            checkStart(robot, trajectories[i], problem.starts[i], options.tolerance, log);
            points[i] = orderedPrefix(robot, trajectories[i], log);
            begin = std::min(begin, trajectories[i].front().time);
            end = std::max(end, trajectories[i][points[i] - 1].time);
            if (options.requireGoals)
                checkGoal(robot, problem, trajectories[i].back(), options.tolerance, log);
        }

        Scene scene;
        scene.begin = begin;
        scene.end = end;
        scene.arena = arenaOf(problem.environment);
        scene.referencePointOnly = problem.environment.boundsPolicy == BoundsPolicy::ReferencePointOnly;
        scene.obstacles = staticObstacles(problem.environment);
        for (std::size_t i = 0; i < trajectories.size(); ++i)
            scene.movers.push_back(points[i] > 0 ? robotMover(static_cast<int>(i), problem, trajectories[i], points[i],
                                                              options, begin, end, log)
                                                 : absentRobot(static_cast<int>(i), begin, end));
        const double closest = checkScene(scene, options, log);
        return log.finish(closest);
    }
}  // namespace ompl_pushr
