#include "ompl_pushr/multirobot/MultiRobotStateSpace.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <ompl/base/ProjectionEvaluator.h>
#include <ompl/util/Exception.h>

namespace ob = ompl::base;

namespace ompl_pushr
{
    namespace
    {
        /** Every robot's rear-axle position, robot by robot. */
        class RobotPositionsProjection : public ob::ProjectionEvaluator
        {
        public:
            explicit RobotPositionsProjection(const MultiRobotStateSpace *space)
                : ob::ProjectionEvaluator(space), space_(space)
            {
            }

            unsigned int getDimension() const override { return 2 * space_->getRobotCount(); }

            void defaultCellSizes() override
            {
                const ob::RealVectorBounds &bounds = space_->getRobotSpace(0).getBounds();
                const double extent = std::max(bounds.high[0] - bounds.low[0], bounds.high[1] - bounds.low[1]);
                cellSizes_.assign(getDimension(), extent / 20.0);
            }

            void project(const ob::State *state, Eigen::Ref<Eigen::VectorXd> projection) const override
            {
                for (std::size_t i = 0; i < space_->getRobotCount(); ++i)
                {
                    const Pose2 pose = space_->getPose(state, i);
                    projection[2 * i] = pose.x;
                    projection[2 * i + 1] = pose.y;
                }
            }

        private:
            const MultiRobotStateSpace *space_;
        };

        /** Curve pieces shorter than this (metres) are rounding, not motion. */
        constexpr double kNegligiblePiece = 1e-9;

        /** One edge of a timed trajectory: the \e pieces of the steering curve from \e from to \e to, driven at
            constant speed from \e start for \e duration seconds. */
        void appendCurve(Trajectory &trajectory, const PushReedsSheppStateSpace &space, const ob::State *from,
                         const ob::State *to, const std::vector<CurveSegment> &pieces, double start, double duration)
        {
            const double length = curveLength(pieces);
            const double rho = space.getTurningRadius();
            Pose2 pose = PushReedsSheppStateSpace::poseOf(from);
            double travelled = 0.0;
            for (const CurveSegment &piece : pieces)
            {
                pose = advanceAlongArc(pose, curvatureOf(piece.kind, rho), piece.length);
                travelled += std::fabs(piece.length);
                // Rounding-sized pieces (OMPL's words keep them) take no time: they join the next one.
                if (std::fabs(piece.length) < kNegligiblePiece)
                    continue;
                trajectory.back().direction = piece.length < 0.0 ? Direction::Reverse : Direction::Forward;
                trajectory.push_back({start + duration * travelled / length, pose, Direction::Stopped, Phase::Wait});
            }
            // The walk ends within rounding of the next state; the path's own state is what was checked.
            trajectory.back().pose = PushReedsSheppStateSpace::poseOf(to);
        }
    }  // namespace

    PushReedsSheppStateSpace::Parameters carSpaceParameters(const RobotModel &robot)
    {
        PushReedsSheppStateSpace::Parameters parameters;
        parameters.wheelbase = robot.wheelbase;
        parameters.freeSteeringLimit = robot.maxSteering;
        parameters.pushSteeringLimit = robot.maxSteering;
        parameters.freeReverseAllowed = robot.allowReverse;
        parameters.pushReverseAllowed = robot.allowReverse;
        return parameters;
    }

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
            // Mode::Free throughout: a multi-robot phase has one limit per robot (the pushing phase
            // is expressed by that robot's model, e.g. a smaller steering limit and no reverse).
            auto space = std::make_shared<PushReedsSheppStateSpace>(carSpaceParameters(robot),
                                                                    PushReedsSheppStateSpace::Mode::Free);
            space->setBounds(axleBounds);
            addSubspace(space, 1.0);
        }
        lock();
    }

    MultiRobotStateSpace::MultiRobotStateSpace(const MultiRobotProblem &problem)
        : MultiRobotStateSpace(problem.robots, axleBoundsOf(problem.environment), problem.speed, problem.stepDuration)
    {
    }

    bool MultiRobotStateSpace::isMetricSpace() const
    {
        const auto &subspaces = getSubspaces();
        return std::all_of(subspaces.begin(), subspaces.end(), [](const auto &s) { return s->isMetricSpace(); });
    }

    bool MultiRobotStateSpace::hasSymmetricDistance() const
    {
        const auto &subspaces = getSubspaces();
        return std::all_of(subspaces.begin(), subspaces.end(), [](const auto &s) { return s->hasSymmetricDistance(); });
    }

    bool MultiRobotStateSpace::hasSymmetricInterpolate() const
    {
        const auto &subspaces = getSubspaces();
        return std::all_of(subspaces.begin(), subspaces.end(),
                           [](const auto &s) { return s->hasSymmetricInterpolate(); });
    }

    void MultiRobotStateSpace::sanityChecks() const
    {
        // The joint distance is the sum of the robots' curve lengths, so their inaccuracies add up.
        double eps = 0.0;
        for (std::size_t i = 0; i < getRobotCount(); ++i)
        {
            getRobotSpace(i).sanityChecks();
            eps += getRobotSpace(i).getDistanceAccuracy();
        }
        int flags = ~STATESPACE_INTERPOLATION;
        if (!hasSymmetricDistance())
            flags &= ~STATESPACE_DISTANCE_SYMMETRIC;
        StateSpace::sanityChecks(std::numeric_limits<double>::epsilon(), eps, flags);
    }

    void MultiRobotStateSpace::registerProjections()
    {
        registerDefaultProjection(std::make_shared<RobotPositionsProjection>(this));
    }

    std::vector<Trajectory> MultiRobotStateSpace::timedTrajectories(const ompl::geometric::PathGeometric &path) const
    {
        std::vector<Trajectory> trajectories(getRobotCount());
        if (path.getStateCount() == 0)
            return trajectories;
        for (std::size_t i = 0; i < getRobotCount(); ++i)
            trajectories[i].push_back({0.0, getPose(path.getState(0), i), Direction::Stopped, Phase::Wait});
        double clock = 0.0;
        std::vector<std::vector<CurveSegment>> pieces(getRobotCount());
        for (std::size_t k = 0; k + 1 < path.getStateCount(); ++k)
        {
            const auto *from = path.getState(k)->as<StateType>();
            const auto *to = path.getState(k + 1)->as<StateType>();
            double longest = 0.0;
            for (std::size_t i = 0; i < getRobotCount(); ++i)
            {
                pieces[i] = getRobotSpace(i).curveSegments(from->components[i], to->components[i]);
                longest = std::max(longest, curveLength(pieces[i]));
            }
            if (longest < kNegligiblePiece)
                continue;
            const double duration = longest / speed_;
            for (std::size_t i = 0; i < getRobotCount(); ++i)
            {
                if (curveLength(pieces[i]) < kNegligiblePiece)
                    trajectories[i].push_back(
                        {clock + duration, trajectories[i].back().pose, Direction::Stopped, Phase::Wait});
                else
                    appendCurve(trajectories[i], getRobotSpace(i), from->components[i], to->components[i], pieces[i],
                                clock, duration);
            }
            clock += duration;
        }
        return trajectories;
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
