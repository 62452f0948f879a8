#ifndef OMPL_PUSHR_PIPELINE_PARKING_H
#define OMPL_PUSHR_PIPELINE_PARKING_H

#include <utility>
#include <vector>

#include "ompl_pushr/pipeline/SegmentRequest.h"

namespace ompl_pushr
{
    /** \brief Where robots without a task may wait: parking is a choice of the planner, never a reason for
        "infeasible". A robot that has no task in a segment and stands where a mover's goal is, or on a
        place a pending push needs (\e reserved: the cars behind and at the goals of the blocks not yet
        delivered), is sent to the nearest free parking pose: straight back along its heading, straight
        ahead, or its start pose, whichever of those is first free of the world, the reserved places, the
        movers' goals and the other robots. It then moves in the segment with \e model (reverse allowed)
        and its motion is labelled BackOff. */
    class Parking
    {
    public:
        Parking(std::vector<Pose2> homes, RobotModel model) : homes_(std::move(homes)), model_(std::move(model)) {}

        /** \brief Sends the robots of \e request that are \e idle and in the way (or, with \e everyone, all
            idle robots) to parking poses; returns how many were sent. \e reserved[k]: the places robot k must
            keep clear of (those of other robots' pending pushes). */
        unsigned assign(SegmentRequest &request, const std::vector<bool> &idle,
                        const std::vector<std::vector<OrientedBox>> &reserved, bool everyone = false) const;

    private:
        bool inTheWay(const SegmentRequest &request, std::size_t k, const std::vector<OrientedBox> &reserved) const;
        bool freeSpot(const SegmentRequest &request, std::size_t k, const Pose2 &pose,
                      const std::vector<OrientedBox> &reserved) const;

        std::vector<Pose2> homes_;
        RobotModel model_;
    };
}  // namespace ompl_pushr

#endif
