#ifndef OMPL_PUSHR_MULTIROBOT_MULTI_ROBOT_STATE_SPACE_H
#define OMPL_PUSHR_MULTIROBOT_MULTI_ROBOT_STATE_SPACE_H

#include <vector>

#include <ompl/base/StateSpace.h>
#include <ompl/base/spaces/RealVectorBounds.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/ClassForward.h>

#include "ompl_pushr/multirobot/MultiRobotProblem.h"
#include "ompl_pushr/multirobot/RobotModel.h"
#include "ompl_pushr/plan/Trajectory.h"
#include "ompl_pushr/state_spaces/PushReedsSheppStateSpace.h"

namespace ompl_pushr
{
    OMPL_CLASS_FORWARD(MultiRobotStateSpace);

    /** \brief The joint configuration space of a team of car-like robots: an
        ompl::base::CompoundStateSpace with one PushReedsSheppStateSpace (Mode::Free) per robot, in
        robot order. Robots may differ in footprint, steering limit and whether they may reverse
        (Reeds-Shepp vs Dubins curves). A joint motion moves every robot along its own steering
        curve in lock-step (the compound interpolation), which is what a time-synchronised joint
        path means. The space also carries the team's common speed and time step, so a planner
        on it knows the time discretisation of the problem.

        It answers OMPL's questions from its robots' spaces: it is a metric space, and its distance and
        interpolation are symmetric, only if every robot may reverse. With a forward-only robot OMPL
        therefore picks NearestNeighborsSqrtApprox rather than GNAT (which needs a metric and never
        returns on Dubins distances), and planners that need symmetric motions can tell (see
        plannerRefusal()). Its default projection is every robot's (x, y), for KPIECE1 and other
        projection-based planners. */
    class MultiRobotStateSpace : public ompl::base::CompoundStateSpace
    {
    public:
        /** \brief One subspace per robot with the axle bounds \e axleBounds (x, y). */
        MultiRobotStateSpace(std::vector<RobotModel> robots, const ompl::base::RealVectorBounds &axleBounds,
                             double speed, double stepDuration);

        /** \brief The space of \e problem's robots; the axle bounds are the workspace bounds, grown by
            the footprint margin under BoundsPolicy::FootprintInside. */
        explicit MultiRobotStateSpace(const MultiRobotProblem &problem);

        ~MultiRobotStateSpace() override = default;

        /** \brief Number of robots. */
        std::size_t getRobotCount() const { return robots_.size(); }

        /** \brief The model of robot \e robot. */
        const RobotModel &getRobot(std::size_t robot) const { return robots_[robot]; }

        /** \brief All robot models, in order. */
        const std::vector<RobotModel> &getRobots() const { return robots_; }

        /** \brief The car space of robot \e robot. */
        const PushReedsSheppStateSpace &getRobotSpace(std::size_t robot) const;

        /** \brief The pose of robot \e robot in a joint state. */
        Pose2 getPose(const ompl::base::State *state, std::size_t robot) const;

        /** \brief Sets the pose of robot \e robot in a joint state (yaw normalised to [-pi, pi)). */
        void setPose(ompl::base::State *state, std::size_t robot, const Pose2 &pose) const;

        /** \brief Every robot's pose. */
        std::vector<Pose2> getPoses(const ompl::base::State *state) const;

        /** \brief Sets every robot's pose; throws ompl::Exception on a count mismatch. */
        void setPoses(ompl::base::State *state, const std::vector<Pose2> &poses) const;

        /** \brief The team's common speed, m/s. */
        double getSpeed() const { return speed_; }

        /** \brief Seconds per time step (one motion primitive). */
        double getStepDuration() const { return stepDuration_; }

        /** \brief True when every robot's space is a metric space (every robot may reverse). */
        bool isMetricSpace() const override;

        /** \brief True when every robot's distance is symmetric. */
        bool hasSymmetricDistance() const override;

        /** \brief True when every robot's interpolation is symmetric. */
        bool hasSymmetricInterpolate() const override;

        /** \brief Every robot space's checks, then OMPL's checks of the joint space minus what its robots
            cannot meet: interpolation retracing (ties between shortest curves, see
            PushReedsSheppStateSpace::sanityChecks()) and, with a forward-only robot, symmetry. */
        void sanityChecks() const override;

        /** \brief Registers the default projection: every robot's (x, y), in robot order, with cells of a
            twentieth of the workspace's extent. */
        void registerProjections() override;

        /** \brief The timed trajectories of a joint path on this space, as the motion validator
            checks it: along each edge every robot drives its own steering curve, all starting and ending
            together, the edge lasting as long as the longest curve at the team's speed (the others drive
            slower); one trajectory point per curve piece, gear from the piece, a wait for a robot whose
            curve is empty. Edges on which nobody moves take no time. */
        std::vector<Trajectory> timedTrajectories(const ompl::geometric::PathGeometric &path) const;

    private:
        std::vector<RobotModel> robots_;
        double speed_;
        double stepDuration_;
    };

    /** \brief The PushReedsSheppStateSpace parameters of \e robot: its wheelbase, and its steering limit and gear
        policy in both modes (a RobotModel is one driving phase). */
    PushReedsSheppStateSpace::Parameters carSpaceParameters(const RobotModel &robot);

    /** \brief The axle bounds of a problem's workspace (grown by the margin under FootprintInside). */
    ompl::base::RealVectorBounds axleBoundsOf(const Environment &environment);
}  // namespace ompl_pushr

#endif
