#include "LowLevelSearch.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>
#include <string>
#include <tuple>
#include <unordered_set>

namespace ompl_pushr::ecbsta
{
    namespace
    {
        // Tables larger than this many entries are kept sparse.
        constexpr std::size_t kDenseTableLimit = std::size_t(1) << 23;

        std::uint64_t cellTimeKey(int time, int cell)
        {
            return (static_cast<std::uint64_t>(time) << 32) | static_cast<std::uint32_t>(cell);
        }

        // Exact for grids below 2^21 cells and times below 2^22 steps (ECBSTA checks the grid size).
        std::uint64_t moveKey(int time, int from, int to)
        {
            return (static_cast<std::uint64_t>(time) << 42) | (static_cast<std::uint64_t>(from) << 21) |
                   static_cast<std::uint64_t>(to);
        }
    }  // namespace

    ReservationTable::ReservationTable(std::size_t cellCount, const PlanSet &plans, std::size_t excluded,
                                       const std::vector<TaskCells> &tasks)
        : cellCount_(cellCount), restCounts_(cellCount, 0)
    {
        for (std::size_t j = 0; j < plans.size(); ++j)
            if (j != excluded && plans[j])
                horizon_ = std::max(horizon_, plans[j]->restTime());
        dense_ = cellCount * static_cast<std::size_t>(horizon_) <= kDenseTableLimit;
        if (dense_)
            denseCounts_.assign(cellCount * static_cast<std::size_t>(horizon_), 0);
        for (std::size_t j = 0; j < plans.size(); ++j)
        {
            if (j == excluded || !plans[j])
                continue;
            const AgentPlan &plan = *plans[j];
            for (int t = 0; t < horizon_; ++t)
            {
                const int cell = plan.cellAt(t);
                if (dense_)
                    ++denseCounts_[static_cast<std::size_t>(t) * cellCount + static_cast<std::size_t>(cell)];
                else
                    ++sparseCounts_[cellTimeKey(t, cell)];
            }
            ++restCounts_[static_cast<std::size_t>(plan.cells.back())];
            for (int t = 0; t < plan.restTime(); ++t)
            {
                const int from = plan.cells[static_cast<std::size_t>(t)];
                const int to = plan.cells[static_cast<std::size_t>(t) + 1];
                if (from != to)
                    ++moves_[moveKey(t, from, to)];
            }
            if (plan.task >= 0 && tasks[static_cast<std::size_t>(plan.task)].holdsBlock)
            {
                if (pickupTimesByCell_.empty())
                    pickupTimesByCell_.resize(cellCount);
                pickupTimesByCell_[static_cast<std::size_t>(tasks[static_cast<std::size_t>(plan.task)].pickupCell())]
                    .push_back(plan.pickupTime);
            }
        }
    }

    int ReservationTable::occupancy(int time, int cell) const
    {
        if (time >= horizon_)
            return restCounts_[static_cast<std::size_t>(cell)];
        if (dense_)
            return denseCounts_[static_cast<std::size_t>(time) * cellCount_ + static_cast<std::size_t>(cell)];
        const auto found = sparseCounts_.find(cellTimeKey(time, cell));
        return found == sparseCounts_.end() ? 0 : found->second;
    }

    int ReservationTable::swaps(int time, int from, int to) const
    {
        if (time >= horizon_ || moves_.empty())
            return 0;
        const auto found = moves_.find(moveKey(time, to, from));
        return found == moves_.end() ? 0 : found->second;
    }

    int ReservationTable::pendingBlocks(int time, int cell) const
    {
        if (pickupTimesByCell_.empty() || time < 1)
            return 0;
        int count = 0;
        for (int pickupTime : pickupTimesByCell_[static_cast<std::size_t>(cell)])
            if (time < pickupTime)
                ++count;
        return count;
    }

    int ReservationTable::conflictsAfter(int time, int cell) const
    {
        int conflicts = restCounts_[static_cast<std::size_t>(cell)];
        for (int t = time + 1; t < horizon_; ++t)
            conflicts += occupancy(t, cell);
        if (!pickupTimesByCell_.empty())
            for (int pickupTime : pickupTimesByCell_[static_cast<std::size_t>(cell)])
                if (pickupTime > time + 1)
                    ++conflicts;
        return conflicts;
    }

