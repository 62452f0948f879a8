#ifndef OMPL_PUSHR_TESTS_MULTIROBOT_TEST_PROBLEMS_H
#define OMPL_PUSHR_TESTS_MULTIROBOT_TEST_PROBLEMS_H

#include <cmath>
#include <string>
#include <vector>

#include <ompl/geometric/PathGeometric.h>
#include <yaml-cpp/yaml.h>

#include "ompl_pushr/multirobot/MultiRobotProblem.h"
#include "ompl_pushr/multirobot/MultiRobotSetup.h"
#include "ompl_pushr/multirobot/MultiRobotStateSpace.h"
#include "ompl_pushr/plan/PlanValidator.h"
#include "ompl_pushr/validity/Collision2D.h"
#include "support/TestData.h"

/* Problems shared by the multi-robot tests, and checks of returned plans that do not rely on the
   planners' own geometry. */

namespace ompl_pushr::test
{
    /** An empty 4 x 6 m arena of MuSHR cars (the paper's free-driving car, 0.2 m per 0.5 s step). */
    inline MultiRobotProblem mushrArena(const std::vector<Pose2> &starts, const std::vector<Pose2> &goals)
    {
        MultiRobotProblem problem;
        problem.environment.bounds = {0.0, 0.0, 4.0, 6.0};
        problem.environment.boundsPolicy = BoundsPolicy::FootprintInside;
        problem.environment.boundsMargin = 0.0;
        problem.robots.assign(starts.size(), RobotModel{});
        problem.starts = starts;
        problem.goals = goals;
        return problem;
    }

    /** Robots on a circle of radius \e radius about the arena centre, each driving to the opposite
        point (every path crosses the centre). */
    inline MultiRobotProblem crossing(int robots, double radius)
    {
        std::vector<Pose2> starts, goals;
        for (int i = 0; i < robots; ++i)
        {
            const double angle = 2.0 * M_PI * i / robots;
            const Pose2 start{2.0 + radius * std::cos(angle), 3.0 + radius * std::sin(angle),
                              normalizeAngle(angle + M_PI)};
            starts.push_back(start);
            goals.push_back({2.0 - radius * std::cos(angle), 3.0 - radius * std::sin(angle), start.yaw});
        }
        return mushrArena(starts, goals);
    }

    /** Ten cars crossing the centre of a slightly larger arena: far too many conflicts for a second. */
    inline MultiRobotProblem congestedCrossing()
    {
        MultiRobotProblem problem = crossing(10, 1.8);
        problem.environment.bounds = {-0.5, 0.5, 4.5, 5.5};
        return problem;
    }

    /** A CL-CBS benchmark instance with the original's car (benchmarks/README.md): r = 3 m, 2.118 m
        per 1 s step, 2 m ahead / 1 m behind / 2 m wide, point obstacles of radius 0.8 m, only the
        axle kept in the map; the files' clockwise yaw becomes counter-clockwise. */
    inline MultiRobotProblem clcbsBenchmark(const std::string &relativePath)
    {
        const YAML::Node root = YAML::LoadFile(ompl_pushr::test::clcbsInstanceDir() + "/" + relativePath);
        MultiRobotProblem problem;
        problem.environment.bounds = {0.0, 0.0, root["map"]["dimensions"][0].as<double>(),
                                      root["map"]["dimensions"][1].as<double>()};
        problem.environment.boundsPolicy = BoundsPolicy::ReferencePointOnly;
        for (const auto &obstacle : root["map"]["obstacles"])
        {
            const double x = obstacle[0].as<double>(), y = obstacle[1].as<double>();
            if (x != -1.0 || y != -1.0)
                problem.environment.circleObstacles.push_back({x, y, 0.8});
        }
        RobotModel car;
        car.wheelbase = 2.0;
        car.maxSteering = std::atan(2.0 / 3.0);
        car.allowReverse = true;
        car.footprint = {2.0, 1.0, 1.0};
        for (const auto &agent : root["agents"])
        {
            problem.robots.push_back(car);
            problem.starts.push_back({agent["start"][0].as<double>(), agent["start"][1].as<double>(),
                                      normalizeAngle(-agent["start"][2].as<double>())});
            problem.goals.push_back({agent["goal"][0].as<double>(), agent["goal"][1].as<double>(),
                                     normalizeAngle(-agent["goal"][2].as<double>())});
        }
        problem.stepDuration = 1.0;
        problem.speed = 3.0 * 0.706;
        return problem;
    }

    /** Footprint overlaps between any two robots at the common trajectory instants, plus obstacle
        hits at the instants: a direct check beside validatePlan(). */
    inline std::size_t overlapsAtInstants(const MultiRobotProblem &problem, const std::vector<Trajectory> &plan)
    {
        std::size_t overlaps = 0;
        std::size_t steps = 0;
        for (const Trajectory &trajectory : plan)
            steps = std::max(steps, trajectory.size());
        for (std::size_t k = 0; k < steps; ++k)
            for (std::size_t i = 0; i < plan.size(); ++i)
            {
                const Pose2 &a = plan[i][std::min(k, plan[i].size() - 1)].pose;
                if (footprintCollides(problem.robots[i].footprint, a, problem.environment))
                    ++overlaps;
                for (std::size_t j = i + 1; j < plan.size(); ++j)
                    if (footprintsOverlap(problem.robots[i].footprint, a, problem.robots[j].footprint,
                                          plan[j][std::min(k, plan[j].size() - 1)].pose))
                        ++overlaps;
            }
        return overlaps;
    }

    /** Checks every edge of a joint path by its own dense sampling of each robot's steering curve
        (space interpolation every 1 cm of the longest robot curve) with footprint tests written here. */
    inline bool denselyValid(const MultiRobotProblem &problem, const MultiRobotSetup &setup,
                             const ompl::geometric::PathGeometric &path)
    {
        namespace ob = ompl::base;
        const auto &space = *setup.getStateSpace()->as<MultiRobotStateSpace>();
        ob::State *probe = setup.getSpaceInformation()->allocState();
        bool valid = true;
        for (std::size_t e = 0; valid && e + 1 < path.getStateCount(); ++e)
        {
            double longest = 0.0;
            for (std::size_t i = 0; i < problem.robots.size(); ++i)
                longest = std::max(longest, space.getSubspace(i)->distance(
                                                path.getState(e)->as<ob::CompoundState>()->components[i],
                                                path.getState(e + 1)->as<ob::CompoundState>()->components[i]));
            const int samples = std::max(1, static_cast<int>(std::ceil(longest / 0.01)));
            for (int k = 0; valid && k <= samples; ++k)
            {
                space.interpolate(path.getState(e), path.getState(e + 1), static_cast<double>(k) / samples, probe);
                const std::vector<Pose2> poses = space.getPoses(probe);
                for (std::size_t i = 0; valid && i < poses.size(); ++i)
                {
                    valid = !footprintCollides(problem.robots[i].footprint, poses[i], problem.environment);
                    for (std::size_t j = i + 1; valid && j < poses.size(); ++j)
                        valid = !footprintsOverlap(problem.robots[i].footprint, poses[i], problem.robots[j].footprint,
                                                   poses[j]);
                }
            }
        }
        setup.getSpaceInformation()->freeState(probe);
        return valid;
    }

    /** The validator's verdict with its first violations, for assertion messages. */
    inline std::string describe(const PlanValidationReport &report)
    {
        std::string text = report.valid ? "valid" : "invalid:";
        for (const std::string &violation : report.violations)
            text += "\n  " + violation;
        return text;
    }
}  // namespace ompl_pushr::test

#endif
