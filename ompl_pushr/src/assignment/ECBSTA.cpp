#include "ompl_pushr/assignment/ECBSTA.h"

#include <algorithm>
#include <chrono>
#include <climits>
#include <cmath>
#include <map>
#include <numeric>
#include <random>
#include <set>
#include <tuple>

#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>

#include "ConflictDetection.h"
#include "LowLevelSearch.h"
#include "PriorityRepair.h"
#include "ompl_pushr/assignment/AssignmentEnumerator.h"
#include "ompl_pushr/assignment/GridDistanceCache.h"

namespace ompl_pushr
{
    using namespace ecbsta;

    int TaskAssignmentSolution::makespan() const
    {
        return pathCosts.empty() ? 0 : *std::max_element(pathCosts.begin(), pathCosts.end());
    }

    namespace
    {
        constexpr long kNoBound = LONG_MAX;
        // Search keys pack cells into 21 bits (LowLevelSearch.cpp).
        constexpr std::size_t kMaxCells = std::size_t(1) << 21;
        constexpr std::size_t kMaxWaypoints = 250;

        struct HighLevelNode
        {
            std::size_t id{0};
            std::shared_ptr<const std::vector<int>> taskOfRobot;
            PlanSet plans;
            long cost{0};
            long lowerBound{0};
            int conflicts{0};
            bool isRoot{false};
            long assignmentCost{0};
        };
    }  // namespace

    /** One run of the search; holds everything solve() builds. */
    class ECBSTA::Search
    {
    public:
        Search(const ECBSTA &owner, const ompl::base::PlannerTerminationCondition &ptc)
            : owner_(owner),
              problem_(owner.problem_),
              w_(owner.suboptimality_),
              ptc_(ptc),
              distances_(problem_.grid),
              scanner_(problem_.grid->cellCount()),
              nextRepairAt_(owner.repairAfter_)
        {
        }

        TaskAssignmentSolution run()
        {
            const auto started = std::chrono::steady_clock::now();
            TaskAssignmentSolution solution;
            solution.taskOfRobot.assign(problem_.robotCount(), -1);
            if (prepare(solution))
                search(solution);
            solution.runtime = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
            solution.highLevelExpansions = highLevelExpansions_;
            solution.lowLevelExpansions = lowLevelExpansions_;
            solution.assignmentsOpened = rootsOpened_;
            solution.repaired = repairsSucceeded_ > 0;
            solution.improvementSaved = costSaved_;
            if (solution.solved())
                OMPL_INFORM(
                    "%s: cost %ld (lower bound %ld) after %zu high-level expansions (%zu bypasses, %zu of %zu "
                    "repairs), %zu assignments, %ld saved by improvement, %.4f s",
                    owner_.getName().c_str(), solution.cost, solution.lowerBound, highLevelExpansions_, bypasses_,
                    repairsSucceeded_, repairsTried_, rootsOpened_, costSaved_, solution.runtime);
            else
                OMPL_INFORM("%s: %s: %s", owner_.getName().c_str(), toString(solution.status),
                            solution.message.c_str());
            return solution;
        }

    private:
        static bool fail(TaskAssignmentSolution &solution, PlanningStatus status, std::string message)
        {
            solution.status = status;
            solution.message = std::move(message);
            return false;
        }

