#ifndef OMPL_PUSHR_PLAN_DETAIL_BLOCK_TRACKER_H
#define OMPL_PUSHR_PLAN_DETAIL_BLOCK_TRACKER_H

#include <array>
#include <cstddef>
#include <vector>

#include "detail/MotionModel.h"
#include "detail/ViolationLog.h"
#include "ompl_pushr/plan/PlanChecker.h"

namespace ompl_pushr::plan_check
{
    /** How messages name a block: "block task2", "block3". */
    std::string blockLabel(const Scenario &scenario, int block);

    /** One push read from a plan: robot \e robot carries block \e block on the steps leaving its trajectory
        points firstPoint .. endPoint - 1, from start to end; the block rides at \e offset in the car's frame
        (where it was when the push began) and is left at restAfter. */
    struct Carry
    {
        int robot{0};
        int block{0};
        std::size_t firstPoint{0};
        std::size_t endPoint{0};
        double start{0.0};
        double end{0.0};
        Pose2 offset;
        Pose2 restAfter;
    };

    /** Where every block is when: from the scenario's starts through the pushes the plan states. Robot i's
        k-th push is its k-th run of Push-phase points (Wait points inside it included, ended by its next
        Approach or BackOff point or by the end of its trajectory), and it carries blocksOfRobot[i][k]. A
        block is on the bumper when its push starts or the push is reported (PushOffBumper); either way it
        rides rigidly at the offset it had then, and rests where it is left. */
    class BlockTracker
    {
    public:
        /** \e points[i]: how many leading points of robot i's trajectory are checked (0: none). */
        BlockTracker(const Scenario &scenario, const Plan &plan, const std::vector<std::size_t> &points,
                     const PlanCheckerOptions &options, ViolationLog &log);

        /** Robot \e robot's pushes in time order. */
        const std::vector<Carry> &carriesOf(int robot) const { return carries_[robot]; }

        /** The push \e robot is in on the step leaving \e point, or nullptr. */
        const Carry *carryAt(int robot, std::size_t point) const;

        /** The blocks \e robot may touch (never penetrate) on the step leaving \e point: the one it has just
            delivered and the next one it pushes (-1 where there is none). */
        std::array<int, 2> touchableAt(int robot, std::size_t point) const;

        /** Block \e block as a mover over [begin, end]: at rest (shape set 0, or the set 1 shrunk by twice
            \e contactTolerance for the car that may touch it), absent while carried. */
        Mover blockMover(int block, double begin, double end, double contactTolerance) const;

        /** BlockGoalMissed for every block left farther than \e tolerance from its goal. */
        void checkGoals(double tolerance, double end, ViolationLog &log) const;

    private:
        void readCarries(const Plan &plan, const std::vector<std::size_t> &points, ViolationLog &log);
        void followBlocks(const Plan &plan, const PlanCheckerOptions &options, ViolationLog &log);
        void checkOnBumper(const Carry &carry, const PlanCheckerOptions &options, ViolationLog &log) const;

        const Scenario &scenario_;
        const CarGeometry car_;
        std::vector<std::vector<Carry>> carries_;
        /** Each block's pushes in time order (robot, index into carries_[robot]). */
        std::vector<std::vector<std::pair<int, std::size_t>>> pushesOf_;
    };
}  // namespace ompl_pushr::plan_check

#endif
