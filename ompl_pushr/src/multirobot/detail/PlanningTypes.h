#ifndef OMPL_PUSHR_MULTIROBOT_DETAIL_PLANNING_TYPES_H
#define OMPL_PUSHR_MULTIROBOT_DETAIL_PLANNING_TYPES_H

#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include <ompl/base/spaces/SE2StateSpace.h>

#include "ompl_pushr/multirobot/CLCBSParameters.h"
#include "ompl_pushr/multirobot/RobotModel.h"
#include "SweptFootprint.h"

namespace ompl_pushr::detail
{
    /** \brief One motion primitive of a robot, precomputed: end pose in the start frame and cost. */
    struct Primitive
    {
        ArcMotion motion;
        double dx{0.0}, dy{0.0}, dyaw{0.0};
        double baseCost{0.0};  ///< step length x turning and reversing multipliers
        int turn{0};           ///< +1 left, 0 straight, -1 right
        int gear{1};           ///< +1 forward, -1 reverse
    };

    /** \brief Everything the low level needs about one robot, computed once per search. */
    struct RobotPlanningModel
    {
        RobotModel model;
        double turningRadius{1.0};
        double headingStep{0.0};  ///< heading change of one arc step
        double yawResolution{0.0};
        int yawBins{1};
        std::vector<Primitive> primitives;
        double innerRadius{0.0};             ///< smallest axle-to-edge distance of the footprint
        double robotInflation{0.0};          ///< footprint inflation in robot-robot checks
        double shotRadius{0.0};              ///< analytic expansion is tried closer than this to the goal
        double steeringHeuristicRange{0.0};  ///< the steering distance is evaluated closer than this
        /** \brief Reeds-Shepp space of the robot's radius (reverse allowed; forward-only robots steer
            with shortestDubinsCurve() and leave this empty). */
        std::shared_ptr<ompl::base::SE2StateSpace> steering;
        bool reedsShepp{false};

        SweptFootprint staticSweep(const PoseFrame &pose, const ArcMotion &motion) const
        {
            return makeSwept(model.footprint, 0.0, pose, motion);
        }
        SweptFootprint robotSweep(const PoseFrame &pose, const ArcMotion &motion) const
        {
            return makeSwept(model.footprint, robotInflation, pose, motion);
        }
        SweptFootprint robotSweep(const Pose2 &pose, const ArcMotion &motion) const
        {
            return makeSwept(model.footprint, robotInflation, pose, motion);
        }
    };

    /** \brief CL-CBS's cost of one driving step of signed \e length: |length| times the turning penalty
        for an arc (\e turn != 0), the hard-turning one for a left-right switch, the reversing one in
        reverse (\e gear < 0) and the direction-change one for a gear switch (\e lastGear 0 = none yet). */
    inline double motionCost(const CLCBSParameters &p, double length, int turn, int gear, int lastTurn, int lastGear)
    {
        double cost = std::abs(length);
        if (turn != 0)
            cost *= p.penaltyTurning;
        if (turn * lastTurn < 0)
            cost *= p.penaltyHardTurning;
        if (gear < 0)
            cost *= p.penaltyReversing;
        if (lastGear != 0 && gear != lastGear)
            cost *= p.penaltyDirectionChange;
        return cost;
    }

    /** \brief The low level's cost of a sequence of motions from a start: driving steps by motionCost(),
        a wait one step length (waits leave the last turn and gear as they were). */
    inline double motionsCost(const CLCBSParameters &p, double stepLength, const std::vector<ArcMotion> &motions)
    {
        double cost = 0.0;
        int lastTurn = 0, lastGear = 0;
        for (const ArcMotion &motion : motions)
        {
            if (motion.isStill())
            {
                cost += stepLength;
                continue;
            }
            const int turn = motion.curvature > 0.0 ? 1 : (motion.curvature < 0.0 ? -1 : 0);
            const int gear = motion.length < 0.0 ? -1 : 1;
            cost += motionCost(p, motion.length, turn, gear, lastTurn, lastGear);
            lastTurn = turn;
            lastGear = gear;
        }
        return cost;
    }

    /** \brief Search-wide values derived from the problem and the parameters. */
    struct SearchSettings
    {
        CLCBSParameters parameters;
        double stepLength{0.0};
        double sweepResolution{0.0};  ///< of robot-robot checks that are not closed-form
        double xyResolution{0.0};
        double goalPositionTolerance{0.0};
        double goalYawTolerance{0.0};
        double keyOriginX{0.0}, keyOriginY{0.0};
        std::uint64_t keyCellsX{1}, keyCellsY{1};
    };

