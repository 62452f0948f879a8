#include "ompl_pushr/pipeline/SegmentPlanners.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include <ompl/util/Exception.h>

#include "ompl_pushr/multirobot/CLCBSSearch.h"
#include "ompl_pushr/multirobot/PrioritizedSearch.h"

namespace ompl_pushr
{
    namespace ob = ompl::base;

    namespace
    {
        // Times on the plan clock are sums of step durations; points closer than this are one instant.
        constexpr double kSameInstant = 1e-9;

        /** Extends a trajectory with a wait at its last pose until \e duration. */
        void padTo(Trajectory &trajectory, double duration)
        {
            if (trajectory.empty() || trajectory.back().time >= duration - kSameInstant)
                return;
            trajectory.back().direction = Direction::Stopped;
            TrajectoryPoint last = trajectory.back();
            last.time = duration;
            trajectory.push_back(last);
        }
    }  // namespace

    Trajectory waitingTrajectory(const Pose2 &pose, double duration)
    {
        Trajectory trajectory{{0.0, pose, Direction::Stopped, Phase::Wait}};
        if (duration > kSameInstant)
            trajectory.push_back({duration, pose, Direction::Stopped, Phase::Wait});
        return trajectory;
    }

    SegmentResult planStraightSegment(const SegmentRequest &request)
    {
        const MultiRobotProblem &problem = request.problem;
        SegmentResult result;
        result.planner = "straight";
        for (std::size_t i = 0; i < problem.robotCount(); ++i)
            if (request.moving[i])
                result.duration =
                    std::max(result.duration, distanceXY(problem.starts[i], problem.goals[i]) / problem.speed);
        for (std::size_t i = 0; i < problem.robotCount(); ++i)
        {
            if (!request.moving[i])
            {
                result.trajectories.push_back(waitingTrajectory(problem.starts[i], result.duration));
                continue;
            }
            const Pose2 &start = problem.starts[i];
            const double length = distanceXY(start, problem.goals[i]);
            const bool reverse = std::cos(start.yaw) * (problem.goals[i].x - start.x) +
                                     std::sin(start.yaw) * (problem.goals[i].y - start.y) <
                                 0.0;
            const Direction gear = reverse ? Direction::Reverse : Direction::Forward;
            Trajectory trajectory;
            for (double travelled = 0.0; travelled < length - 1e-9; travelled += problem.stepLength())
                trajectory.push_back({travelled / problem.speed,
                                      offsetAlongHeading(start, reverse ? -travelled : travelled), gear, Phase::Wait});
            trajectory.push_back({length / problem.speed, problem.goals[i], Direction::Stopped, Phase::Wait});
            padTo(trajectory, result.duration);
            result.trajectories.push_back(std::move(trajectory));
        }
        return result;
    }

    namespace
    {
        /** The moving robots of \e request in \e order (indices into the request), the others as box
            obstacles of their footprints. */
        MultiRobotProblem movingProblem(const SegmentRequest &request, const std::vector<std::size_t> &order)
        {
            const MultiRobotProblem &problem = request.problem;
            MultiRobotProblem moving = problem;
            moving.robots.clear();
            moving.starts.clear();
            moving.goals.clear();
            for (const std::size_t i : order)
            {
                moving.robots.push_back(problem.robots[i]);
                moving.starts.push_back(problem.starts[i]);
                moving.goals.push_back(problem.goals[i]);
            }
            for (std::size_t i = 0; i < problem.robotCount(); ++i)
                if (!request.moving[i])
                    moving.environment.boxObstacles.push_back(problem.robots[i].footprint.at(problem.starts[i]));
            return moving;
        }