        /** Checks the problem and builds the task table and the assignment costs. False (with the
            solution filled in) when the problem is infeasible on its face. */
        bool prepare(TaskAssignmentSolution &solution)
        {
            const GridMap &grid = *problem_.grid;
            const std::size_t robots = problem_.robotCount();
            const std::size_t taskCount = problem_.taskCount();
            const auto cellName = [&](const GridCell &cell) { return toString(cell); };
            for (std::size_t i = 0; i < robots; ++i)
            {
                const GridCell &start = problem_.starts[i];
                if (!grid.isFree(start))
                    return fail(solution, PlanningStatus::Infeasible,
                                "robot " + std::to_string(i) + " starts in cell " + cellName(start) +
                                    (grid.contains(start) ? ", which is blocked" : ", outside the grid"));
                for (std::size_t k = 0; k < i; ++k)
                    if (problem_.starts[k] == start)
                        return fail(solution, PlanningStatus::Infeasible,
                                    "robots " + std::to_string(k) + " and " + std::to_string(i) +
                                        " start in the same cell " + cellName(start) + " (use smaller cells)");
            }
            if (robots == 0 && taskCount > 0)
                return fail(solution, PlanningStatus::Infeasible, "there are tasks but no robots");

            tasks_.resize(taskCount);
            for (std::size_t j = 0; j < taskCount; ++j)
            {
                const auto &waypoints = problem_.tasks[j];
                TaskCells &task = tasks_[j];
                for (const GridCell &cell : waypoints)
                {
                    if (!grid.isFree(cell))
                        return fail(solution, PlanningStatus::Infeasible,
                                    "task " + std::to_string(j) + " has cell " + cellName(cell) +
                                        (grid.contains(cell) ? ", which is blocked" : ", outside the grid"));
                    task.waypoints.push_back(grid.indexOf(cell));
                }
                task.holdsBlock = problem_.pickupBlocksCell && waypoints.size() >= 2;
                task.remainingLegs.assign(waypoints.size(), 0);
                for (std::size_t k = waypoints.size() - 1; k-- > 0;)
                {
                    const int leg = distances_.distance(task.waypoints[k], task.waypoints[k + 1]);
                    if (leg == GridDistanceCache::kUnreachable)
                        return fail(solution, PlanningStatus::Infeasible,
                                    "task " + std::to_string(j) + ": cell " + cellName(waypoints[k + 1]) +
                                        " cannot be reached from " + cellName(waypoints[k]));
                    task.remainingLegs[k] = leg + task.remainingLegs[k + 1];
                }
                for (std::size_t l = 0; l < j; ++l)
                {
                    // Two robots would have to rest in one cell, or two blocks share one.
                    if (tasks_[l].finalCell() == task.finalCell())
                        return fail(solution, PlanningStatus::Infeasible,
                                    "tasks " + std::to_string(l) + " and " + std::to_string(j) +
                                        " end in the same cell " + cellName(waypoints.back()) + " (use smaller cells)");
                    if (task.holdsBlock && tasks_[l].holdsBlock && tasks_[l].pickupCell() == task.pickupCell())
                        return fail(solution, PlanningStatus::Infeasible,
                                    "the blocks of tasks " + std::to_string(l) + " and " + std::to_string(j) +
                                        " lie in the same cell " + cellName(waypoints.front()) +
                                        " (use smaller cells)");
                }
            }

            costs_.assign(robots, std::vector<std::int64_t>(taskCount, AssignmentEnumerator::kForbidden));
            for (std::size_t i = 0; i < robots; ++i)
                for (std::size_t j = 0; j < taskCount; ++j)
                {
                    if (!problem_.isEligible(i, j))
                        continue;
                    const int approach =
                        distances_.distance(grid.indexOf(problem_.starts[i]), tasks_[j].waypoints.front());
                    if (approach != GridDistanceCache::kUnreachable)
                        costs_[i][j] = static_cast<std::int64_t>(approach) + tasks_[j].remainingLegs.front();
                }
            enumerator_ = std::make_unique<AssignmentEnumerator>(costs_);
            enumerator_->setStopCondition([this] { return ptc_(); });
            const std::size_t required = std::min(robots, taskCount);
            if (enumerator_->assignmentSize() < required)
            {
                for (std::size_t j = 0; j < taskCount && robots >= taskCount; ++j)
                {
                    bool reachable = false;
                    for (std::size_t i = 0; i < robots; ++i)
                        reachable = reachable || costs_[i][j] != AssignmentEnumerator::kForbidden;
                    if (!reachable)
                        return fail(solution, PlanningStatus::Infeasible,
                                    "no robot may take task " + std::to_string(j) + " or can reach it");
                }
                return fail(solution, PlanningStatus::Infeasible,
                            "only " + std::to_string(enumerator_->assignmentSize()) + " of " +
                                std::to_string(required) +
                                " tasks can be assigned at once (robots that can reach no task, or "
                                "tasks only some robots may take)");
            }
            return true;
        }

