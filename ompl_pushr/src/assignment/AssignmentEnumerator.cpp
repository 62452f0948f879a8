#include "ompl_pushr/assignment/AssignmentEnumerator.h"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/successive_shortest_path_nonnegative_weights.hpp>

namespace ompl_pushr
{
    namespace
    {
        using Traits = boost::adjacency_list_traits<boost::vecS, boost::vecS, boost::directedS>;
        // Weights are doubles holding integers (exact below 2^53): Boost's successive shortest paths
        // adds the "infinite" Dijkstra distance of vertices that fall out of the residual graph to
        // their potentials, which would overflow a signed integer type; for doubles it stays inf, and
        // such vertices never become reachable again.
        using FlowGraph = boost::adjacency_list<
            boost::vecS, boost::vecS, boost::directedS, boost::no_property,
            boost::property<boost::edge_capacity_t, long,
                            boost::property<boost::edge_residual_capacity_t, long,
                                            boost::property<boost::edge_reverse_t, Traits::edge_descriptor,
                                                            boost::property<boost::edge_weight_t, double>>>>>;

        void addArc(FlowGraph &graph, std::size_t from, std::size_t to, double weight)
        {
            auto capacity = boost::get(boost::edge_capacity, graph);
            auto reverse = boost::get(boost::edge_reverse, graph);
            auto weights = boost::get(boost::edge_weight, graph);
            const auto forward = boost::add_edge(from, to, graph).first;
            const auto backward = boost::add_edge(to, from, graph).first;
            capacity[forward] = 1;
            capacity[backward] = 0;
            weights[forward] = weight;
            weights[backward] = -weight;
            reverse[forward] = backward;
            reverse[backward] = forward;
        }
    }  // namespace

    std::size_t Assignment::size() const
    {
        return static_cast<std::size_t>(
            std::count_if(taskOfRobot.begin(), taskOfRobot.end(), [](int task) { return task >= 0; }));
    }

    bool AssignmentEnumerator::Later::operator()(const Subproblem &a, const Subproblem &b) const
    {
        if (a.key != b.key)
            return a.key > b.key;
        if (a.solved != b.solved)
            return !a.solved;  // a settled entry goes before an unsettled one with the same bound
        return a.sequence > b.sequence;
    }

    AssignmentEnumerator::AssignmentEnumerator(std::vector<std::vector<std::int64_t>> costs)
        : costs_(std::move(costs)), robots_(costs_.size()), tasks_(costs_.empty() ? 0 : costs_.front().size())
    {
        for (std::size_t i = 0; i < robots_; ++i)
        {
            if (costs_[i].size() != tasks_)
                throw std::invalid_argument("AssignmentEnumerator: cost row " + std::to_string(i) +
                                            " has the wrong length");
            for (std::int64_t cost : costs_[i])
                if (cost < 0 && cost != kForbidden)
                    throw std::invalid_argument("AssignmentEnumerator: negative cost in row " + std::to_string(i));
        }
        // The tie-break term sum |i - j| stays below one unit of true cost.
        tieScale_ = static_cast<std::int64_t>(std::max(robots_, tasks_)) * static_cast<std::int64_t>(robots_) + 1;

        Subproblem root;
        root.sequence = sequence_++;
        size_ = robots_;  // solve() reads the size it has to reach; find the real one first
        if (robots_ > 0 && tasks_ > 0)
        {
            size_ = 0;
            solve(root);  // with size_ = 0 every flow is enough: it reports the maximum cardinality
            size_ = root.taskOfRobot.empty() ? 0 : Assignment{root.taskOfRobot, 0}.size();
        }
        else
        {
            size_ = 0;
            root.taskOfRobot.assign(robots_, -1);
            root.solved = true;
            root.key = 0;
        }
        queue_.push_back(std::move(root));
    }

    std::int64_t AssignmentEnumerator::trueCost(const std::vector<int> &taskOfRobot) const
    {
        std::int64_t cost = 0;
        for (std::size_t i = 0; i < taskOfRobot.size(); ++i)
            if (taskOfRobot[i] >= 0)
                cost += costs_[i][static_cast<std::size_t>(taskOfRobot[i])];
        return cost;
    }