    /** \brief A robot's planned motion: poses at steps 0..arrival, the motion leaving each, and its
        search cost. After its arrival the robot waits at its last pose forever. */
    struct AgentPath
    {
        std::vector<Pose2> poses;
        std::vector<ArcMotion> motions;  ///< motions[k] joins poses[k] and poses[k + 1]
        double cost{0.0};
        std::uint64_t id{0};  ///< unique within a search: paths are immutable, so an id names a path

        int arrival() const { return static_cast<int>(poses.size()) - 1; }
        const Pose2 &poseAt(int step) const { return poses[std::min<std::size_t>(step, poses.size() - 1)]; }
        ArcMotion motionAt(int step) const
        {
            return step < static_cast<int>(motions.size()) ? motions[step] : ArcMotion{};
        }
        std::size_t memoryBytes() const
        {
            return sizeof(AgentPath) + poses.capacity() * sizeof(Pose2) + motions.capacity() * sizeof(ArcMotion);
        }
    };

    /** \brief A CBS constraint: keep clear of \e box at every instant of steps [from, to]. The box
        is already inflated (robot inflation and sweep resolution). */
    struct Constraint
    {
        BoxFrame box;
        int from{0};
        int to{0};
    };

    /** \brief One robot's constraints indexed by step: activeAt(s) lists those with from <= s <= to. */
    class ConstraintTable
    {
    public:
        void assign(std::vector<Constraint> constraints)
        {
            constraints_ = std::move(constraints);
            lastStep_ = -1;
            for (const Constraint &c : constraints_)
                lastStep_ = std::max(lastStep_, c.to);
            byStep_.assign(static_cast<std::size_t>(lastStep_ + 1), {});
            for (std::uint32_t i = 0; i < constraints_.size(); ++i)
                for (int s = std::max(0, constraints_[i].from); s <= constraints_[i].to; ++s)
                    byStep_[s].push_back(i);
        }

        const std::vector<std::uint32_t> &activeAt(int step) const
        {
            static const std::vector<std::uint32_t> none;
            return step >= 0 && step <= lastStep_ ? byStep_[step] : none;
        }

        const Constraint &operator[](std::uint32_t i) const { return constraints_[i]; }
        const std::vector<Constraint> &all() const { return constraints_; }
        int lastStep() const { return lastStep_; }
        bool empty() const { return constraints_.empty(); }

    private:
        std::vector<Constraint> constraints_;
        std::vector<std::vector<std::uint32_t>> byStep_;
        int lastStep_{-1};
    };

    /** \brief Robots planned earlier, as moving obstacles: per step the sweep of each one's motion
        (a wait once it has arrived), and beyond the horizon everyone parked at their goals. */
    class MovingObstacles
    {
    public:
        void add(const AgentPath &path, const Footprint &footprint, double inflation)
        {
            // Robots already here are parked at their goals beyond the old horizon.
            for (int step = horizon_; step < path.arrival(); ++step)
            {
                sweeps_.push_back(parked_);
                frames_.push_back(parkedFrames_);
            }
            horizon_ = std::max(horizon_, path.arrival());
            for (int step = 0; step < horizon_; ++step)
            {
                const SweptFootprint swept = makeSwept(footprint, inflation, path.poseAt(step), path.motionAt(step));
                sweeps_[step].push_back(swept);
                frames_[step].push_back(frameAt(swept, 0.0, 0.0));
            }
            const SweptFootprint last = makeSwept(footprint, inflation, path.poses.back(), {});
            parked_.push_back(last);
            parkedFrames_.push_back(frameAt(last, 0.0, 0.0));
            ++count_;
        }

        /** \brief The sweeps of step \e step (motion from step to step + 1). */
        const std::vector<SweptFootprint> &sweepsAt(int step) const
        {
            return step < horizon_ ? sweeps_[step] : parked_;
        }

        /** \brief The footprints at instant \e instant. */
        const std::vector<BoxFrame> &framesAt(int instant) const
        {
            return instant < horizon_ ? frames_[instant] : parkedFrames_;
        }

        /** \brief Boxes of the robots parked for good (from the horizon on). */
        const std::vector<BoxFrame> &parkedFrames() const { return parkedFrames_; }
        const std::vector<SweptFootprint> &parkedSweeps() const { return parked_; }

        /** \brief First step from which nothing moves any more. */
        int horizon() const { return horizon_; }
        bool empty() const { return count_ == 0; }

    private:
        std::size_t count_{0};
        int horizon_{0};
        std::vector<std::vector<SweptFootprint>> sweeps_;
        std::vector<std::vector<BoxFrame>> frames_;
        std::vector<SweptFootprint> parked_;
        std::vector<BoxFrame> parkedFrames_;
    };
}  // namespace ompl_pushr::detail

#endif
