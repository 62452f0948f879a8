#include "ConstraintTreeSearch.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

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

        /** A conflict between group members \e a < \e b: in step \e step (swept mode: at a fraction of
            the motion from it) or at instant \e step. */
        struct Conflict
        {
            int a{-1}, b{-1};
            int step{0};
            Constraint forA;  ///< keeps a clear of b
            Constraint forB;  ///< keeps b clear of a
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

        /** Finds the earliest conflict of a set of paths and counts them all (the tie-breaker). A pair's
            conflicts depend only on its two (immutable) paths, so they are memoised by path ids: a child
            node, which differs from its parent in one path, only scans the pairs with that path. */
        class ConflictScanner
        {
        public:
            ConflictScanner(PlanningContext &context, const std::vector<int> &group) : context_(context), group_(group)
            {
            }

            void scan(TreeNode &node)
            {
                const int members = static_cast<int>(group_.size());
                node.hasConflict = false;
                node.conflictCount = 0;
                int bestStep = std::numeric_limits<int>::max();
                int bestA = -1, bestB = -1;
                for (int a = 0; a < members; ++a)
                    for (int b = a + 1; b < members; ++b)
                    {
                        const PairConflicts pair = pairConflicts(node, a, b);
                        node.conflictCount += pair.count;
                        if (pair.count > 0 && pair.firstStep < bestStep)
                        {
                            bestStep = pair.firstStep;
                            bestA = a;
                            bestB = b;
                        }
                    }
                if (bestA < 0)
                    return;
                node.hasConflict = true;
                node.conflict = conflictAt(node, bestA, bestB, bestStep);
            }

            /** Bytes held by the memo. */
            std::size_t memoryBytes() const { return memo_.size() * (sizeof(PairConflicts) + 32); }

        private:
            struct PairConflicts
            {
                int firstStep;
                int count;
            };

            bool swept() const { return context_.settings().parameters.checkBetweenSteps; }

            SweptFootprint sweepOf(const TreeNode &node, int member, int step) const
            {
                const AgentPath &path = *node.paths[member];
                return context_.robot(group_[member]).robotSweep(path.poseAt(step), path.motionAt(step));
            }

            /** Whether members a and b collide in step (swept) or at instant (instant-only) \e step. */
            bool collide(const TreeNode &node, int a, int b, int step) const
            {
                const SweptFootprint sweepA = sweepOf(node, a, step);
                const SweptFootprint sweepB = sweepOf(node, b, step);
                if (swept())
                    return sweptOverlap(sweepA, sweepB, context_.settings().sweepResolution);
                const BoxFrame frameA = frameAt(sweepA, 0.0, 0.0);
                const BoxFrame frameB = frameAt(sweepB, 0.0, 0.0);
                return !boundingCirclesDisjoint(frameA, frameB) && overlaps(frameA, frameB);
            }

            PairConflicts pairConflicts(const TreeNode &node, int a, int b)
            {
                const std::uint64_t key = (node.paths[a]->id << 32) | node.paths[b]->id;
                const auto found = memo_.find(key);
                if (found != memo_.end())
                    return found->second;
                // Motions of the same step are compared in lock-step; after its arrival a robot waits.
                // Swept: steps 0 .. last arrival - 1; instant-only: instants 0 .. last arrival.
                const int last = std::max(node.paths[a]->arrival(), node.paths[b]->arrival());
                const int end = swept() ? last : last + 1;
                PairConflicts pair{std::numeric_limits<int>::max(), 0};
                for (int step = 0; step < end; ++step)
                    if (collide(node, a, b, step))
                    {
                        pair.firstStep = std::min(pair.firstStep, step);
                        ++pair.count;
                    }
                memo_.emplace(key, pair);
                return pair;
            }

            Conflict conflictAt(const TreeNode &node, int a, int b, int step) const
            {
                const int window = static_cast<int>(context_.settings().parameters.constraintSteps);
                Conflict conflict;
                conflict.a = a;
                conflict.b = b;
                conflict.step = step;
                const SweptFootprint sweepA = sweepOf(node, a, step);
                const SweptFootprint sweepB = sweepOf(node, b, step);
                if (swept())
                {
                    // Grown by the gap left at the contact (none at a true overlap), each box is
                    // overlapped by the other robot's footprint at the contact itself, so the
                    // constrained robot's old motion is sure to violate its constraint (progress).
                    const SweptContact contact = sweptContact(sweepA, sweepB, context_.settings().sweepResolution);
                    conflict.forA = {frameAt(sweepB, contact.fraction, contact.gap), step, step + window};
                    conflict.forB = {frameAt(sweepA, contact.fraction, contact.gap), step, step + window};
                }
                else
                {
                    conflict.forA = {frameAt(sweepB, 0.0, 0.0), step, step + window};
                    conflict.forB = {frameAt(sweepA, 0.0, 0.0), step, step + window};
                }
                return conflict;
            }

            PlanningContext &context_;
            const std::vector<int> &group_;
            std::unordered_map<std::uint64_t, PairConflicts> memo_;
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
                                     const ompl::base::PlannerTerminationCondition &ptc)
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
        scanner.scan(*root);
        // A binary heap of tree nodes (std::priority_queue cannot hand out its move-only top).
        std::vector<std::unique_ptr<TreeNode>> open;
        auto push = [&open](std::unique_ptr<TreeNode> node)
        {
            open.push_back(std::move(node));
            std::push_heap(open.begin(), open.end(), WorseNode());
        };
        std::uint64_t nextId = 1;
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
                scanner.scan(*child);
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