        /** Runs \e solve (a search of the moving robots in \e order) and spreads its trajectories over the
            request's robots, the others waiting. */
        template <typename Search>
        SegmentResult planMovingRobots(const SegmentRequest &request, const std::vector<std::size_t> &order,
                                       const std::string &plannerName, const CLCBSParameters &parameters,
                                       const ob::PlannerTerminationCondition &ptc)
        {
            const MultiRobotProblem &problem = request.problem;
            SegmentResult result;
            result.planner = plannerName;
            MultiRobotSolution solution;
            try
            {
                Search search(movingProblem(request, order), parameters);
                solution = search.solve(ptc);
            }
            catch (const ompl::Exception &e)
            {
                result.status = PlanningStatus::Infeasible;
                result.message = plannerName + " rejects the segment: " + e.what();
                return result;
            }
            if (!solution.solved())
            {
                result.status =
                    solution.status == PlanningStatus::Approximate ? PlanningStatus::Timeout : solution.status;
                result.message = plannerName + " " + toString(solution.status) +
                                 (solution.message.empty() ? std::string() : ": " + solution.message);
                return result;
            }
            if (solution.trajectories.size() != order.size())
            {
                result.status = PlanningStatus::Infeasible;
                result.message = plannerName + " returned " + std::to_string(solution.trajectories.size()) +
                                 " trajectories for " + std::to_string(order.size()) + " robots";
                return result;
            }
            for (const Trajectory &trajectory : solution.trajectories)
                if (!trajectory.empty())
                    result.duration = std::max(result.duration, trajectory.back().time);
            result.trajectories.resize(problem.robotCount());
            for (std::size_t i = 0; i < problem.robotCount(); ++i)
                if (!request.moving[i])
                    result.trajectories[i] = waitingTrajectory(problem.starts[i], result.duration);
            for (std::size_t k = 0; k < order.size(); ++k)
            {
                Trajectory &trajectory = result.trajectories[order[k]];
                trajectory = std::move(solution.trajectories[k]);
                padTo(trajectory, result.duration);
            }
            return result;
        }

        std::vector<std::size_t> movingRobots(const SegmentRequest &request)
        {
            std::vector<std::size_t> order;
            for (std::size_t i = 0; i < request.problem.robotCount(); ++i)
                if (request.moving[i])
                    order.push_back(i);
            return order;
        }
    }  // namespace

    SegmentResult planSegmentWithCLCBS(const SegmentRequest &request, const ob::PlannerTerminationCondition &ptc)
    {
        return planMovingRobots<CLCBSSearch>(request, movingRobots(request), "CL-CBS", request.search, ptc);
    }

    std::vector<std::vector<std::size_t>> priorityOrders(const SegmentRequest &request)
    {
        const MultiRobotProblem &problem = request.problem;
        const std::vector<std::size_t> moving = movingRobots(request);
        const auto distance = [&problem](std::size_t i) { return distanceXY(problem.starts[i], problem.goals[i]); };
        std::vector<std::vector<std::size_t>> orders;
        const auto add = [&orders](std::vector<std::size_t> order)
        {
            if (std::find(orders.begin(), orders.end(), order) == orders.end())
                orders.push_back(std::move(order));
        };
        add(moving);
        std::vector<std::size_t> order = moving;
        std::reverse(order.begin(), order.end());
        add(order);
        // The longest drive first (it has the fewest ways around the others), then the shortest first.
        std::stable_sort(order.begin(), order.end(),
                         [&](std::size_t a, std::size_t b) { return distance(a) > distance(b); });
        add(order);
        std::reverse(order.begin(), order.end());
        add(order);
        return orders;
    }

    SegmentResult planSegmentPrioritized(const SegmentRequest &request, const std::vector<std::size_t> &order,
                                         const ob::PlannerTerminationCondition &ptc)
    {
        return planMovingRobots<PrioritizedSearch>(request, order, "prioritized", request.search, ptc);
    }

    double soloDuration(const SegmentRequest &request, std::size_t i, const Pose2 &goal,
                        const CLCBSParameters &parameters, const ob::PlannerTerminationCondition &ptc)
    {
        const MultiRobotProblem &problem = request.problem;
        MultiRobotProblem solo = problem;
        solo.robots = {problem.robots[i]};
        solo.starts = {problem.starts[i]};
        solo.goals = {goal};
        for (std::size_t k = 0; k < problem.robotCount(); ++k)
            if (k != i && !request.moving[k])
                solo.environment.boxObstacles.push_back(problem.robots[k].footprint.at(problem.starts[k]));
        try
        {
            CLCBSSearch search(std::move(solo), parameters);
            const MultiRobotSolution solution = search.solve(ptc);
            return solution.solved() ? solution.makespan : std::numeric_limits<double>::infinity();
        }
        catch (const ompl::Exception &)
        {
            return std::numeric_limits<double>::infinity();
        }
    }
}  // namespace ompl_pushr
