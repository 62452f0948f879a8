#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <functional>
#include <random>
#include <set>

#include "ompl_pushr/assignment/AssignmentEnumerator.h"

using namespace ompl_pushr;

namespace
{
    using Costs = std::vector<std::vector<std::int64_t>>;

    /** Every matching of maximum cardinality with its cost, by brute force. */
    std::vector<Assignment> bruteForce(const Costs &costs)
    {
        const std::size_t n = costs.size();
        const std::size_t m = n ? costs[0].size() : 0;
        std::vector<Assignment> all;
        std::vector<int> current(n, -1);
        std::vector<char> used(m, 0);
        std::function<void(std::size_t, std::int64_t)> recurse = [&](std::size_t i, std::int64_t cost)
        {
            if (i == n)
            {
                all.push_back({current, cost});
                return;
            }
            recurse(i + 1, cost);
            for (std::size_t j = 0; j < m; ++j)
                if (!used[j] && costs[i][j] != AssignmentEnumerator::kForbidden)
                {
                    used[j] = 1;
                    current[i] = static_cast<int>(j);
                    recurse(i + 1, cost + costs[i][j]);
                    current[i] = -1;
                    used[j] = 0;
                }
        };
        recurse(0, 0);
        std::size_t best = 0;
        for (const auto &a : all)
            best = std::max(best, a.size());
        all.erase(std::remove_if(all.begin(), all.end(), [&](const Assignment &a) { return a.size() != best; }),
                  all.end());
        return all;
    }

    int offset(const Assignment &a)
    {
        int sum = 0;
        for (std::size_t i = 0; i < a.taskOfRobot.size(); ++i)
            if (a.taskOfRobot[i] >= 0)
                sum += std::abs(static_cast<int>(i) - a.taskOfRobot[i]);
        return sum;
    }
}  // namespace

TEST(AssignmentEnumerator, ListsEveryMaximumMatchingOnceInCostOrder)
{
    std::mt19937 rng(7);
    for (int trial = 0; trial < 60; ++trial)
    {
        const std::size_t n = 1 + rng() % 5;
        const std::size_t m = 1 + rng() % 5;
        Costs costs(n, std::vector<std::int64_t>(m));
        for (auto &row : costs)
            for (auto &cost : row)
                cost = rng() % 6 == 0 ? AssignmentEnumerator::kForbidden : static_cast<std::int64_t>(rng() % 5);
        const std::vector<Assignment> expected = bruteForce(costs);

        AssignmentEnumerator enumerator(costs);
        std::set<std::vector<int>> seen;
        std::int64_t previousCost = -1;
        int previousOffset = -1;
        while (true)
        {
            const auto peeked = enumerator.peekCost();
            const auto bound = enumerator.nextCostLowerBound();
            const auto next = enumerator.next();
            ASSERT_EQ(peeked.has_value(), next.has_value());
            if (!next)
                break;
            EXPECT_EQ(*peeked, next->cost);
            EXPECT_LE(*bound, next->cost);
            EXPECT_EQ(next->size(), enumerator.assignmentSize());
            EXPECT_TRUE(seen.insert(next->taskOfRobot).second) << "listed twice";
            std::int64_t recomputed = 0;
            for (std::size_t i = 0; i < n; ++i)
                if (next->taskOfRobot[i] >= 0)
                {
                    ASSERT_NE(costs[i][next->taskOfRobot[i]], AssignmentEnumerator::kForbidden);
                    recomputed += costs[i][next->taskOfRobot[i]];
                }
            EXPECT_EQ(recomputed, next->cost);
            ASSERT_GE(next->cost, previousCost) << "not in cost order (trial " << trial << ")";
            if (next->cost == previousCost)
                EXPECT_GE(offset(*next), previousOffset) << "equal costs must come nearest the identity first";
            previousCost = next->cost;
            previousOffset = offset(*next);
        }
        EXPECT_EQ(seen.size(), expected.size()) << "trial " << trial;
        EXPECT_EQ(enumerator.listed(), expected.size());
        if (!expected.empty())
            EXPECT_EQ(enumerator.assignmentSize(), expected.front().size());
    }
}

TEST(AssignmentEnumerator, GivesTheIdentityAmongEqualCostOptima)
{
    // All costs equal: every permutation is optimal; the identity comes first, then one swap.
    AssignmentEnumerator enumerator(Costs(3, std::vector<std::int64_t>(3, 4)));
    const auto first = enumerator.next();
    ASSERT_TRUE(first);
    EXPECT_EQ(first->taskOfRobot, (std::vector<int>{0, 1, 2}));
    EXPECT_EQ(first->cost, 12);
    const auto second = enumerator.next();
    ASSERT_TRUE(second);
    EXPECT_EQ(offset(*second), 2);
}

TEST(AssignmentEnumerator, AssignsOnlyTheCheapestRobotsWhenThereAreMoreRobots)
{
    // Three robots, one task: the cheapest robot takes it, the others are idle.
    AssignmentEnumerator enumerator({{5}, {2}, {9}});
    EXPECT_EQ(enumerator.assignmentSize(), 1u);
    const auto best = enumerator.next();
    ASSERT_TRUE(best);
    EXPECT_EQ(best->taskOfRobot, (std::vector<int>{-1, 0, -1}));
    EXPECT_EQ(best->cost, 2);
    EXPECT_EQ(enumerator.next()->cost, 5);
    EXPECT_EQ(enumerator.next()->cost, 9);
    EXPECT_FALSE(enumerator.next());
}