        void search(TaskAssignmentSolution &solution)
        {
            const unsigned int cap = owner_.maxAssignments_;
            if (!openNextRoot() && !aborted_ && !ptc_())
            {
                fail(solution, PlanningStatus::Infeasible, "no assignment has paths for every robot");
                return;
            }
            while (true)
            {
                if (aborted_ || ptc_())
                {
                    fail(solution, PlanningStatus::Timeout,
                         "stopped by the termination condition; best lower bound " + std::to_string(reportedBound_));
                    solution.lowerBound = reportedBound_;
                    return;
                }
                // The next assignment's exact cost needs min-cost-flow solves; it only matters when
                // its cheap lower bound is below every open node's.
                const long minOpenBound = openByBound_.empty() ? kNoBound : openByBound_.begin()->first;
                std::optional<std::int64_t> peeked = enumerator_->nextCostLowerBound();
                if (peeked && *peeked < minOpenBound)
                    peeked = enumerator_->peekCost();
                const long nextRootCost = peeked ? static_cast<long>(*peeked) : kNoBound;
                const bool mayOpen = peeked && (cap == 0 || rootsOpened_ < cap);
                const long focalBase = mayOpen ? std::min(nextRootCost, minOpenBound) : minOpenBound;
                reportedBound_ = std::max(reportedBound_, std::min(nextRootCost, minOpenBound));
                if (focalBase == kNoBound)
                {
                    fail(solution, PlanningStatus::Infeasible,
                         peeked ? "no solution among the first " + std::to_string(cap) + " assignments"
                                : "no assignment admits conflict-free paths");
                    solution.lowerBound = reportedBound_;
                    return;
                }
                raiseThreshold(focalThreshold(w_, focalBase, kNoBound - 1));
                if (focal_.empty())
                {
                    // Only the next assignment can be within the bound now.
                    openNextRoot();
                    continue;
                }

                const std::size_t id = static_cast<std::size_t>(std::get<2>(*focal_.begin()));
                focal_.erase(focal_.begin());
                std::unique_ptr<HighLevelNode> node = std::move(nodes_[id]);
                openByBound_.erase({node->lowerBound, id});
                ++highLevelExpansions_;

                const std::optional<Conflict> conflict = scanner_.firstConflict(node->plans, tasks_);
                if (!conflict || (repairDue() && repair(*node)))
                {
                    finish(*node, solution);
                    return;
                }
                branch(*node, *conflict);
            }
        }

        void raiseThreshold(long threshold)
        {
            threshold_ = std::max(threshold_, threshold);
            while (!waiting_.empty() && waiting_.begin()->first <= threshold_)
            {
                const std::size_t id = waiting_.begin()->second;
                waiting_.erase(waiting_.begin());
                focal_.insert(focalKey(*nodes_[id]));
            }
        }

        static std::tuple<int, long, long> focalKey(const HighLevelNode &node)
        {
            return {node.conflicts, node.cost, static_cast<long>(node.id)};
        }

        void push(std::unique_ptr<HighLevelNode> node)
        {
            node->id = nodes_.size();
            openByBound_.emplace(node->lowerBound, node->id);
            if (node->cost <= threshold_)
                focal_.insert(focalKey(*node));
            else
                waiting_.emplace(node->cost, node->id);
            nodes_.push_back(std::move(node));
        }

