#ifndef OMPL_PUSHR_PLAN_PLAN_VALIDATOR_H
#define OMPL_PUSHR_PLAN_PLAN_VALIDATOR_H

#include <cstddef>
#include <vector>

#include "ompl_pushr/multirobot/MultiRobotProblem.h"
#include "ompl_pushr/plan/PlanViolation.h"
#include "ompl_pushr/plan/Trajectory.h"

namespace ompl_pushr
{
    /** \brief Options of the continuous plan checks, validatePlan() and checkPlan(). */
    struct PlanValidatorOptions
    {
        /** \brief Slack on pose, arc and time comparisons, in metres, radians and seconds. */
        double tolerance{1e-6};
        /** \brief Bodies closer than this (metres) are in contact: the check is exact up to it. The block a car
            pushes or has just delivered may touch the car, so for that pair the block counts as shrunk by
            twice this much. */
        double contactTolerance{1e-4};
        /** \brief Seconds of plan per broadphase window: pairs are only examined in windows in which their
            swept bounding boxes meet. A tuning knob, not an accuracy one. */
        double broadphaseWindow{1.0};
        /** \brief Seconds between the samples that follow a contact until it ends, so that one contact is
            reported once (detection itself is continuous). */
        double contactFollowStep{0.01};
        /** \brief How closely (metres) PlanValidationReport::minRobotDistance approximates the true least
            distance between two robots. */
        double clearanceResolution{0.01};
        /** \brief Robots farther apart than this (metres) are not measured for minRobotDistance. */
        double clearanceHorizon{1.0};
        /** \brief Whether every robot must end at its goal (validatePlan() of a multi-robot problem). */
        bool requireGoals{true};
        /** \brief How many violations are described in PlanValidationReport::violations (all are counted). */
        std::size_t maxReportedViolations{20};
    };

    /** \brief Re-checks a multi-robot plan independently of the planner that made it, continuously in time.

        The geometry is FCL's (boxes for footprints and box obstacles, spheres for discs, all in one
        plane) and the motion model is rebuilt from the poses, so a bug in the planners' own 2-D collision
        code or motion primitives shows up here instead of being confirmed by it. Checked:
        - one trajectory per robot, starting at its start at t = 0, times strictly increasing;
        - every step one car motion: a wait (no movement), or a straight or a single circular arc
          reconstructed from the two poses (reconstructArc()), driven in the point's gear, with radius at
          least the robot's minimum turning radius, reverse only if the robot allows it, and arc length at
          most speed * duration;
        - the swept footprint never leaves the workspace (per the Environment's bounds policy and margin):
          every footprint corner's path along an arc is a circle arc, whose extremes are exact;
        - no footprint ever overlaps an obstacle or another robot's footprint, at any instant: conservative
          advancement from exact FCL distances (a separation d lets two bodies whose points move at most
          s1 and s2 m/s run d / (s1 + s2) seconds before they can touch), with pairs pruned by a broadphase
          over time windows; a robot whose trajectory has ended waits at its last pose;
        - every robot's last pose within the problem's goal tolerances (if \e requireGoals).

        This is the multi-robot-problem counterpart of checkPlan() (which checks a PuSHR plan against its
        scenario) and shares its continuous core. */
    PlanValidationReport validatePlan(const MultiRobotProblem &problem, const std::vector<Trajectory> &trajectories,
                                      const PlanValidatorOptions &options = {});
}  // namespace ompl_pushr

#endif
