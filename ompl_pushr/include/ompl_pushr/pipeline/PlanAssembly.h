#ifndef OMPL_PUSHR_PIPELINE_PLAN_ASSEMBLY_H
#define OMPL_PUSHR_PIPELINE_PLAN_ASSEMBLY_H

#include <vector>

#include "ompl_pushr/pipeline/SegmentPlanners.h"
#include "ompl_pushr/scenario/Scenario.h"

namespace ompl_pushr
{
    /** \brief The synchronisation of PushrPlanner: planned segments are appended to a Plan one after the
        other on a common clock (every robot starts a segment when the previous one is over for all), and
        the world they leave behind (robot and block poses) is what the next segment starts from. */
    class PlanAssembly
    {
    public:
        /** \brief Starts \e plan's trajectories at the scenario's start poses, at t = 0. */
        PlanAssembly(const Scenario &scenario, Plan &plan);

        /** \brief Where the robots are at the start of the next segment. */
        const std::vector<Pose2> &robotPoses() const { return robotPoses_; }
        /** \brief Where the blocks are at the start of the next segment. */
        const std::vector<Pose2> &blockPoses() const { return blockPoses_; }
        /** \brief The plan clock at the start of the next segment, s. */
        double clock() const { return clock_; }

        /** \brief Block \e b has been pushed onto its goal. */
        void deliver(int block, const Pose2 &goal) { blockPoses_[block] = goal; }

        /** \brief Labels the segment's motion with the request's phases, appends it to the plan's
            trajectories and segments, and advances the clock and the robot poses. */
        void append(SegmentRequest request, SegmentResult result);

        /** \brief Ends every trajectory stopped and waiting, and sets the plan's makespan. */
        void finish();

        /** \brief Everything the assembly and its plan hold now, to go back to with restore(). */
        struct Checkpoint
        {
            std::vector<Trajectory> trajectories;
            std::vector<PlanSegment> segments;
            std::vector<Pose2> robotPoses;
            std::vector<Pose2> blockPoses;
            double clock{0.0};
        };
        Checkpoint checkpoint() const;
        /** \brief Forgets every segment appended (and block delivered) since \e checkpoint was taken. */
        void restore(Checkpoint checkpoint);

    private:
        Plan &plan_;
        std::vector<Pose2> robotPoses_;
        std::vector<Pose2> blockPoses_;
        double clock_{0.0};
    };
}  // namespace ompl_pushr

#endif