        /** Plans one robot; null if there is no path or the search was aborted (then aborted_). */
        std::shared_ptr<AgentPlan> plan(const PlanSet &plans, std::size_t robot, int task,
                                        std::shared_ptr<const Constraints> constraints)
        {
            const ReservationTable others(problem_.grid->cellCount(), plans, robot, tasks_);
            LowLevelRequest request;
            request.distances = &distances_;
            request.start = problem_.grid->indexOf(problem_.starts[robot]);
            request.task = task >= 0 ? &tasks_[static_cast<std::size_t>(task)] : nullptr;
            request.constraints = constraints.get();
            request.others = &others;
            request.suboptimality = w_;
            request.goalWaitsFree = problem_.goalWaitsFree;
            request.ptc = &ptc_;
            LowLevelResult result = planAgent(request);
            lowLevelExpansions_ += result.expansions;
            if (result.outcome == LowLevelResult::Outcome::Aborted)
                aborted_ = true;
            if (result.outcome != LowLevelResult::Outcome::Found)
                return nullptr;
            auto agentPlan = std::make_shared<AgentPlan>(std::move(result.plan));
            agentPlan->task = task;
            agentPlan->constraints = std::move(constraints);
            return agentPlan;
        }

        /** Opens the next assignment as a root; false if none is left or may be opened. */
        bool openNextRoot()
        {
            const unsigned int cap = owner_.maxAssignments_;
            if (cap != 0 && rootsOpened_ >= cap)
                return false;
            const std::optional<Assignment> assignment = enumerator_->next();
            if (!assignment)
                return false;
            ++rootsOpened_;
            auto node = std::make_unique<HighLevelNode>();
            node->taskOfRobot = std::make_shared<const std::vector<int>>(assignment->taskOfRobot);
            node->isRoot = true;
            node->assignmentCost = static_cast<long>(assignment->cost);
            node->plans.assign(problem_.robotCount(), nullptr);
            const auto noConstraints = std::make_shared<const Constraints>();
            // Robots are planned in index order, each avoiding conflicts with those planned before.
            for (std::size_t i = 0; i < problem_.robotCount(); ++i)
            {
                auto agentPlan = plan(node->plans, i, (*node->taskOfRobot)[i], noConstraints);
                if (!agentPlan)
                    return !aborted_;
                node->cost += agentPlan->cost;
                node->lowerBound += agentPlan->lowerBound;
                node->plans[i] = std::move(agentPlan);
            }
            node->conflicts = scanner_.countConflicts(node->plans, tasks_);
            push(std::move(node));
            return true;
        }

