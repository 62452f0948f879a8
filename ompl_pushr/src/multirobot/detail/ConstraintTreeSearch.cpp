#include "ConstraintTreeSearch.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ConflictScanner.h"

namespace ompl_pushr::detail
{
    namespace
    {
        /** One constraint of a constraint-tree branch, pointing to the constraints above it. */
        struct ConstraintLink
        {
            int member;
            Constraint constraint;
            std::shared_ptr<const ConstraintLink> parent;
        };

        struct TreeNode
        {
            std::vector<std::shared_ptr<const AgentPath>> paths;
            std::shared_ptr<const ConstraintLink> constraints;
            double cost{0.0};
            std::size_t conflictCount{0};
            std::uint64_t id{0};
            bool hasConflict{false};
            Conflict conflict;
            std::size_t bytes{0};

            void take(const ConflictSummary &summary)
            {
                hasConflict = summary.hasConflict;
                conflictCount = summary.conflictCount;
                conflict = summary.conflict;
            }
        };

        struct WorseNode
        {
            bool operator()(const std::unique_ptr<TreeNode> &a, const std::unique_ptr<TreeNode> &b) const
            {
                if (a->cost != b->cost)
                    return a->cost > b->cost;
                if (a->conflictCount != b->conflictCount)
                    return a->conflictCount > b->conflictCount;
                return a->id > b->id;
            }
        };

        const char *describe(LowLevelOutcome outcome)
        {
            switch (outcome)
            {
                case LowLevelOutcome::Exhausted:
                    return "the search exhausted every reachable motion";
                case LowLevelOutcome::NodeLimit:
                    return "the search reached its node limit";
                case LowLevelOutcome::GoalBlocked:
                    return "a robot planned earlier parks on its goal for good";
                case LowLevelOutcome::StartBlocked:
                    return "a robot planned earlier drives into its start";
                default:
                    return "the search failed";
            }
        }

        std::size_t nodeBytes(const TreeNode &node, const AgentPath *ownPath)
        {
            return sizeof(TreeNode) + sizeof(ConstraintLink) + 32 +
                   node.paths.capacity() * sizeof(std::shared_ptr<const AgentPath>) +
                   (ownPath != nullptr ? ownPath->memoryBytes() : 0);
        }
    }  // namespace

    GroupResult searchConstraintTree(PlanningContext &context, const std::vector<int> &group,
                                     const StaticObstacleIndex &obstacles, const MovingObstacles &moving,
                                     std::size_t expansionBudget, const ompl::base::PlannerTerminationCondition &ptc)
    {
        GroupResult result;
        const int members = static_cast<int>(group.size());
        const double memoryLimit = context.settings().parameters.memoryLimitMB * 1024.0 * 1024.0;
        SearchStatistics &statistics = context.statistics();
        ConstraintTable table;

        std::uint64_t nextPathId = 0;
        auto root = std::make_unique<TreeNode>();
        for (int m = 0; m < members; ++m)
        {
            table.assign({});
            LowLevelResult found = context.plan(context.query(group[m], obstacles, table, moving), ptc);
            if (found.outcome == LowLevelOutcome::Terminated)
            {
                result.status = GroupResult::Status::Timeout;
                return result;
            }
            if (found.outcome != LowLevelOutcome::Found)
            {
                result.status = GroupResult::Status::Failed;
                result.failedRobot = group[m];
                result.rootFailure = true;
                result.exhaustive = found.outcome != LowLevelOutcome::NodeLimit;
                result.message = "robot " + std::to_string(group[m]) + ": " + describe(found.outcome);
                return result;
            }
            root->cost += found.path.cost;
            found.path.id = nextPathId++;
            root->paths.push_back(std::make_shared<const AgentPath>(std::move(found.path)));
        }

        ConflictScanner scanner(context, group);
        root->take(scanner.scan(root->paths));
        // A binary heap of tree nodes (std::priority_queue cannot hand out its move-only top).
        std::vector<std::unique_ptr<TreeNode>> open;
        auto push = [&open](std::unique_ptr<TreeNode> node)
        {
            open.push_back(std::move(node));
            std::push_heap(open.begin(), open.end(), WorseNode());
        };
        std::uint64_t nextId = 1;
        std::size_t expansions = 0;
        double liveBytes = static_cast<double>(nodeBytes(*root, nullptr));
        for (const auto &path : root->paths)
            liveBytes += static_cast<double>(path->memoryBytes());
        root->bytes = static_cast<std::size_t>(liveBytes);
        push(std::move(root));

        while (!open.empty())
        {
            if (ptc())
            {
                result.status = GroupResult::Status::Timeout;
                return result;
            }
            std::pop_heap(open.begin(), open.end(), WorseNode());
            std::unique_ptr<TreeNode> node = std::move(open.back());
            open.pop_back();
            liveBytes -= static_cast<double>(node->bytes);
            if (!node->hasConflict)
            {
                result.status = GroupResult::Status::Solved;
                result.paths = std::move(node->paths);
                return result;
            }
            if (expansionBudget > 0 && expansions++ >= expansionBudget)
            {
                result.status = GroupResult::Status::OutOfBudget;
                result.message = "the constraint tree reached its budget";
                return result;
            }
            ++statistics.highLevelExpansions;
            ++statistics.conflicts;

            const Conflict &conflict = node->conflict;
            for (int side = 0; side < 2; ++side)
            {
                const int member = side == 0 ? conflict.a : conflict.b;
                auto link = std::make_shared<const ConstraintLink>(
                    ConstraintLink{member, side == 0 ? conflict.forA : conflict.forB, node->constraints});
                std::vector<Constraint> constraints;
                for (const ConstraintLink *l = link.get(); l != nullptr; l = l->parent.get())
                    if (l->member == member)
                        constraints.push_back(l->constraint);
                table.assign(std::move(constraints));
                LowLevelResult found = context.plan(context.query(group[member], obstacles, table, moving), ptc);
                if (found.outcome == LowLevelOutcome::Terminated)
                {
                    result.status = GroupResult::Status::Timeout;
                    return result;
                }
                if (found.outcome == LowLevelOutcome::NodeLimit)
                    result.exhaustive = false;
                if (found.outcome != LowLevelOutcome::Found)
                    continue;

                auto child = std::make_unique<TreeNode>();
                child->paths = node->paths;
                child->cost = node->cost - node->paths[member]->cost + found.path.cost;
                found.path.id = nextPathId++;
                child->paths[member] = std::make_shared<const AgentPath>(std::move(found.path));
                child->constraints = std::move(link);
                child->id = nextId++;
                child->take(scanner.scan(child->paths));
                child->bytes = nodeBytes(*child, child->paths[member].get());
                liveBytes += static_cast<double>(child->bytes);
                push(std::move(child));
            }
            if (liveBytes + static_cast<double>(scanner.memoryBytes()) > memoryLimit)
            {
                result.status = GroupResult::Status::MemoryLimit;
                result.message = "the constraint tree outgrew its memory limit";
                return result;
            }
        }
        result.status = GroupResult::Status::Failed;
        result.message = "every branch of the constraint tree failed";
        return result;
    }
}  // namespace ompl_pushr::detail