    OccupancyGrid::OccupancyGrid(std::size_t cellCount, const std::vector<TaskCells> &tasks)
        : cellCount_(cellCount), tasks_(tasks), restOwner_(cellCount, -1), pickupTimes_(cellCount)
    {
    }

    bool OccupancyGrid::fits(std::size_t cellCount, int horizon)
    {
        return horizon <= 0 || cellCount <= kDenseTableLimit / static_cast<std::size_t>(horizon);
    }

    void OccupancyGrid::grow(int horizon)
    {
        if (!fits(cellCount_, horizon))
            throw std::length_error("occupancy grid of " + std::to_string(cellCount_) + " cells x " +
                                    std::to_string(horizon) + " steps");
        owner_.resize(static_cast<std::size_t>(horizon) * cellCount_, -1);
        for (int t = horizon_; t < horizon; ++t)
            for (std::size_t cell = 0; cell < cellCount_; ++cell)
                owner_[static_cast<std::size_t>(t) * cellCount_ + cell] = restOwner_[cell];
        horizon_ = horizon;
    }

    void OccupancyGrid::add(std::size_t robot, const AgentPlan &plan)
    {
        if (plan.restTime() > horizon_)
            grow(plan.restTime());
        for (int t = 0; t < horizon_; ++t)
            owner_[static_cast<std::size_t>(t) * cellCount_ + static_cast<std::size_t>(plan.cellAt(t))] =
                static_cast<int>(robot);
        restOwner_[static_cast<std::size_t>(plan.cells.back())] = static_cast<int>(robot);
        if (plan.task >= 0 && tasks_[static_cast<std::size_t>(plan.task)].holdsBlock)
            pickupTimes_[static_cast<std::size_t>(tasks_[static_cast<std::size_t>(plan.task)].pickupCell())].push_back(
                plan.pickupTime);
    }

    void OccupancyGrid::remove(std::size_t robot, const AgentPlan &plan)
    {
        const int who = static_cast<int>(robot);
        for (int t = 0; t < horizon_; ++t)
        {
            int &owner = owner_[static_cast<std::size_t>(t) * cellCount_ + static_cast<std::size_t>(plan.cellAt(t))];
            if (owner == who)
                owner = -1;
        }
        if (restOwner_[static_cast<std::size_t>(plan.cells.back())] == who)
            restOwner_[static_cast<std::size_t>(plan.cells.back())] = -1;
        if (plan.task >= 0 && tasks_[static_cast<std::size_t>(plan.task)].holdsBlock)
        {
            auto &times =
                pickupTimes_[static_cast<std::size_t>(tasks_[static_cast<std::size_t>(plan.task)].pickupCell())];
            const auto found = std::find(times.begin(), times.end(), plan.pickupTime);
            if (found != times.end())
                times.erase(found);
        }
    }

    bool OccupancyGrid::blocked(int time, int cell) const
    {
        if (occupied(time, cell))
            return true;
        if (time < 1)
            return false;
        const auto &times = pickupTimes_[static_cast<std::size_t>(cell)];
        return std::any_of(times.begin(), times.end(), [time](int pickupTime) { return time < pickupTime; });
    }

    bool OccupancyGrid::swapped(int time, int from, int to) const
    {
        const int other = ownerAt(time, to);
        return other >= 0 && ownerAt(time + 1, from) == other;
    }

    bool OccupancyGrid::restForbidden(int time, int cell) const
    {
        if (restOwner_[static_cast<std::size_t>(cell)] >= 0)
            return true;
        for (int t = time + 1; t < horizon_; ++t)
            if (occupied(t, cell))
                return true;
        const auto &times = pickupTimes_[static_cast<std::size_t>(cell)];
        return std::any_of(times.begin(), times.end(), [time](int pickupTime) { return pickupTime > time + 1; });
    }

    namespace
    {
        struct SearchNode
        {
            int cell;
            int time;
            int waypoint;  ///< waypoints visited so far
            int g;
            int f;
            int conflicts;  ///< conflicts with the other robots along the path to here
            int parent;
            bool open;
            bool terminal;  ///< "rest here for good": popping it ends the search
        };

