#ifndef OMPL_PUSHR_PIPELINE_SEGMENT_REQUEST_H
#define OMPL_PUSHR_PIPELINE_SEGMENT_REQUEST_H

#include <cstddef>
#include <string>
#include <vector>

#include "ompl_pushr/multirobot/CLCBSParameters.h"
#include "ompl_pushr/multirobot/MultiRobotProblem.h"
#include "ompl_pushr/plan/Plan.h"

namespace ompl_pushr
{
    /** \brief One synchronised segment PushrPlanner asks for: the multi-robot problem over all robots, who
        moves in it, and how the motion is labelled in the plan. Robots that do not move are obstacles of
        their footprint for the others and wait. */
    struct SegmentRequest
    {
        SegmentKind kind{SegmentKind::Approach};
        unsigned round{0};
        /** \brief Starts, goals and models of every robot; the world of this segment. */
        MultiRobotProblem problem;
        /** \brief moving[i]: robot i has a goal other than its start. */
        std::vector<bool> moving;
        /** \brief The phase the plan labels the movers' motion with. */
        Phase phase{Phase::Approach};
        /** \brief Label a reverse run the robots start with as BackOff (approaches of later rounds). */
        bool leadingReverseIsBackOff{false};
        /** \brief parking[i]: robot i has no task here and only leaves a spot the others need (its whole
            motion is labelled BackOff). */
        std::vector<bool> parking;
        /** \brief The CL-CBS parameters, if the segment needs a search. */
        CLCBSParameters search;

        /** \brief Sets robot \e i's goal; it moves iff the goal differs from its start. */
        void setGoal(std::size_t i, const Pose2 &goal);

        /** \brief Whether any robot moves. */
        bool anyoneMoves() const;

        /** \brief "round 2 push", for messages. */
        std::string label() const;
    };
}  // namespace ompl_pushr

#endif
