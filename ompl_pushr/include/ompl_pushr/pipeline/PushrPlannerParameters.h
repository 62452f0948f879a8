#ifndef OMPL_PUSHR_PIPELINE_PUSHR_PLANNER_PARAMETERS_H
#define OMPL_PUSHR_PIPELINE_PUSHR_PLANNER_PARAMETERS_H

#include <algorithm>

#include "ompl_pushr/assignment/ScenarioAssignment.h"
#include "ompl_pushr/multirobot/CLCBSParameters.h"
#include "ompl_pushr/plan/PlanValidator.h"
#include "ompl_pushr/state_spaces/CarKinematics.h"

namespace ompl_pushr
{
    /** \brief Every tunable of PushrPlanner, defaulting to the paper's values (Sec. IV-F, V) and the
        original code's geometry (docs/original-pushr.md §3.6). */
    struct PushrPlannerParameters
    {
        /** \name Profiles
            The car's geometry and the contact physics are the scenario's (Scenario::physics). The approach
            profile drives to the blocks, the push profile carries them, the back-off profile leaves a
            delivered block in later rounds. */
        ///@{
        /** \brief Speed of every plan, m/s (v_max). */
        double speed{kPaperSpeedLimit};
        /** \brief Seconds per CL-CBS step; 0 means automaticStepDuration(scenario.scale). */
        double stepDuration{0.0};
        /** \brief The finest step chosen automatically, s. The original planned at 1 / scale s; but the plans
            are continuous arcs checked continuously, so a finer step only deepens the search (at scale 4 twice
            the steps per metre, and CL-CBS's effort grows with the depth of every robot's search), while the
            scale keeps its other meaning, the task-assignment grid. */
        double finestAutomaticStep{0.5};
        double approachSteeringLimit{kPaperFreeSteeringLimit};  ///< rad, phi_max when not pushing
        double backOffSteeringLimit{kPaperFreeSteeringLimit};   ///< rad
        /** \brief The control margin, rad: pushes are planned at the stable-pushing limit of the scenario's
            physics minus this, so that the MPC, which may steer up to the stable limit, keeps authority to
            correct a car that drifts to the outside of a push arc (with the default physics: 0.17 - 0.02 =
            0.15 rad, a turning radius of 1.92 m). */
        double pushSteeringMargin{0.02};
        /** \brief Whether the approach of later rounds may reverse (the original's `backup` profile);
            the first approach and every push are forward only. */
        bool backOffReverse{true};
        ///@}

        /** \name The straight final stretches
            The approach ends with the bumper CarGeometry::pushStandoff() short of the block face, and the push
            ends with the block on the bumper centred on its goal. */
        ///@{
        /** \brief Length of the straight final approach and of the straight final push (m); CL-CBS plans
            to a pre-goal this far behind (docs/original-pushr.md §1.3). 0 disables the straights. */
        double finalStraightLength{0.5};
        /** \brief The shortest straight tried when the full one makes a robot's path much longer or
            impossible (m): with the pushing radius of 1.9 m a goal against a wall may leave no room for
            0.5 m. Each robot alone tries finalStraightLength, minus finalStraightStep, ... down to this. */
        double minFinalStraightLength{0.1};
        /** \brief Decrement between the straight lengths tried (m). */
        double finalStraightStep{0.1};
        /** \brief A longer straight is kept while the robot's solo duration stays within this many
            seconds of its fastest choice. */
        double straightSlack{2.0};
        /** \brief Wall-clock limit of one solo search of that choice, s. */
        double soloTimeLimit{1.0};
        /** \brief How far a car backs straight away from the block it delivered (m), so that the following
            segments start clear of it; 0 leaves the cars on their blocks. */
        double releaseDistance{0.1};
        ///@}

        /** \name Search */
        ///@{
        /** \brief The CL-CBS parameters of the forward-only segments (steering, reverse and footprints come
            from the profiles above). PuSHR's profile, with the Dubins shot tried from 10 footprint lengths
            as the original's forward-only profiles (docs/original-pushr.md §3.4): from 3 the lattice alone cannot
            line a pushing car up with goals against the workspace edge. */
        CLCBSParameters clcbs{forwardSearchParameters()};
        /** \brief The CL-CBS parameters of the approaches with back-off (reverse allowed): PuSHR's profile,
            the Reeds-Shepp shot from 3 footprint lengths as the original. */
        CLCBSParameters clcbsBackOff{CLCBSParameters::pushr()};
        /** \brief Wall-clock limit of one segment's search, s (all the tries below). */
        double segmentTimeLimit{30.0};
        /** \brief CL-CBS's first try at a segment, s. When it runs out, prioritized planning tries a few
            orders (priorityOrders()), prioritizedTimeLimit each, and then CL-CBS has the rest of
            segmentTimeLimit: in narrow workspaces the joint search can branch for minutes over conflicts that
            one robot waiting for another resolves. */
        double firstJointSearchLimit{5.0};
        /** \brief Wall-clock limit of one prioritized try, s. */
        double prioritizedTimeLimit{2.0};
        /** \brief Wall-clock limit of a round of two or more pushes, s. A round that fails (or runs out of it)
            is split: the first half of its pushes (in robot order) stay, the others get a round of their own
            right after, and planning goes on from the round's start. Pushes that cannot happen together
            (robots whose paths or parking places exclude each other) then happen one after the other. */
        double roundAttemptLimit{10.0};
        /** \brief Wall-clock limit of the whole planning, s (the termination condition given to
            PushrPlanner::plan() is honoured as well). */
        double totalTimeLimit{120.0};
        /** \brief ECBS-TA options (suboptimality w = 1.3, the paper's). */
        AssignmentOptions assignment;
        /** \brief Use the scenario's given assignment (format A; round robin over the robots for
            format B, as the original's baselines) instead of ECBS-TA. */
        bool useGivenAssignment{false};
        ///@}

        /** \brief Options of the plan validator run on every segment. */
        PlanValidatorOptions validation;

        /** \brief The CL-CBS step for a scenario of \e scale: stepDuration, or when it is 0, 1 / scale but no
            finer than finestAutomaticStep. */
        double planningStepDuration(double scale) const
        {
            return stepDuration > 0.0 ? stepDuration : std::max(1.0 / scale, finestAutomaticStep);
        }

        /** \brief PuSHR's CL-CBS profile with the original's Dubins-shot range for forward-only search. */
        static CLCBSParameters forwardSearchParameters()
        {
            CLCBSParameters parameters = CLCBSParameters::pushr();
            parameters.analyticExpansionFactor = 10.0;
            return parameters;
        }
    };
}  // namespace ompl_pushr

#endif
