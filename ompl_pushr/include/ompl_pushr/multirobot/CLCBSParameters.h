#ifndef OMPL_PUSHR_MULTIROBOT_CLCBS_PARAMETERS_H
#define OMPL_PUSHR_MULTIROBOT_CLCBS_PARAMETERS_H

#include <cstddef>
#include <string>

namespace ompl_pushr
{
    /** \brief Tunables of CL-CBS and of the prioritized planner that shares its low level.

        Step costs follow CL-CBS (docs/original-pushr.md §3.3): a primitive costs its arc length (one step
        length; a wait costs one step length too) multiplied by \e penaltyTurning for an arc,
        \e penaltyHardTurning for a left-right switch, \e penaltyReversing for a reverse move and
        \e penaltyDirectionChange for a forward-reverse switch. With every penalty >= 1 and a weight
        of 1 the heuristic is admissible. The defaults are PuSHR's final car_params.yaml profile
        (clcbs_ros 686d612); originalBenchmark() gives the original CL-CBS's config.yaml values. */
    struct CLCBSParameters
    {
        /** \brief Inflation of the low-level heuristic (weighted A*); 1 keeps it admissible. */
        double heuristicWeight{2.0};
        /** \brief Cost multiplier of an arc primitive. */
        double penaltyTurning{1.0};
        /** \brief Extra multiplier when the steering switches between left and right. */
        double penaltyHardTurning{1.0};
        /** \brief Cost multiplier of a reverse primitive. */
        double penaltyReversing{200.0};
        /** \brief Extra multiplier when the gear switches between forward and reverse. */
        double penaltyDirectionChange{2.0};
        /** \brief How many steps after the conflict a CBS constraint stays active: the constrained
            robot must keep clear of the other's footprint from the conflict step to that step plus
            \e constraintSteps (the original's constraintWaitTime). */
        unsigned constraintSteps{2};
        /** \brief Metres added on every side of every footprint in robot-robot checks (conflicts,
            constraints and robots planned earlier): a margin for tracking errors. Obstacle checks
            use the problem's footprints. */
        double footprintInflation{0.0};
        /** \brief 0: plan all robots jointly; k > 0: plan groups of k robots one after the other, each
            group treating the groups before it as moving obstacles (parked at their goals forever)
            and the robots after it as parked at their starts. */
        unsigned batchSize{0};
        /** \brief Also detect robot-robot overlaps between time steps (swept footprints). Without it
            robots are compared at the step instants only, which a finely sampling plan validator
            may reject. */
        bool checkBetweenSteps{true};
        /** \brief Try the analytic Reeds-Shepp / Dubins shot to the goal from nodes closer than this
            many footprint lengths (front + back); 0 disables it (pure primitive search). */
        double analyticExpansionFactor{3.0};
        /** \brief The heuristic's Reeds-Shepp / Dubins term is evaluated within this many turning radii
            of the goal (beyond, the Euclidean term is within a few radii of it and far cheaper);
            infinity = everywhere. */
        double steeringHeuristicRange{6.0};
        /** \brief Closed-set cell size in x and y, metres; 0 = the step length. */
        double closedSetXYResolution{0.0};
        /** \brief Closed-set cell size in yaw, radians; 0 = the robot's heading change per arc step. */
        double closedSetYawResolution{0.0};
        /** \brief Resolution of the one swept check that is not closed-form, metres: two robots that
            turn by different angles in the same step are compared by bisection on the exact distance
            of their footprints, and footprints closer than this at some instant count as touching.
            Every other swept check (obstacles, workspace bounds, constraints, parked robots, robots
            turning alike) is exact. 0 = 0.1 % of the shortest footprint length. */
        double sweepTolerance{0.0};
        /** \brief High-level expansions of a group's constraint tree before the group is handed to a
            priority-based search (PBS) for at most \e priorityNodeBudget expansions; if that finds
            nothing, the constraint tree starts again without a budget. 0 = constraint tree only. */
        std::size_t priorityAfterExpansions{0};
        /** \brief Expansion budget of the priority-based search (see \e priorityAfterExpansions). */
        std::size_t priorityNodeBudget{2000};
        /** \brief Node cap of one low-level search (bounds its memory: ~120 bytes per node). */
        std::size_t lowLevelNodeLimit{1000000};
        /** \brief Approximate cap on the constraint tree's memory, megabytes. With the low level's node
            cap and the per-robot pose caches (64 MB in all) a search stays under ~750 MB. */
        double memoryLimitMB{512.0};
        /** \brief Low-level expansions between two evaluations of the termination condition. */
        std::size_t terminationCheckInterval{128};

        /** \brief PuSHR's final profile (the defaults). */
        static CLCBSParameters pushr();

        /** \brief The original CL-CBS benchmark configuration (APRIL-ZJU/CL-CBS src/config.yaml):
            penalties turning 1.5, reversing 2.0, change of direction 2.0, no hard-turning penalty,
            constraints of 2 steps, batches of 10, and the heuristic weight and the priority-based
            search after 10 constraint-tree expansions that this implementation is benchmarked with. */
        static CLCBSParameters originalBenchmark();

        /** \brief An empty string if every value is usable, else what is wrong (first problem). */
        std::string validate() const;
    };
}  // namespace ompl_pushr

#endif
