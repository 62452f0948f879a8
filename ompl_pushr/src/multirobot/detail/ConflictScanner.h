#ifndef OMPL_PUSHR_MULTIROBOT_DETAIL_CONFLICT_SCANNER_H
#define OMPL_PUSHR_MULTIROBOT_DETAIL_CONFLICT_SCANNER_H

#include <algorithm>
#include <cstdint>
#include <limits>
#include <memory>
#include <unordered_map>
#include <vector>

#include "PlanningContext.h"

namespace ompl_pushr::detail
{
    /** \brief A conflict between group members \e a < \e b: in step \e step (swept mode: at a fraction
        of the motion from it) or at instant \e step. */
    struct Conflict
    {
        int a{-1}, b{-1};
        int step{0};
        Constraint forA;  ///< keeps a clear of b
        Constraint forB;  ///< keeps b clear of a
    };

    /** \brief The paths of a group's members, one per member. */
    using GroupPaths = std::vector<std::shared_ptr<const AgentPath>>;

    /** \brief What a scan of a group's paths found. */
    struct ConflictSummary
    {
        bool hasConflict{false};
        std::size_t conflictCount{0};  ///< conflicting steps over all pairs
        Conflict conflict;             ///< the earliest, lowest pair first
    };

    /** \brief Finds the earliest conflict of a set of paths and counts them all (a tie-breaker). A
        pair's conflicts depend only on its two (immutable) paths, so they are memoised by path ids:
        paths that differ from the last scan's in one member only cost the pairs with that member. */
    class ConflictScanner
    {
    public:
        ConflictScanner(PlanningContext &context, const std::vector<int> &group) : context_(context), group_(group) {}

        ConflictSummary scan(const GroupPaths &paths)
        {
            const int members = static_cast<int>(group_.size());
            ConflictSummary summary;
            int bestStep = std::numeric_limits<int>::max();
            int bestA = -1, bestB = -1;
            for (int a = 0; a < members; ++a)
                for (int b = a + 1; b < members; ++b)
                {
                    const PairConflicts pair = pairConflicts(paths, a, b);
                    summary.conflictCount += pair.count;
                    if (pair.count > 0 && pair.firstStep < bestStep)
                    {
                        bestStep = pair.firstStep;
                        bestA = a;
                        bestB = b;
                    }
                }
            if (bestA < 0)
                return summary;
            summary.hasConflict = true;
            summary.conflict = conflictAt(paths, bestA, bestB, bestStep);
            return summary;
        }

        /** \brief Whether members \e a and \e b collide anywhere. */
        bool conflicting(const GroupPaths &paths, int a, int b)
        {
            return pairConflicts(paths, std::min(a, b), std::max(a, b)).count > 0;
        }

        /** \brief Bytes held by the memo. */
        std::size_t memoryBytes() const { return memo_.size() * (sizeof(PairConflicts) + 32); }

    private:
        struct PairConflicts
        {
            int firstStep;
            int count;
        };

        bool swept() const { return context_.settings().parameters.checkBetweenSteps; }

        SweptFootprint sweepOf(const GroupPaths &paths, int member, int step) const
        {
            const AgentPath &path = *paths[member];
            return context_.robot(group_[member]).robotSweep(path.poseAt(step), path.motionAt(step));
        }

        /** Whether members a and b collide in step (swept) or at instant (instant-only) \e step. */
        bool collide(const GroupPaths &paths, int a, int b, int step) const
        {
            const SweptFootprint sweepA = sweepOf(paths, a, step);
            const SweptFootprint sweepB = sweepOf(paths, b, step);
            if (swept())
                return sweptOverlap(sweepA, sweepB, context_.settings().sweepResolution);
            const BoxFrame frameA = frameAt(sweepA, 0.0, 0.0);
            const BoxFrame frameB = frameAt(sweepB, 0.0, 0.0);
            return !boundingCirclesDisjoint(frameA, frameB) && overlaps(frameA, frameB);
        }

        PairConflicts pairConflicts(const GroupPaths &paths, int a, int b)
        {
            const std::uint64_t key = (paths[a]->id << 32) | paths[b]->id;
            const auto found = memo_.find(key);
            if (found != memo_.end())
                return found->second;
            // Motions of the same step are compared in lock-step; after its arrival a robot waits.
            // Swept: steps 0 .. last arrival - 1; instant-only: instants 0 .. last arrival.
            const int last = std::max(paths[a]->arrival(), paths[b]->arrival());
            const int end = swept() ? last : last + 1;
            PairConflicts pair{std::numeric_limits<int>::max(), 0};
            for (int step = 0; step < end; ++step)
                if (collide(paths, a, b, step))
                {
                    pair.firstStep = std::min(pair.firstStep, step);
                    ++pair.count;
                }
            memo_.emplace(key, pair);
            return pair;
        }

        Conflict conflictAt(const GroupPaths &paths, int a, int b, int step) const
        {
            const int window = static_cast<int>(context_.settings().parameters.constraintSteps);
            Conflict conflict;
            conflict.a = a;
            conflict.b = b;
            conflict.step = step;
            const SweptFootprint sweepA = sweepOf(paths, a, step);
            const SweptFootprint sweepB = sweepOf(paths, b, step);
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
}  // namespace ompl_pushr::detail

#endif
