#ifndef OMPL_PUSHR_ASSIGNMENT_ASSIGNMENT_ENUMERATOR_H
#define OMPL_PUSHR_ASSIGNMENT_ASSIGNMENT_ENUMERATOR_H

#include <cstdint>
#include <functional>
#include <optional>
#include <utility>
#include <vector>

namespace ompl_pushr
{
    /** \brief One robot-to-task matching: each robot takes at most one task and each task goes to at
        most one robot. */
    struct Assignment
    {
        std::vector<int> taskOfRobot;  ///< task index per robot, -1 = no task
        std::int64_t cost{0};          ///< sum of the chosen pairs' costs

        /** \brief Number of robots with a task. */
        std::size_t size() const;
    };

    /** \brief Lists the assignments of a cost matrix in order of nondecreasing cost (Murty's
        partitioning, Murty 1968), each of maximum cardinality: as many pairs as the allowed pairs
        permit, min(robots, tasks) when every pair is allowed. ECBS-TA draws its root nodes from it.

        Each subproblem fixes some pairs and forbids others; it is solved as a min-cost max-flow on the
        bipartite robot/task network with Boost.Graph's successive shortest paths, and lazily, only
        when its parent's cost bound reaches the front of the queue.

        Ties: among assignments of equal cost, the one nearest the identity comes first, i.e. with the
        smallest sum over its pairs of |robot index - task index|, so a file's own order (robot k with
        task k) wins when it is optimal. Remaining ties follow the flow solver, which is deterministic
        (it scans robots, then tasks, in index order). */
    class AssignmentEnumerator
    {
    public:
        /** \brief Marks a pair that may not be assigned. */
        static constexpr std::int64_t kForbidden = -1;

        /** \brief \e costs[robot][task] >= 0 or kForbidden; every row has the same length. */
        explicit AssignmentEnumerator(std::vector<std::vector<std::int64_t>> costs);

        std::size_t robotCount() const { return robots_; }
        std::size_t taskCount() const { return tasks_; }

        /** \brief Pairs in every listed assignment (the maximum cardinality of the allowed pairs). */
        std::size_t assignmentSize() const { return size_; }

        /** \brief Cost of the assignment next() will return, without consuming it; nullopt once all
            are listed. */
        std::optional<std::int64_t> peekCost();

        /** \brief A lower bound on peekCost() that solves nothing (the best bound in the queue);
            nullopt once all are listed. */
        std::optional<std::int64_t> nextCostLowerBound() const;

        /** \brief The next assignment in cost order, nullopt once all are listed. */
        std::optional<Assignment> next();

        /** \brief A check polled between min-cost-flow solves; once it returns true, peekCost()
            returns nextCostLowerBound() and next() nullopt instead of solving further. */
        void setStopCondition(std::function<bool()> stop) { stop_ = std::move(stop); }

        /** \brief Assignments returned so far. */
        std::size_t listed() const { return listed_; }

        /** \brief Min-cost-flow problems solved so far (a measure of the enumeration's work). */
        std::size_t solvedSubproblems() const { return solved_; }

    private:
        struct Subproblem
        {
            std::vector<std::pair<int, int>> fixed;      ///< (robot, task) pairs that must be taken
            std::vector<std::pair<int, int>> forbidden;  ///< (robot, task) pairs that may not
            std::vector<int> taskOfRobot;                ///< the solution once solved
            std::int64_t key{0};                         ///< tie-broken cost, or its lower bound
            bool solved{false};
            std::uint64_t sequence{0};
        };
        struct Later
        {
            bool operator()(const Subproblem &a, const Subproblem &b) const;
        };

        bool solve(Subproblem &subproblem);
        void settleFront();
        std::int64_t trueCost(const std::vector<int> &taskOfRobot) const;

        std::vector<std::vector<std::int64_t>> costs_;
        std::size_t robots_{0};
        std::size_t tasks_{0};
        std::size_t size_{0};
        std::int64_t tieScale_{1};
        std::vector<Subproblem> queue_;  ///< a heap under Later
        std::uint64_t sequence_{0};
        std::size_t listed_{0};
        std::size_t solved_{0};
        std::function<bool()> stop_;
    };
}  // namespace ompl_pushr

#endif