    bool AssignmentEnumerator::solve(Subproblem &subproblem)
    {
        ++solved_;
        std::vector<int> taskOfRobot(robots_, -1);
        std::vector<char> taskTaken(tasks_, 0);
        for (const auto &[robot, task] : subproblem.fixed)
        {
            taskOfRobot[robot] = task;
            taskTaken[task] = 1;
        }
        std::vector<char> forbidden(robots_ * tasks_, 0);
        for (const auto &[robot, task] : subproblem.forbidden)
            forbidden[robot * tasks_ + task] = 1;

        const auto weightOf = [this](std::size_t robot, std::size_t task)
        {
            const auto offset = static_cast<std::int64_t>(robot > task ? robot - task : task - robot);
            return costs_[robot][task] * tieScale_ + offset;
        };

        // Network: source 0, sink 1, then the free robots, then the free tasks.
        std::vector<std::size_t> freeRobots;
        std::vector<std::size_t> freeTasks;
        for (std::size_t i = 0; i < robots_; ++i)
            if (taskOfRobot[i] < 0)
                freeRobots.push_back(i);
        for (std::size_t j = 0; j < tasks_; ++j)
            if (!taskTaken[j])
                freeTasks.push_back(j);
        const std::size_t required = size_ - subproblem.fixed.size();

        if (required > 0 || size_ == 0)
        {
            FlowGraph graph(2 + freeRobots.size() + freeTasks.size());
            const std::size_t source = 0;
            const std::size_t sink = 1;
            const std::size_t firstTask = 2 + freeRobots.size();
            for (std::size_t r = 0; r < freeRobots.size(); ++r)
                addArc(graph, source, 2 + r, 0.0);
            for (std::size_t r = 0; r < freeRobots.size(); ++r)
                for (std::size_t t = 0; t < freeTasks.size(); ++t)
                {
                    const std::size_t robot = freeRobots[r];
                    const std::size_t task = freeTasks[t];
                    if (costs_[robot][task] != kForbidden && !forbidden[robot * tasks_ + task])
                        addArc(graph, 2 + r, firstTask + t, static_cast<double>(weightOf(robot, task)));
                }
            for (std::size_t t = 0; t < freeTasks.size(); ++t)
                addArc(graph, firstTask + t, sink, 0.0);

            boost::successive_shortest_path_nonnegative_weights(graph, source, sink);

            auto capacity = boost::get(boost::edge_capacity, graph);
            auto residual = boost::get(boost::edge_residual_capacity, graph);
            std::size_t flow = 0;
            for (std::size_t r = 0; r < freeRobots.size(); ++r)
                for (auto [edge, end] = boost::out_edges(2 + r, graph); edge != end; ++edge)
                {
                    const std::size_t target = boost::target(*edge, graph);
                    if (target >= firstTask && capacity[*edge] == 1 && residual[*edge] == 0)
                    {
                        taskOfRobot[freeRobots[r]] = static_cast<int>(freeTasks[target - firstTask]);
                        ++flow;
                    }
                }
            if (flow < required)
                return false;
        }

        std::int64_t key = 0;
        for (std::size_t i = 0; i < robots_; ++i)
            if (taskOfRobot[i] >= 0)
                key += weightOf(i, static_cast<std::size_t>(taskOfRobot[i]));
        subproblem.taskOfRobot = std::move(taskOfRobot);
        subproblem.key = key;
        subproblem.solved = true;
        return true;
    }

    void AssignmentEnumerator::settleFront()
    {
        while (!queue_.empty() && !queue_.front().solved)
        {
            if (stop_ && stop_())
                return;
            std::pop_heap(queue_.begin(), queue_.end(), Later());
            Subproblem subproblem = std::move(queue_.back());
            queue_.pop_back();
            if (solve(subproblem))
            {
                queue_.push_back(std::move(subproblem));
                std::push_heap(queue_.begin(), queue_.end(), Later());
            }
        }
    }

    std::optional<std::int64_t> AssignmentEnumerator::peekCost()
    {
        settleFront();
        if (queue_.empty())
            return std::nullopt;
        if (!queue_.front().solved)
            return nextCostLowerBound();
        return trueCost(queue_.front().taskOfRobot);
    }

    std::optional<std::int64_t> AssignmentEnumerator::nextCostLowerBound() const
    {
        if (queue_.empty())
            return std::nullopt;
        // Keys are cost * tieScale_ + a tie-break term below tieScale_.
        return queue_.front().key / tieScale_;
    }

    std::optional<Assignment> AssignmentEnumerator::next()
    {
        settleFront();
        if (queue_.empty() || !queue_.front().solved)
            return std::nullopt;
        std::pop_heap(queue_.begin(), queue_.end(), Later());
        Subproblem best = std::move(queue_.back());
        queue_.pop_back();
        ++listed_;

        // Partition the rest of best's subproblem: child k keeps best's first k-1 free pairs and
        // forbids its k-th, so every other assignment lies in exactly one child.
        std::vector<std::pair<int, int>> freePairs;
        for (std::size_t i = 0; i < robots_; ++i)
        {
            const int task = best.taskOfRobot[i];
            if (task < 0)
                continue;
            const std::pair<int, int> pair{static_cast<int>(i), task};
            if (std::find(best.fixed.begin(), best.fixed.end(), pair) == best.fixed.end())
                freePairs.push_back(pair);
        }
        for (std::size_t k = 0; k < freePairs.size(); ++k)
        {
            Subproblem child;
            child.fixed = best.fixed;
            child.fixed.insert(child.fixed.end(), freePairs.begin(), freePairs.begin() + static_cast<long>(k));
            child.forbidden = best.forbidden;
            child.forbidden.push_back(freePairs[k]);
            child.key = best.key;
            child.sequence = sequence_++;
            queue_.push_back(std::move(child));
            std::push_heap(queue_.begin(), queue_.end(), Later());
        }
        return Assignment{best.taskOfRobot, trueCost(best.taskOfRobot)};
    }
}  // namespace ompl_pushr