        void branch(const HighLevelNode &parent, const Conflict &conflict)
        {
            struct Child
            {
                int robot;
                Constraints added;
            };
            Child first{conflict.agentA, {}};
            Child second{conflict.agentB, {}};
            switch (conflict.kind)
            {
                case Conflict::Kind::Vertex:
                {
                    // Target conflict: one robot already rests in the cell for good. Either it comes
                    // to rest there only after this time, or the other keeps out of the cell from now
                    // on (target reasoning, Li et al. 2020); every solution satisfies one of the two.
                    const auto rests = [&](int robot)
                    {
                        const AgentPlan &agentPlan = *parent.plans[static_cast<std::size_t>(robot)];
                        return agentPlan.restTime() <= conflict.time && agentPlan.cells.back() == conflict.cellA;
                    };
                    const bool targetA = owner_.targetReasoning_ && rests(conflict.agentA);
                    const bool targetB = owner_.targetReasoning_ && !targetA && rests(conflict.agentB);
                    if (targetA || targetB)
                    {
                        Child &resting = targetA ? first : second;
                        Child &passing = targetA ? second : first;
                        resting.added.restsAfter.emplace_back(conflict.time, conflict.cellA);
                        passing.added.cellsFrom.emplace_back(conflict.time, conflict.cellA);
                        break;
                    }
                    first.added.vertices.emplace_back(conflict.time, conflict.cellA);
                    second.added.vertices.emplace_back(conflict.time, conflict.cellA);
                    break;
                }
                case Conflict::Kind::Edge:
                    first.added.edges.push_back({conflict.time, conflict.cellA, conflict.cellB});
                    second.added.edges.push_back({conflict.time, conflict.cellB, conflict.cellA});
                    break;
                case Conflict::Kind::Block:
                    // Either the owner collects its block before the intruder arrives, or the intruder
                    // stays out of the cell at that time.
                    first.added.pickupDeadline = conflict.time - 1;
                    second.added.vertices.emplace_back(conflict.time, conflict.cellA);
                    break;
            }
            std::vector<std::pair<std::size_t, std::unique_ptr<HighLevelNode>>> children;
            for (const Child &child : {first, second})
            {
                const std::size_t robot = static_cast<std::size_t>(child.robot);
                const AgentPlan &old = *parent.plans[robot];
                auto constraints = std::make_shared<Constraints>(*old.constraints);
                constraints->vertices.insert(constraints->vertices.end(), child.added.vertices.begin(),
                                             child.added.vertices.end());
                constraints->edges.insert(constraints->edges.end(), child.added.edges.begin(), child.added.edges.end());
                constraints->pickupDeadline = std::min(constraints->pickupDeadline, child.added.pickupDeadline);
                constraints->restsAfter.insert(constraints->restsAfter.end(), child.added.restsAfter.begin(),
                                               child.added.restsAfter.end());
                constraints->cellsFrom.insert(constraints->cellsFrom.end(), child.added.cellsFrom.begin(),
                                              child.added.cellsFrom.end());

                auto node = std::make_unique<HighLevelNode>();
                node->taskOfRobot = parent.taskOfRobot;
                node->assignmentCost = parent.assignmentCost;
                node->plans = parent.plans;
                auto replanned = plan(node->plans, robot, old.task, std::move(constraints));
                if (!replanned)
                {
                    if (aborted_)
                        return;
                    continue;
                }
                // More constraints never lower the optimum, so the parent's bound still holds.
                replanned->lowerBound = std::max(replanned->lowerBound, old.lowerBound);
                node->cost = parent.cost - old.cost + replanned->cost;
                node->lowerBound = parent.lowerBound - old.lowerBound + replanned->lowerBound;
                node->plans[robot] = std::move(replanned);
                node->conflicts = scanner_.countConflicts(node->plans, tasks_);
                children.emplace_back(robot, std::move(node));
            }

            // Bypass (Boyarski et al. 2015, in its bounded-suboptimal form): a child path that is
            // within the bound and has fewer conflicts also satisfies the parent's constraints, so
            // the parent takes it over instead of splitting. Conflicts strictly drop, so this ends.
            std::size_t best = children.size();
            for (std::size_t k = 0; k < children.size(); ++k)
            {
                const HighLevelNode &child = *children[k].second;
                if (child.conflicts < parent.conflicts && child.cost <= threshold_ &&
                    (best == children.size() || child.conflicts < children[best].second->conflicts))
                    best = k;
            }
            if (best < children.size())
            {
                const std::size_t robot = children[best].first;
                const AgentPlan &old = *parent.plans[robot];
                auto adopted = std::make_shared<AgentPlan>(*children[best].second->plans[robot]);
                adopted->constraints = old.constraints;
                adopted->lowerBound = old.lowerBound;
                auto node = std::make_unique<HighLevelNode>();
                node->taskOfRobot = parent.taskOfRobot;
                node->assignmentCost = parent.assignmentCost;
                node->plans = parent.plans;
                node->cost = parent.cost - old.cost + adopted->cost;
                node->lowerBound = parent.lowerBound;
                node->plans[robot] = std::move(adopted);
                node->conflicts = children[best].second->conflicts;
                ++bypasses_;
                push(std::move(node));
                return;
            }
            for (auto &child : children)
                push(std::move(child.second));
        }

        /** The priority repair, built on first use (it needs the start cells and the task table). */
        PriorityRepair &priorityRepair()
        {
            if (!repair_)
            {
                std::vector<int> startCells;
                for (const GridCell &start : problem_.starts)
                    startCells.push_back(problem_.grid->indexOf(start));
                repair_ = std::make_unique<PriorityRepair>(distances_, tasks_, std::move(startCells),
                                                           problem_.goalWaitsFree, ptc_);
            }
            return *repair_;
        }

