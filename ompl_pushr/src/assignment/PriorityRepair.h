// Private to the assignment library: ECBS-TA's repair and improvement of a set of plans by replanning
// robots one at a time against all the others as hard obstacles (prioritized planning).
#ifndef OMPL_PUSHR_ASSIGNMENT_SRC_PRIORITY_REPAIR_H
#define OMPL_PUSHR_ASSIGNMENT_SRC_PRIORITY_REPAIR_H

#include <climits>
#include <cstddef>
#include <memory>
#include <optional>
#include <random>
#include <vector>

#include <ompl/base/PlannerTerminationCondition.h>

#include "LowLevelSearch.h"
#include "SearchTypes.h"
#include "ompl_pushr/assignment/GridDistanceCache.h"

namespace ompl_pushr::ecbsta
{
    /** Replans robots optimally, one at a time, each against the current plans of all the others as
        hard obstacles. Every plan it returns is conflict-free with the plans it was planned against. */
    class PriorityRepair
    {
    public:
        PriorityRepair(const GridDistanceCache &distances, const std::vector<TaskCells> &tasks,
                       std::vector<int> startCells, bool goalWaitsFree,
                       const ompl::base::PlannerTerminationCondition &ptc);

        /** An optimal path for \e robot doing \e task that meets none of \e obstacles and costs at
            most \e costLimit; null if there is none or the termination condition fired (then
            aborted()). */
        std::shared_ptr<AgentPlan> replan(const OccupancyGrid &obstacles, std::size_t robot, int task,
                                          long costLimit = INT_MAX);

        /** Drops the plans of \e order, then replans them in that order against everything planned,
            the replanned robots costing at most \e budget together; no robot i costs less than
            \e leastCost[i], which limits the earlier ones. False (plans partly replanned) if one has
            no such path; then \e failed (if given) is its position in \e order. */
        bool replanInOrder(PlanSet &plans, const std::vector<std::size_t> &order, long budget,
                           const std::vector<long> &leastCost, std::size_t *failed = nullptr);

        /** Best-response sweeps over all robots in index order: a robot takes its optimal path against
            the others when that is cheaper. Stops after \e sweeps sweeps or a sweep without a change.
            Conflict-free plans stay conflict-free. Returns the total cost saved. */
        long improve(PlanSet &plans, unsigned int sweeps);

        /** Large-neighbourhood search on conflict-free plans: up to \e iterations times, replans a
            random group of robots in a random order and keeps the result if the total cost falls.
            Stops once the total is at most \e target. Returns the total cost saved. */
        long reduce(PlanSet &plans, long target, unsigned int iterations, std::mt19937 &random,
                    const std::vector<long> &leastCost);

        bool aborted() const { return aborted_; }
        std::size_t expansions() const { return expansions_; }

    private:
        /** The plans (null entries skipped, \e except too) as obstacles; none if the grid would be
            larger than OccupancyGrid::fits allows (the repair and improvement then do nothing). */
        std::optional<OccupancyGrid> obstaclesOf(const PlanSet &plans, std::size_t except) const;

        /** A group of robots to replan together: alternately the most delayed robot (drawn with
            probability by delay) with the robots that use the cells of its unobstructed path, and a
            random group. */
        std::vector<std::size_t> neighbourhood(const PlanSet &plans, std::size_t size, std::mt19937 &random,
                                               const std::vector<long> &leastCost);

        const GridDistanceCache &distances_;
        const std::vector<TaskCells> &tasks_;
        std::vector<int> startCells_;
        bool goalWaitsFree_;
        const ompl::base::PlannerTerminationCondition &ptc_;
        /** No soft conflicts to count: the obstacles keep a replanned robot clear of everyone. */
        const ReservationTable nobody_;
        bool aborted_{false};
        std::size_t expansions_{0};
        std::size_t neighbourhoodsDrawn_{0};
    };
}  // namespace ompl_pushr::ecbsta

#endif
