#include "PriorityTreeSearch.h"

#include <algorithm>
#include <numeric>

#include "ConflictScanner.h"

namespace ompl_pushr::detail
{
    namespace
    {
        struct PriorityNode
        {
            GroupPaths paths;
            /** above[j][i] != 0: member i is above member j (the order is kept transitively closed). */
            std::vector<std::vector<char>> above;
            double cost{0.0};
            ConflictSummary conflicts;
        };

        class PrioritySearch
        {
        public:
            PrioritySearch(PlanningContext &context, const std::vector<int> &group,
                           const StaticObstacleIndex &obstacles, const MovingObstacles &moving,
                           const ompl::base::PlannerTerminationCondition &ptc)
                : context_(context),
                  group_(group),
                  obstacles_(obstacles),
                  moving_(moving),
                  ptc_(ptc),
                  scanner_(context, group)
            {
            }

            GroupResult run(std::size_t nodeBudget)
            {
                const int members = static_cast<int>(group_.size());
                auto root = std::make_unique<PriorityNode>();
                root->paths.resize(members);
                root->above.assign(members, std::vector<char>(members, 0));
                for (int m = 0; m < members; ++m)
                    if (!replan(*root, m))
                        return failure();
                finish(*root);

                std::vector<std::unique_ptr<PriorityNode>> stack;
                stack.push_back(std::move(root));
                std::size_t expansions = 0;
                while (!stack.empty())
                {
                    if (ptc_())
                        return status(GroupResult::Status::Timeout);
                    std::unique_ptr<PriorityNode> node = std::move(stack.back());
                    stack.pop_back();
                    if (!node->conflicts.hasConflict)
                    {
                        GroupResult result;
                        result.status = GroupResult::Status::Solved;
                        result.paths = std::move(node->paths);
                        return result;
                    }
                    if (expansions++ >= nodeBudget)
                        return status(GroupResult::Status::OutOfBudget);
                    ++context_.statistics().highLevelExpansions;
                    ++context_.statistics().conflicts;
                    const Conflict &conflict = node->conflicts.conflict;
                    std::unique_ptr<PriorityNode> children[2] = {child(*node, conflict.a, conflict.b),
                                                                 child(*node, conflict.b, conflict.a)};
                    if (timedOut_)
                        return status(GroupResult::Status::Timeout);
                    // Depth first, the cheaper child on top.
                    if (children[0] && children[1] && better(*children[0], *children[1]))
                        std::swap(children[0], children[1]);
                    for (auto &c : children)
                        if (c)
                            stack.push_back(std::move(c));
                }
                return failure();
            }

        private:
            static bool better(const PriorityNode &a, const PriorityNode &b)
            {
                if (a.cost != b.cost)
                    return a.cost < b.cost;
                return a.conflicts.conflictCount < b.conflicts.conflictCount;
            }

            GroupResult status(GroupResult::Status status) const
            {
                GroupResult result;
                result.status = status;
                result.exhaustive = false;
                result.message =
                    status == GroupResult::Status::OutOfBudget ? "the priority search reached its budget" : "";
                return result;
            }

            GroupResult failure() const
            {
                if (timedOut_)
                    return status(GroupResult::Status::Timeout);
                GroupResult result;
                result.status = GroupResult::Status::Failed;
                result.exhaustive = false;  // priorities prune solutions: nothing is proven
                result.message = "no ordering of the priority search found paths for every robot";
                return result;
            }

            void finish(PriorityNode &node)
            {
                node.cost = 0.0;
                for (const auto &path : node.paths)
                    node.cost += path->cost;
                node.conflicts = scanner_.scan(node.paths);
            }

            /** The node with \e high put above \e low (and everything above high above everything
                below low), its paths repaired; null if the order would be cyclic or a robot finds no
                path. */
            std::unique_ptr<PriorityNode> child(const PriorityNode &parent, int high, int low)
            {
                if (parent.above[high][low])
                    return nullptr;
                const int members = static_cast<int>(group_.size());
                auto node = std::make_unique<PriorityNode>(parent);
                std::vector<int> uppers{high}, lowers{low};
                for (int m = 0; m < members; ++m)
                {
                    if (parent.above[high][m])
                        uppers.push_back(m);
                    if (parent.above[m][low])
                        lowers.push_back(m);
                }
                for (const int lower : lowers)
                    for (const int upper : uppers)
                        node->above[lower][upper] = 1;
                // Topological order: in a transitively closed order a robot has more robots above it
                // than any robot above it has.
                std::vector<int> rank(members, 0);
                for (int m = 0; m < members; ++m)
                    rank[m] = static_cast<int>(std::count(node->above[m].begin(), node->above[m].end(), 1));
                std::sort(lowers.begin(), lowers.end(),
                          [&](int a, int b) { return rank[a] != rank[b] ? rank[a] < rank[b] : a < b; });
                for (const int lower : lowers)
                    if (lower == low || meetsAnyAbove(*node, lower))
                        if (!replan(*node, lower))
                            return nullptr;
                finish(*node);
                return node;
            }

            bool meetsAnyAbove(const PriorityNode &node, int member)
            {
                for (int m = 0; m < static_cast<int>(group_.size()); ++m)
                    if (node.above[member][m] && scanner_.conflicting(node.paths, m, member))
                        return true;
                return false;
            }

            /** Plans \e member around the fixed robots and every member above it. */
            bool replan(PriorityNode &node, int member)
            {
                MovingObstacles moving = moving_;
                for (int m = 0; m < static_cast<int>(group_.size()); ++m)
                    if (node.above[member][m])
                    {
                        const int robot = group_[m];
                        moving.add(*node.paths[m], context_.problem().robots[robot].footprint,
                                   context_.robot(robot).robotInflation);
                    }
                const ConstraintTable none;
                LowLevelResult found = context_.plan(context_.query(group_[member], obstacles_, none, moving), ptc_);
                if (found.outcome == LowLevelOutcome::Terminated)
                    timedOut_ = true;
                if (found.outcome != LowLevelOutcome::Found)
                    return false;
                found.path.id = nextPathId_++;
                node.paths[member] = std::make_shared<const AgentPath>(std::move(found.path));
                return true;
            }

            PlanningContext &context_;
            const std::vector<int> &group_;
            const StaticObstacleIndex &obstacles_;
            const MovingObstacles &moving_;
            const ompl::base::PlannerTerminationCondition &ptc_;
            ConflictScanner scanner_;
            std::uint64_t nextPathId_{0};
            bool timedOut_{false};
        };
    }  // namespace

    GroupResult searchPriorityTree(PlanningContext &context, const std::vector<int> &group,
                                   const StaticObstacleIndex &obstacles, const MovingObstacles &moving,
                                   std::size_t nodeBudget, const ompl::base::PlannerTerminationCondition &ptc)
    {
        return PrioritySearch(context, group, obstacles, moving, ptc).run(nodeBudget);
    }
}  // namespace ompl_pushr::detail