        /** When the conflicts of a node in focal outlast the expansions budget, tries to resolve them by
            replanning the robots involved one at a time, each optimally against all the others (in a
            few orders, then everyone). Any conflict-free result within the focal threshold keeps the
            bound, since the threshold is at most w times the lower bound. True if \e node now holds
            such plans; it is then returned as the solution and never branched on (its replanned robots
            carry no constraints). */
        /** A repair is due after the first repairAfter high-level expansions, then after twice as many
            each time: a search that runs for E expansions tries at most log2(E / repairAfter) + 1. */
        bool repairDue() const { return nextRepairAt_ != 0 && highLevelExpansions_ >= nextRepairAt_; }

        bool repair(HighLevelNode &node)
        {
            nextRepairAt_ *= 2;
            ++repairsTried_;
            std::vector<bool> involved;
            scanner_.countConflicts(node.plans, tasks_, &involved);
            std::mt19937 random(static_cast<std::mt19937::result_type>(repairsTried_));
            PriorityRepair &repair = priorityRepair();
            const std::vector<long> least = leastCost(node);
            long cost = 0;
            std::optional<PlanSet> plans = cheapestReplan(node, repairOrders(involved, random), least, cost);
            if (plans && cost > threshold_ && !repair.aborted())
            {
                cost -= repair.improve(*plans, owner_.improvementSweeps_);
                if (cost > threshold_ && !repair.aborted())
                    cost -= repair.reduce(*plans, threshold_, owner_.repairIterations_, random, least);
            }
            lowLevelExpansions_ += repair.expansions() - countedRepairExpansions_;
            countedRepairExpansions_ = repair.expansions();
            if (repair.aborted())
            {
                aborted_ = true;
                return false;
            }
            OMPL_DEBUG("%s: repair of %zu conflicting robots of a node at cost %ld: %s %ld (threshold %ld)",
                       owner_.getName().c_str(),
                       static_cast<std::size_t>(std::count(involved.begin(), involved.end(), true)), node.cost,
                       plans ? "cost" : "no paths within", plans ? cost : threshold_, threshold_);
            // The repair only ever adds paths that avoid the others, so the result is conflict-free.
            if (!plans || cost > threshold_ || scanner_.firstConflict(*plans, tasks_))
                return false;
            node.plans = std::move(*plans);
            node.cost = cost;
            ++repairsSucceeded_;
            return true;
        }

        /** The orders a repair tries: the conflicting robots by index, reversed and shuffled, then
            everyone with the conflicting robots first (which drops the slack the focal searches spent). */
        static std::vector<std::vector<std::size_t>> repairOrders(const std::vector<bool> &involved,
                                                                  std::mt19937 &random)
        {
            constexpr int kShuffles = 6;
            std::vector<std::size_t> conflicting;
            for (std::size_t i = 0; i < involved.size(); ++i)
                if (involved[i])
                    conflicting.push_back(i);
            std::vector<std::vector<std::size_t>> orders{conflicting, {conflicting.rbegin(), conflicting.rend()}};
            for (int k = 0; k < kShuffles; ++k)
            {
                orders.push_back(conflicting);
                std::shuffle(orders.back().begin(), orders.back().end(), random);
            }
            orders.push_back(conflicting);
            for (std::size_t i = 0; i < involved.size(); ++i)
                if (!involved[i])
                    orders.back().push_back(i);
            // Few conflicting robots have few orders: try each once.
            std::vector<std::vector<std::size_t>> distinct;
            for (auto &order : orders)
                if (std::find(distinct.begin(), distinct.end(), order) == distinct.end())
                    distinct.push_back(std::move(order));
            return distinct;
        }