        std::uint64_t stateKey(int time, int cell, int waypoint)
        {
            return (static_cast<std::uint64_t>(time) << 40) | (static_cast<std::uint64_t>(cell) << 8) |
                   static_cast<std::uint64_t>(waypoint);
        }
    }  // namespace

    LowLevelResult planAgent(const LowLevelRequest &request)
    {
        LowLevelResult result;
        const GridDistanceCache &distances = *request.distances;
        const GridMap &grid = distances.grid();
        const Constraints &constraints = *request.constraints;
        const ReservationTable &others = *request.others;
        const TaskCells *task = request.task;
        const int waypointCount = task ? static_cast<int>(task->waypoints.size()) : 0;
        const bool holdsBlock = task && task->holdsBlock;

        std::unordered_set<std::uint64_t> vertexConstraints;
        std::unordered_map<int, int> lastConstraintAt;  // per cell: latest forbidden time
        for (const auto &[time, cell] : constraints.vertices)
        {
            vertexConstraints.insert(cellTimeKey(time, cell));
            auto &last = lastConstraintAt.try_emplace(cell, -1).first->second;
            last = std::max(last, time);
        }
        // Resting needs a time after every rest constraint in the cell, as after every vertex one.
        std::unordered_map<int, int> restAfter;  // per cell: latest rest constraint
        for (const auto &[time, cell] : constraints.restsAfter)
        {
            for (auto *table : {&lastConstraintAt, &restAfter})
            {
                auto &last = table->try_emplace(cell, -1).first->second;
                last = std::max(last, time);
            }
        }
        std::unordered_map<int, int> closedFrom;  // per cell: earliest time from which it is forbidden
        for (const auto &[time, cell] : constraints.cellsFrom)
        {
            auto &from = closedFrom.try_emplace(cell, INT_MAX).first->second;
            from = std::min(from, time);
        }
        const auto isClosed = [&](int cell, int time)
        {
            if (closedFrom.empty())
                return false;
            const auto found = closedFrom.find(cell);
            return found != closedFrom.end() && time >= found->second;
        };
        std::unordered_set<std::uint64_t> edgeConstraints;
        for (const auto &edge : constraints.edges)
            edgeConstraints.insert(moveKey(edge[0], edge[1], edge[2]));
        const auto lastConstraint = [&](int cell)
        {
            const auto found = lastConstraintAt.find(cell);
            return found == lastConstraintAt.end() ? -1 : found->second;
        };
        const int deadline = holdsBlock ? constraints.pickupDeadline : INT_MAX;
        const int finalRestBound = task ? lastConstraint(task->finalCell()) + 1 : 0;

        // After the last constraint nothing can delay the robot any more, so an optimal path needs at
        // most that time plus an unconstrained route; capping time there keeps the search finite (and
        // makes "no path" a proof) without losing any optimal path.
        // Obstacles delay the robot until they all rest, and even a robot without a task may have to
        // travel to a cell where it can rest.
        const long routes = request.obstacles ? std::max(waypointCount, 1) : waypointCount;
        const long longestRoute = routes * static_cast<long>(grid.freeCellCount());
        const int lastDelay =
            std::max({constraints.latestTime(), 0, request.obstacles ? request.obstacles->horizon() : 0});
        const int timeCap = static_cast<int>(std::min<long>(INT_MAX / 2, lastDelay + 1 + longestRoute));

        const auto heuristic = [&](int cell, int waypoint, int time)
        {
            if (!task)
                return 0;
            int toGo;
            if (waypoint < waypointCount)
            {
                const int leg = distances.distance(cell, task->waypoints[static_cast<std::size_t>(waypoint)]);
                if (leg == GridDistanceCache::kUnreachable)
                    return GridDistanceCache::kUnreachable;
                toGo = leg + task->remainingLegs[static_cast<std::size_t>(waypoint)];
            }
            else
            {
                toGo = distances.distance(cell, task->finalCell());
                if (toGo == GridDistanceCache::kUnreachable)
                    return GridDistanceCache::kUnreachable;
            }
            // When every step costs, the robot must also be resting in its final cell after the last
            // constraint there.
            return request.goalWaitsFree ? toGo : std::max(toGo, finalRestBound - time);
        };
        const auto advance = [&](int waypoint, int cell)
        {
            while (waypoint < waypointCount && task->waypoints[static_cast<std::size_t>(waypoint)] == cell)
                ++waypoint;
            return waypoint;
        };
        const auto missesDeadline = [&](int cell, int waypoint, int time)
        {
            return holdsBlock && waypoint == 0 &&
                   static_cast<long>(time) + distances.distance(cell, task->pickupCell()) > deadline;
        };
        // A state where the robot may come to rest for good. Resting there is a separate "terminal"
        // node whose conflicts include those with robots passing the cell later, so the focal search
        // prefers to stop where (and when) nobody else needs the cell.
        // Under a rest constraint the robot must also have entered the cell after its time: waiting
        // there since before would mean resting there already (free waits would hide that).
        const auto mayRest = [&](int cell, int waypoint, int time, bool entered)
        {
            if (waypoint != waypointCount || (task && cell != task->finalCell()) || time <= lastConstraint(cell) ||
                (!closedFrom.empty() && closedFrom.count(cell)) ||
                (request.obstacles && request.obstacles->restForbidden(time, cell)))
                return false;
            return entered || restAfter.empty() || !restAfter.count(cell);
        };

        const int startWaypoint = advance(0, request.start);
        if (vertexConstraints.count(cellTimeKey(0, request.start)) || isClosed(request.start, 0) ||
            (request.obstacles && request.obstacles->blocked(0, request.start)) ||
            missesDeadline(request.start, startWaypoint, 0))
            return result;
        const int startH = heuristic(request.start, startWaypoint, 0);
        if (startH == GridDistanceCache::kUnreachable || startH > request.costLimit)
            return result;

        std::vector<SearchNode> nodes;
        std::unordered_map<std::uint64_t, int> nodeOfState;
        // Open list by f; focal list (f <= w * fmin) by conflicts, then f, then resting before moving
        // on (free waits would otherwise let equal-cost waiting run to the time cap), then deeper first.
        std::set<std::pair<int, int>> open;
        std::set<std::tuple<int, int, bool, int, int>> focal;
        const auto focalKey = [&](int id)
        {
            const SearchNode &node = nodes[static_cast<std::size_t>(id)];
            return std::make_tuple(node.conflicts, node.f, !node.terminal, -node.time, id);
        };
        const auto boundOf = [&](int fmin) { return focalThreshold(request.suboptimality, fmin, INT_MAX / 2); };
        int fmin = startH;
        int bound = boundOf(fmin);

        // Terminal nodes use waypoint index waypointCount + 1 in their key.
        const auto addNode =
            [&](int cell, int time, int waypoint, int g, int h, int conflicts, int parent, bool terminal)
        {
            const int keyWaypoint = terminal ? waypointCount + 1 : waypoint;
            const auto [found, inserted] =
                nodeOfState.try_emplace(stateKey(time, cell, keyWaypoint), static_cast<int>(nodes.size()));
            if (inserted)
            {
                const int id = static_cast<int>(nodes.size());
                nodes.push_back({cell, time, waypoint, g, g + h, conflicts, parent, true, terminal});
                open.emplace(g + h, id);
                if (g + h <= bound)
                    focal.insert(focalKey(id));
                return;
            }
            // With unit step costs a state's g is its time, so a second route can only be better by
            // having fewer conflicts; free waits make g vary, and a cheaper route reopens the state
            // (which keeps fmin a valid lower bound).
            const int id = found->second;
            SearchNode &existing = nodes[static_cast<std::size_t>(id)];
            const bool cheaper = g < existing.g;
            if (!cheaper && !(g == existing.g && existing.open && conflicts < existing.conflicts))
                return;
            if (existing.open)
            {
                if (existing.f <= bound)
                    focal.erase(focalKey(id));
                open.erase({existing.f, id});
            }
            existing.g = g;
            existing.f = g + h;
            existing.conflicts = conflicts;
            existing.parent = parent;
            existing.open = true;
            open.emplace(existing.f, id);
            if (existing.f <= bound)
                focal.insert(focalKey(id));
        };
        const auto addState =
            [&](int cell, int time, int waypoint, int g, int h, int conflicts, int parent, bool entered)
        {
            addNode(cell, time, waypoint, g, h, conflicts, parent, false);
            if (mayRest(cell, waypoint, time, entered))
                addNode(cell, time, waypoint, g, h, conflicts + others.conflictsAfter(time, cell), parent, true);
        };

        addState(request.start, 0, startWaypoint, 0, startH, 0, -1, false);

        std::array<int, 4> neighbours{};
        while (!open.empty())
        {
            if ((result.expansions & 63u) == 0 && request.ptc && (*request.ptc)())
            {
                result.outcome = LowLevelResult::Outcome::Aborted;
                return result;
            }
            if (open.begin()->first > fmin)
            {
                fmin = open.begin()->first;
                const int newBound = boundOf(fmin);
                for (auto it = open.upper_bound({bound, INT_MAX}); it != open.end() && it->first <= newBound; ++it)
                    focal.insert(focalKey(it->second));
                bound = newBound;
            }
            const int id = std::get<4>(*focal.begin());
            focal.erase(focal.begin());
            const SearchNode current = nodes[static_cast<std::size_t>(id)];
            open.erase({current.f, id});
            nodes[static_cast<std::size_t>(id)].open = false;

            if (current.terminal)
            {
                std::vector<int> cells(static_cast<std::size_t>(current.time) + 1);
                int pickupTime = -1;
                for (int walk = id; walk >= 0; walk = nodes[static_cast<std::size_t>(walk)].parent)
                {
                    const SearchNode &node = nodes[static_cast<std::size_t>(walk)];
                    cells[static_cast<std::size_t>(node.time)] = node.cell;
                    if (node.waypoint >= 1)
                        pickupTime = node.time;  // walking backwards: ends at the first such time
                }
                result.outcome = LowLevelResult::Outcome::Found;
                result.plan.cells = std::move(cells);
                result.plan.pickupTime = holdsBlock ? pickupTime : -1;
                result.plan.cost = current.g;
                result.plan.lowerBound = fmin;
                return result;
            }
            ++result.expansions;

            const int nextTime = current.time + 1;
            const bool waitIsFree = request.goalWaitsFree && current.waypoint == waypointCount &&
                                    (!task || current.cell == task->finalCell());
            const int count = grid.freeNeighbours(current.cell, neighbours);
            for (int option = -1; option < count; ++option)
            {
                const int next = option < 0 ? current.cell : neighbours[static_cast<std::size_t>(option)];
                const bool moves = next != current.cell;
                if (vertexConstraints.count(cellTimeKey(nextTime, next)) || isClosed(next, nextTime))
                    continue;
                if (moves && !edgeConstraints.empty() &&
                    edgeConstraints.count(moveKey(current.time, current.cell, next)))
                    continue;
                const int waypoint = advance(current.waypoint, next);
                if (missesDeadline(next, waypoint, nextTime))
                    continue;
                if (request.obstacles &&
                    (request.obstacles->blocked(nextTime, next) ||
                     (moves && request.obstacles->swapped(current.time, current.cell, next)) ||
                     (holdsBlock && waypoint == 0 && request.obstacles->occupied(nextTime, task->pickupCell()))))
                    continue;
                const int h = heuristic(next, waypoint, nextTime);
                const int g = current.g + (moves || !waitIsFree ? 1 : 0);
                if (h == GridDistanceCache::kUnreachable || nextTime + h > timeCap ||
                    static_cast<long>(g) + h > request.costLimit)
                    continue;
                int conflicts =
                    current.conflicts + others.occupancy(nextTime, next) + others.pendingBlocks(nextTime, next);
                if (moves)
                    conflicts += others.swaps(current.time, current.cell, next);
                if (holdsBlock && waypoint == 0)
                    conflicts += others.occupancy(nextTime, task->pickupCell());
                addState(next, nextTime, waypoint, g, h, conflicts, id, moves);
            }
        }
        return result;
    }
}  // namespace ompl_pushr::ecbsta
