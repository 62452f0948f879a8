#include "ompl_pushr/multirobot/MultiRobotStateSpace.h"

#include <ompl/util/Exception.h>

namespace ob = ompl::base;

namespace ompl_pushr
{
    ob::RealVectorBounds axleBoundsOf(const Environment &environment)
    {
        const double grow = environment.boundsPolicy == BoundsPolicy::FootprintInside ? environment.boundsMargin : 0.0;
        ob::RealVectorBounds bounds(2);
        bounds.setLow(0, environment.bounds.minX - grow);
        bounds.setHigh(0, environment.bounds.maxX + grow);
        bounds.setLow(1, environment.bounds.minY - grow);
        bounds.setHigh(1, environment.bounds.maxY + grow);
        return bounds;
    }

    MultiRobotStateSpace::MultiRobotStateSpace(std::vector<RobotModel> robots, const ob::RealVectorBounds &axleBounds,
                                               double speed, double stepDuration)
        : robots_(std::move(robots)), speed_(speed), stepDuration_(stepDuration)
    {
        setName("MultiRobot" + getName());
        if (robots_.empty())
            throw ompl::Exception("MultiRobotStateSpace", "a team needs at least one robot");
        for (const RobotModel &robot : robots_)
        {
            PushReedsSheppStateSpace::Parameters parameters;
            parameters.wheelbase = robot.wheelbase;
            // Mode::Free throughout: a multi-robot phase has one limit per robot (the pushing phase
            // is expressed by that robot's model, e.g. a smaller steering limit and no reverse).
            parameters.freeSteeringLimit = robot.maxSteering;
            parameters.pushSteeringLimit = robot.maxSteering;
            parameters.freeReverseAllowed = robot.allowReverse;
            parameters.pushReverseAllowed = robot.allowReverse;
            auto space = std::make_shared<PushReedsSheppStateSpace>(parameters, PushReedsSheppStateSpace::Mode::Free);
            space->setBounds(axleBounds);
            addSubspace(space, 1.0);
        }
        lock();
    }

    MultiRobotStateSpace::MultiRobotStateSpace(const MultiRobotProblem &problem)
        : MultiRobotStateSpace(problem.robots, axleBoundsOf(problem.environment), problem.speed, problem.stepDuration)
    {
    }

    const PushReedsSheppStateSpace &MultiRobotStateSpace::getRobotSpace(std::size_t robot) const
    {
        return *getSubspace(robot)->as<PushReedsSheppStateSpace>();
    }

    Pose2 MultiRobotStateSpace::getPose(const ob::State *state, std::size_t robot) const
    {
        return PushReedsSheppStateSpace::poseOf(state->as<StateType>()->components[robot]);
    }

    void MultiRobotStateSpace::setPose(ob::State *state, std::size_t robot, const Pose2 &pose) const
    {
        PushReedsSheppStateSpace::setPose(state->as<StateType>()->components[robot], pose);
    }

    std::vector<Pose2> MultiRobotStateSpace::getPoses(const ob::State *state) const
    {
        std::vector<Pose2> poses(robots_.size());
        for (std::size_t i = 0; i < robots_.size(); ++i)
            poses[i] = getPose(state, i);
        return poses;
    }

    void MultiRobotStateSpace::setPoses(ob::State *state, const std::vector<Pose2> &poses) const
    {
        if (poses.size() != robots_.size())
            throw ompl::Exception("MultiRobotStateSpace", std::to_string(poses.size()) + " poses for " +
                                                              std::to_string(robots_.size()) + " robots");
        for (std::size_t i = 0; i < poses.size(); ++i)
            setPose(state, i, poses[i]);
    }
}  // namespace ompl_pushr