        /** Replans \e node's robots in each of \e orders (a robot that finds no path goes first in a
            retry), within the threshold counting the robots left alone at their least cost (the sweeps
            after may take back their slack). The cheapest result, or none; stops at one within the
            threshold. */
        std::optional<PlanSet> cheapestReplan(const HighLevelNode &node, std::vector<std::vector<std::size_t>> orders,
                                              const std::vector<long> &least, long &bestCost)
        {
            constexpr int kRetries = 4;
            PriorityRepair &repair = priorityRepair();
            std::optional<PlanSet> best;
            for (auto &order : orders)
            {
                std::vector<bool> replanned(node.plans.size(), false);
                for (std::size_t robot : order)
                    replanned[robot] = true;
                long budget = threshold_;
                for (std::size_t i = 0; i < replanned.size(); ++i)
                    if (!replanned[i])
                        budget -= least[i];
                for (int attempt = 0; attempt <= kRetries; ++attempt)
                {
                    PlanSet plans = node.plans;
                    std::size_t failed = 0;
                    const bool found = repair.replanInOrder(plans, order, budget, least, &failed);
                    if (repair.aborted())
                        return std::nullopt;
                    if (!found && failed == 0)
                        break;  // the first robot itself has no path: another order of the rest cannot help
                    if (!found)
                    {
                        std::rotate(order.begin(), order.begin() + static_cast<long>(failed),
                                    order.begin() + static_cast<long>(failed) + 1);
                        continue;
                    }
                    const long cost = totalCost(plans);
                    if (!best || cost < bestCost)
                    {
                        best = std::move(plans);
                        bestCost = cost;
                    }
                    break;
                }
                if (best && bestCost <= threshold_)
                    break;
            }
            return best;
        }

        /** Per robot, its unconstrained cost for its task in \e node's assignment. */
        std::vector<long> leastCost(const HighLevelNode &node) const
        {
            std::vector<long> least(problem_.robotCount(), 0);
            for (std::size_t i = 0; i < least.size(); ++i)
            {
                const int task = (*node.taskOfRobot)[i];
                if (task >= 0)
                    least[i] = static_cast<long>(costs_[i][static_cast<std::size_t>(task)]);
            }
            return least;
        }

        static long totalCost(const PlanSet &plans)
        {
            return std::accumulate(plans.begin(), plans.end(), 0L,
                                   [](long sum, const auto &plan) { return sum + plan->cost; });
        }

        /** Lowers the cost of a conflict-free node by best-response sweeps, then reports it. */
        void finish(HighLevelNode &node, TaskAssignmentSolution &solution)
        {
            const unsigned int sweeps = owner_.improvementSweeps_;
            if ((sweeps > 0 || owner_.improvementIterations_ > 0) && !ptc_())
            {
                PriorityRepair &repair = priorityRepair();
                PlanSet plans = node.plans;
                long saved = repair.improve(plans, sweeps);
                if (owner_.improvementIterations_ > 0 && !repair.aborted())
                {
                    std::mt19937 random(0);
                    saved += repair.reduce(plans, 0, owner_.improvementIterations_, random, leastCost(node));
                }
                lowLevelExpansions_ += repair.expansions() - countedRepairExpansions_;
                countedRepairExpansions_ = repair.expansions();
                // The sweeps only ever take paths that avoid everyone else; the scan guards that rule.
                if (saved > 0 && scanner_.firstConflict(plans, tasks_))
                    OMPL_ERROR("%s: the improved plans have a conflict; returning the search's own",
                               owner_.getName().c_str());
                else if (saved > 0)
                {
                    node.plans = std::move(plans);
                    node.cost = totalCost(node.plans);
                    costSaved_ = saved;
                }
            }
            fillSolution(node, solution);
        }

        void fillSolution(const HighLevelNode &node, TaskAssignmentSolution &solution) const
        {
            const GridMap &grid = *problem_.grid;
            solution.status = PlanningStatus::Solved;
            solution.taskOfRobot = *node.taskOfRobot;
            solution.cost = node.cost;
            solution.lowerBound = std::min(reportedBound_, node.cost);
            solution.assignmentCost = node.assignmentCost;
            solution.paths.clear();
            solution.pathCosts.clear();
            for (const auto &agentPlan : node.plans)
            {
                std::vector<GridCell> path;
                path.reserve(agentPlan->cells.size());
                for (int cell : agentPlan->cells)
                    path.push_back(grid.cellAt(cell));
                solution.paths.push_back(std::move(path));
                solution.pathCosts.push_back(agentPlan->cost);
            }
            solution.message = "cost " + std::to_string(node.cost) + ", lower bound " +
                               std::to_string(solution.lowerBound) + ", " + std::to_string(rootsOpened_) +
                               " assignment(s) opened";
        }

