/* The multi-robot tutorial of the API documentation (docs/api/multirobot-tutorial.md), as a program:
   problem -> setup -> planner -> path -> check, for CL-CBS and for a stock OMPL planner on the same setup.
   Prints one line per planner and exits 0 when every exact solution passes the independent plan checker. */
#include <cmath>
#include <cstdio>

#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "ompl_pushr/multirobot/MultiRobotPlanner.h"
#include "ompl_pushr/multirobot/MultiRobotSetup.h"
#include "ompl_pushr/multirobot/MultiRobotStateSpace.h"
#include "ompl_pushr/multirobot/PlannerRegistry.h"
#include "ompl_pushr/plan/PlanValidator.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

//! [problem]
/** Two forward-only MuSHR cars swap sides of a 6 x 4 m arena around a box in its middle. */
ompl_pushr::MultiRobotProblem swapProblem()
{
    ompl_pushr::MultiRobotProblem problem;
    problem.environment.bounds = {0.0, 0.0, 6.0, 4.0};  // metres; footprints must stay inside
    problem.environment.boxObstacles.push_back({3.0, 2.0, 0.0, 0.3, 0.3});
    problem.robots.assign(2, ompl_pushr::RobotModel{});  // the paper's car: 0.314 rad steering, forward only
    problem.starts = {{0.8, 1.0, 0.0}, {5.2, 3.0, M_PI}};
    problem.goals = {{5.2, 1.0, 0.0}, {0.8, 3.0, M_PI}};
    problem.speed = 0.4;         // m/s, the same for every robot
    problem.stepDuration = 0.5;  // s per motion primitive of CL-CBS's lattice
    return problem;
}
//! [problem]

/** Plans \e problem with the registry's planner \e name; returns whether the result can be trusted. */
bool planWith(const ompl_pushr::MultiRobotProblem &problem, const char *name)
{
    //! [setup]
    ompl_pushr::MultiRobotSetup setup(problem);  // joint space, validity checker, motion validator, goal
    //! [setup]
    //! [planner]
    setup.setPlanner(ompl_pushr::allocatePlanner(name, setup.getSpaceInformation()));
    const ob::PlannerStatus status = setup.solve(5.0);  // setup() refuses planners that cannot work here
    //! [planner]
    if (status != ob::PlannerStatus::EXACT_SOLUTION)
    {
        std::printf("%s: %s\n", name, status.asString().c_str());
        return status == ob::PlannerStatus::TIMEOUT;
    }
    //! [path]
    const og::PathGeometric &path = setup.getSolutionPath();  // waypoints of the joint space
    const auto &space = *setup.getStateSpace()->as<ompl_pushr::MultiRobotStateSpace>();
    const std::vector<ompl_pushr::Trajectory> trajectories = space.timedTrajectories(path);
    //! [path]
    //! [check]
    const ompl_pushr::PlanValidationReport report = ompl_pushr::validatePlan(problem, trajectories);
    //! [check]
    double makespan = 0.0;
    for (const ompl_pushr::Trajectory &trajectory : trajectories)
        makespan = std::max(makespan, trajectory.back().time);
    std::printf("%s: exact solution, %zu waypoints, makespan %.2f s, plan checker: %s\n", name, path.getStateCount(),
                makespan, report.valid ? "valid" : "INVALID");
    return report.valid;
}

int main()
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    ompl::RNG::setSeed(1);
    const ompl_pushr::MultiRobotProblem problem = swapProblem();
    bool trusted = true;
    for (const char *name : {"CLCBS", "Prioritized", "RRTConnect"})
        trusted = planWith(problem, name) && trusted;
    return trusted ? 0 : 1;
}
