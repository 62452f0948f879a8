/* The README's "In your own OMPL pipeline" example, compiled by the build and run by CTest
   (examples.own_pipeline): one MuSHR car pushing a block past a box obstacle with a stock OMPL planner.
   The README quotes the part between the two "readme" markers verbatim; a test keeps them equal. */

#include <iostream>

#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

// [readme]
#include <ompl/base/ScopedState.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl_pushr/state_spaces/PushReedsSheppStateSpace.h>
#include <ompl_pushr/validity/CarSpaceSetup.h>

namespace ob = ompl::base;
namespace og = ompl::geometric;

int pushPastABox()
{
    // The world: a 4 x 6 m workspace with a 0.6 x 0.6 m box in the middle.
    ompl_pushr::Environment environment;
    environment.bounds = {0.0, 0.0, 4.0, 6.0};                      // minX, minY, maxX, maxY
    environment.boxObstacles.push_back({2.0, 3.0, 0.0, 0.3, 0.3});  // centre, yaw, half sides

    auto space = std::make_shared<ompl_pushr::PushReedsSheppStateSpace>();  // MuSHR: 0.29 m, 0.314 / 0.17 rad
    space->setMode(ompl_pushr::PushReedsSheppStateSpace::Mode::Pushing);    // forward-only, stable-pushing radius
    ob::RealVectorBounds bounds(2);                                         // where the rear axle may go
    bounds.setLow(0, environment.bounds.minX);
    bounds.setHigh(0, environment.bounds.maxX);
    bounds.setLow(1, environment.bounds.minY);
    bounds.setHigh(1, environment.bounds.maxY);
    space->setBounds(bounds);

    og::SimpleSetup setup(space);
    ompl_pushr::configureCarSpaceInformation(
        setup.getSpaceInformation(), environment,
        ompl_pushr::Footprint::mushrCarrying());  // checker + curve motion validator
    setup.setPlanner(std::make_shared<og::RRTstar>(setup.getSpaceInformation()));

    ob::ScopedState<> start(space), goal(space);
    ompl_pushr::PushReedsSheppStateSpace::setPose(start.get(), {2.0, 0.8, M_PI / 2});  // rear axle, facing +y
    ompl_pushr::PushReedsSheppStateSpace::setPose(goal.get(), {2.0, 5.0, M_PI / 2});
    setup.setStartAndGoalStates(start, goal, 0.05);

    if (setup.solve(2.0) != ob::PlannerStatus::EXACT_SOLUTION)
        return 1;
    const og::PathGeometric &path = setup.getSolutionPath();
    std::cout << "pushed " << path.length() << " m around the box in " << path.getStateCount() << " states, "
              << (path.check() ? "valid" : "INVALID") << "\n";
    return path.check() ? 0 : 1;
}
// [readme]

int main()
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    ompl::RNG::setSeed(1);
    return pushPastABox();
}