        const ECBSTA &owner_;
        const TaskAssignmentProblem &problem_;
        double w_;
        const ompl::base::PlannerTerminationCondition &ptc_;
        GridDistanceCache distances_;
        ConflictScanner scanner_;
        std::vector<TaskCells> tasks_;
        std::vector<std::vector<std::int64_t>> costs_;
        std::unique_ptr<AssignmentEnumerator> enumerator_;

        std::vector<std::unique_ptr<HighLevelNode>> nodes_;   ///< by id; null once expanded
        std::set<std::pair<long, std::size_t>> openByBound_;  ///< every open node by lower bound
        std::set<std::pair<long, std::size_t>> waiting_;      ///< open nodes above the threshold, by cost
        std::set<std::tuple<int, long, long>> focal_;         ///< open nodes within it
        long threshold_{-1};
        long reportedBound_{0};
        bool aborted_{false};
        std::size_t highLevelExpansions_{0};
        std::size_t lowLevelExpansions_{0};
        std::size_t rootsOpened_{0};
        std::size_t bypasses_{0};
        std::unique_ptr<PriorityRepair> repair_;
        std::size_t nextRepairAt_{0};  ///< high-level expansions before the next repair; 0 = never
        std::size_t repairsTried_{0};
        std::size_t repairsSucceeded_{0};
        std::size_t countedRepairExpansions_{0};
        long costSaved_{0};
    };

    ECBSTA::ECBSTA(TaskAssignmentProblem problem) : problem_(std::move(problem))
    {
        if (!problem_.grid)
            throw ompl::Exception(name_, "the problem has no grid");
        if (problem_.grid->cellCount() >= kMaxCells)
            throw ompl::Exception(name_, "grids of more than 2^21 cells are not supported");
        if (!problem_.eligible.empty())
        {
            if (problem_.eligible.size() != problem_.robotCount())
                throw ompl::Exception(name_, "the eligibility matrix needs one row per robot");
            for (const auto &row : problem_.eligible)
                if (row.size() != problem_.taskCount())
                    throw ompl::Exception(name_, "the eligibility matrix needs one column per task");
        }
        for (std::size_t j = 0; j < problem_.taskCount(); ++j)
            if (problem_.tasks[j].empty() || problem_.tasks[j].size() > kMaxWaypoints)
                throw ompl::Exception(name_, "task " + std::to_string(j) + " needs 1 to 250 cells");
        params_.declareParam<double>(
            "suboptimality", [this](double w) { setSuboptimality(w); }, [this] { return getSuboptimality(); });
        params_.declareParam<unsigned int>(
            "max_assignments", [this](unsigned int n) { setMaxAssignments(n); },
            [this] { return getMaxAssignments(); });
        params_.declareParam<bool>(
            "target_reasoning", [this](bool on) { setTargetReasoning(on); }, [this] { return getTargetReasoning(); });
        params_.declareParam<unsigned int>(
            "repair_after", [this](unsigned int n) { setRepairAfter(n); }, [this] { return getRepairAfter(); });
        params_.declareParam<unsigned int>(
            "improvement_sweeps", [this](unsigned int n) { setImprovementSweeps(n); },
            [this] { return getImprovementSweeps(); });
        params_.declareParam<unsigned int>(
            "improvement_iterations", [this](unsigned int n) { setImprovementIterations(n); },
            [this] { return getImprovementIterations(); });
        params_.declareParam<unsigned int>(
            "repair_iterations", [this](unsigned int n) { setRepairIterations(n); },
            [this] { return getRepairIterations(); });
    }

    ECBSTA::~ECBSTA() = default;

    void ECBSTA::setSuboptimality(double w)
    {
        if (!(w >= 1.0) || !std::isfinite(w))
            throw ompl::Exception(name_, "the suboptimality bound must be a finite number >= 1");
        suboptimality_ = w;
    }

    TaskAssignmentSolution ECBSTA::solve(const ompl::base::PlannerTerminationCondition &ptc)
    {
        Search search(*this, ptc);
        return search.run();
    }
}  // namespace ompl_pushr
