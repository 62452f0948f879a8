#include "ConstraintTreeSearch.h"

#include <cmath>
#include <algorithm>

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

        /** Finds the earliest conflict of a set of paths and counts them all (the tie-breaker). */
        class ConflictScanner
        {
        public:
            ConflictScanner(PlanningContext &context, const std::vector<int> &group)
                : context_(context), group_(group), sweeps_(group.size())
            {
            }

            void scan(TreeNode &node)
            {
                const SearchSettings &settings = context_.settings();
                const int members = static_cast<int>(group_.size());
                const int steps = [&]
                {
                    int longest = 0;
                    for (const auto &path : node.paths)
                        longest = std::max(longest, path->arrival());
                    return longest;
                }();
                const int window = static_cast<int>(settings.parameters.constraintSteps);
                node.hasConflict = false;
                node.conflictCount = 0;
                if (settings.parameters.checkBetweenSteps)
                {
                    // Motions of the same step are compared in lock-step; after its arrival a robot waits.
                    for (int step = 0; step < steps; ++step)
                    {
                        for (int m = 0; m < members; ++m)
                            sweeps_[m] = context_.robot(group_[m]).robotSweep(node.paths[m]->poseAt(step),
                                                                              node.paths[m]->motionAt(step));
                        for (int a = 0; a < members; ++a)
                            for (int b = a + 1; b < members; ++b)
                            {
                                SweptContact contact;
                                if (!sweptOverlap(sweeps_[a], sweeps_[b], settings.sweepTolerance, &contact))
                                    continue;
                                if (node.conflictCount++ == 0)
                                {
                                    // Inflated by the bisection's slack on both sides, each box is
                                    // overlapped by the other robot's footprint at the contact
                                    // itself, so the constrained robot's old motion is sure to
                                    // violate its constraint (progress).
                                    const double slack = std::sqrt(2.0) * (contact.extraA + contact.extraB);
                                    node.hasConflict = true;
                                    node.conflict.a = a;
                                    node.conflict.b = b;
                                    node.conflict.step = step;
                                    node.conflict.forA = {frameAt(sweeps_[b], contact.fraction, slack), step,
                                                          step + window};
                                    node.conflict.forB = {frameAt(sweeps_[a], contact.fraction, slack), step,
                                                          step + window};
                                }
                            }
                    }
                    return;
                }
                std::vector<BoxFrame> frames(members);
                for (int instant = 0; instant <= steps; ++instant)
                {
                    for (int m = 0; m < members; ++m)
                        frames[m] =
                            frameAt(context_.robot(group_[m]).robotSweep(node.paths[m]->poseAt(instant), {}), 0.0, 0.0);
                    for (int a = 0; a < members; ++a)
                        for (int b = a + 1; b < members; ++b)
                        {
                            if (boundingCirclesDisjoint(frames[a], frames[b]) || !overlaps(frames[a], frames[b]))
                                continue;
                            if (node.conflictCount++ == 0)
                            {
                                node.hasConflict = true;
                                node.conflict.a = a;
                                node.conflict.b = b;
                                node.conflict.step = instant;
                                node.conflict.forA = {frames[b], instant, instant + window};
                                node.conflict.forB = {frames[a], instant, instant + window};
                            }
                        }
                }
            }

        private:
            PlanningContext &context_;
            const std::vector<int> &group_;
            std::vector<SweptFootprint> sweeps_;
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
                child->paths[member] = std::make_shared<const AgentPath>(std::move(found.path));
                child->constraints = std::move(link);
                child->id = nextId++;
                scanner.scan(*child);
                child->bytes = nodeBytes(*child, child->paths[member].get());
                liveBytes += static_cast<double>(child->bytes);
                push(std::move(child));
            }
            if (liveBytes > memoryLimit)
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
