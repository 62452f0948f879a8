#include "ompl_pushr/multirobot/MultiRobotShortcutter.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>

#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/util/Console.h>

#include "detail/PlanningContext.h"
#include "detail/SteeringSteps.h"
#include "ompl_pushr/plan/PlanValidator.h"
#include "ompl_pushr/plan/TimeLimit.h"

namespace ob = ompl::base;

namespace ompl_pushr
{
    namespace
    {
        using detail::SweptFootprint;

        /** Relative slack on the time grid and on a step's length (rounding of the stored values). */
        constexpr double kGridTolerance = 1e-6;
        /** How far (metres, radians) a trajectory pose may lie off the arc read back from it, and the end of
            a shortcut's last step off the pose it joins (the plan validator allows 1e-6). */
        constexpr double kPoseTolerance = 1e-7;

        bool samePose(const Pose2 &a, const Pose2 &b)
        {
            return distanceXY(a, b) <= 1e-9 && std::abs(angleDifference(a.yaw, b.yaw)) <= 1e-9;
        }

        /** One robot's plan as the low level sees it: poses 0..arrival, the motion of each step, and the
            swept footprint of each step with the robot-robot margins; parked at its goal afterwards. */
        struct RobotPath
        {
            std::vector<Pose2> poses;
            std::vector<ArcMotion> motions;
            std::vector<SweptFootprint> sweeps;
            SweptFootprint parked;
            double cost{0.0};  ///< the low level's cost of the motions
            /** Bounding box of every sweep and of the parked footprint. */
            double minX{0.0}, minY{0.0}, maxX{0.0}, maxY{0.0};

            int arrival() const { return static_cast<int>(motions.size()); }
            const SweptFootprint &sweepAt(int step) const { return step < arrival() ? sweeps[step] : parked; }
        };

        /** The bounding box of sweeps [from, end) and of \e parked. */
        void boundingBox(const std::vector<SweptFootprint> &sweeps, std::size_t from, const SweptFootprint &parked,
                         double &minX, double &minY, double &maxX, double &maxY)
        {
            minX = parked.startX - parked.reach;
            maxX = parked.startX + parked.reach;
            minY = parked.startY - parked.reach;
            maxY = parked.startY + parked.reach;
            for (std::size_t k = from; k < sweeps.size(); ++k)
            {
                const SweptFootprint &s = sweeps[k];
                minX = std::min(minX, s.startX - s.reach);
                maxX = std::max(maxX, s.startX + s.reach);
                minY = std::min(minY, s.startY - s.reach);
                maxY = std::max(maxY, s.startY + s.reach);
            }
        }
    }  // namespace

    /** One call of shortcut(): the paths being shortened and the checks against the others. */
    class MultiRobotShortcutter::Pass
    {
    public:
        Pass(const MultiRobotProblem &problem, const CLCBSParameters &parameters, std::size_t maxAttempts,
             bool keepCost, ShortcutStatistics &statistics)
            : context_(problem, parameters, "MultiRobotShortcutter"),
              parameters_(parameters),
              maxAttempts_(maxAttempts),
              keepCost_(keepCost),
              statistics_(statistics),
              se2_(std::make_shared<ob::SE2StateSpace>())
        {
            from_ = se2_->allocState();
            to_ = se2_->allocState();
            for (int i = 0; i < context_.robotCount(); ++i)
            {
                forwardOnly_.push_back(context_.robot(i));
                forwardOnly_.back().reedsShepp = false;
                forwardOnly_.back().steering.reset();
            }
        }

        ~Pass()
        {
            se2_->freeState(from_);
            se2_->freeState(to_);
        }

        Pass(const Pass &) = delete;
        Pass &operator=(const Pass &) = delete;

        /** Reads the trajectories back into paths; "" or why they are not on the searches' grid. */
        std::string read(const std::vector<Trajectory> &trajectories)
        {
            const MultiRobotProblem &problem = context_.problem();
            const double dt = problem.stepDuration;
            const double step = context_.settings().stepLength;
            if (trajectories.size() != problem.robotCount())
                return "the plan has " + std::to_string(trajectories.size()) + " trajectories for " +
                       std::to_string(problem.robotCount()) + " robots";
            for (std::size_t i = 0; i < trajectories.size(); ++i)
            {
                const Trajectory &trajectory = trajectories[i];
                const std::string robot = "robot " + std::to_string(i);
                if (trajectory.empty())
                    return robot + " has an empty trajectory";
                for (std::size_t k = 0; k < trajectory.size(); ++k)
                    if (std::abs(trajectory[k].time - k * dt) > kGridTolerance * std::max(1.0, k * dt))
                        return robot + ": point " + std::to_string(k) + " is not at " + std::to_string(k) +
                               " step durations";
                std::size_t last = trajectory.size() - 1;
                while (last > 0 && samePose(trajectory[last - 1].pose, trajectory.back().pose))
                    --last;
                RobotPath path;
                for (std::size_t k = 0; k <= last; ++k)
                    path.poses.push_back(trajectory[k].pose);
                for (std::size_t k = 0; k < last; ++k)
                {
                    if (samePose(path.poses[k], path.poses[k + 1]))
                    {
                        path.motions.push_back({});
                        continue;
                    }
                    const std::optional<ArcMotion> arc =
                        reconstructArc(path.poses[k], path.poses[k + 1], trajectory[k].direction != Direction::Reverse,
                                       kPoseTolerance);
                    if (!arc || std::abs(arc->length) > step * (1.0 + kGridTolerance))
                        return robot + ": step " + std::to_string(k) +
                               " is not one car motion of at most a step length";
                    path.motions.push_back(*arc);
                }
                buildSweeps(static_cast<int>(i), path);
                path.cost = detail::motionsCost(parameters_, step, path.motions);
                paths_.push_back(std::move(path));
            }
            return "";
        }

        /** Arrival step of every robot. */
        std::vector<int> arrivals() const
        {
            std::vector<int> steps;
            for (const RobotPath &path : paths_)
                steps.push_back(path.arrival());
            return steps;
        }

        /** One pass over the robots, latest arrival first, adding the steps saved to \e saved; false when the
            termination condition or the attempt limit stopped it. */
        bool run(const ob::PlannerTerminationCondition &ptc, std::size_t &saved)
        {
            std::vector<int> order(paths_.size());
            std::iota(order.begin(), order.end(), 0);
            std::stable_sort(order.begin(), order.end(),
                             [this](int a, int b) { return paths_[a].arrival() > paths_[b].arrival(); });
            for (const int robot : order)
                if (!shortenRobot(robot, ptc, saved))
                    return false;
            return true;
        }

        /** The plan of the current paths, every robot waiting at its goal until the last arrives. */
        std::vector<Trajectory> trajectories() const
        {
            int makespan = 0;
            for (const RobotPath &path : paths_)
                makespan = std::max(makespan, path.arrival());
            const double dt = context_.problem().stepDuration;
            std::vector<Trajectory> result;
            for (const RobotPath &path : paths_)
            {
                Trajectory trajectory;
                for (int k = 0; k <= makespan; ++k)
                {
                    TrajectoryPoint point;
                    point.time = k * dt;
                    point.pose = path.poses[std::min(k, path.arrival())];
                    const double length = k < path.arrival() ? path.motions[k].length : 0.0;
                    point.direction =
                        length > 0.0 ? Direction::Forward : (length < 0.0 ? Direction::Reverse : Direction::Stopped);
                    point.phase = Phase::Wait;
                    trajectory.push_back(point);
                }
                result.push_back(std::move(trajectory));
            }
            return result;
        }

        /** The low level's cost of every path. */
        double cost() const
        {
            double total = 0.0;
            for (const RobotPath &path : paths_)
                total += path.cost;
            return total;
        }

    private:
        /** The sweeps, parked footprint and bounding box of a path read from a trajectory. */
        void buildSweeps(int robot, RobotPath &path) const
        {
            const detail::RobotPlanningModel &model = context_.robot(robot);
            path.sweeps.resize(path.motions.size());
            for (std::size_t k = 0; k < path.motions.size(); ++k)
                path.sweeps[k] = model.robotSweep(path.poses[k], path.motions[k]);
            path.parked = model.robotSweep(path.poses.back(), {});
            boundingBox(path.sweeps, 0, path.parked, path.minX, path.minY, path.maxX, path.maxY);
        }

        /** Tries shortcuts along one robot's path: from each start step a the one that saves most (the
            longest of those); false when the termination condition or the attempt limit stopped it. */
        bool shortenRobot(int robot, const ob::PlannerTerminationCondition &ptc, std::size_t &saved)
        {
            const double step = context_.settings().stepLength;
            memo_.clear();
            for (int a = 0; a + 2 <= paths_[robot].arrival(); ++a)
            {
                const RobotPath &path = paths_[robot];
                int best = 0;
                for (int b = path.arrival(); b >= a + 2; --b)
                {
                    const int span = b - a;
                    // A curve of m steps is at most m step lengths long and at least as long as the chord.
                    const double chord = distanceXY(path.poses[a], path.poses[b]);
                    if (span - static_cast<int>(std::ceil(chord / step - 1e-9)) <= best)
                        continue;
                    if (ptc() || (maxAttempts_ > 0 && statistics_.attempts >= maxAttempts_))
                    {
                        accept(robot, best, saved);
                        return false;
                    }
                    ++statistics_.attempts;
                    best = std::max(best, tryShortcut(robot, a, b, best));
                }
                accept(robot, best, saved);
            }
            return true;
        }

        /** Makes best_ the robot's path if it saves \e gain > 0 steps. */
        void accept(int robot, int gain, std::size_t &saved)
        {
            if (gain <= 0)
                return;
            paths_[robot] = std::move(best_);
            memo_.clear();
            saved += static_cast<std::size_t>(gain);
            ++statistics_.accepted;
        }

        /** The path with steps a..b of \e robot's path replaced by its steering curve, in best_, if that
            saves more than \e least steps and is clear; returns the steps saved (0: refused). A Reeds-Shepp
            curve with a reverse piece is followed by the forward-only (Dubins) curve between the same poses:
            longer, but without the reversing and gear-change penalties, and elsewhere. */
        int tryShortcut(int robot, int a, int b, int least)
        {
            bool reverses = false;
            const int gain = tryCurve(robot, context_.robot(robot), a, b, least, reverses);
            if (!reverses)
                return gain;
            if (maxAttempts_ > 0 && statistics_.attempts >= maxAttempts_)
                return gain;
            ++statistics_.attempts;
            const int forward = tryCurve(robot, forwardOnly_[robot], a, b, std::max(least, gain), reverses);
            return std::max(gain, forward);
        }

        /** tryShortcut() with the curves of \e model; \e reverses tells whether its curve has a reverse piece. */
        int tryCurve(int robot, const detail::RobotPlanningModel &model, int a, int b, int least, bool &reverses)
        {
            const RobotPath &path = paths_[robot];
            reverses = false;
            const Pose2 &from = path.poses[a];
            const Pose2 &to = path.poses[b];
            auto *s1 = from_->as<ob::SE2StateSpace::StateType>();
            auto *s2 = to_->as<ob::SE2StateSpace::StateType>();
            s1->setXY(from.x, from.y);
            s1->setYaw(from.yaw);
            s2->setXY(to.x, to.y);
            s2->setYaw(to.yaw);
            detail::ShotSegment segments[5];
            // No pieces (the same pose: a stretch of waits) drops the waits.
            const int count = detail::collectSegments(model, from_, to_, segments);
            if (count < 0)
                return 0;
            const Pose2 end = detail::splitIntoSteps(segments, count, context_.settings().stepLength, from, curvePoses_,
                                                     curveMotions_);
            for (int k = 0; k < count; ++k)
                reverses = reverses || segments[k].length < 0.0;
            const int m = static_cast<int>(curveMotions_.size());
            const int span = b - a;
            if (span - m <= least || distanceXY(end, to) > kPoseTolerance ||
                std::abs(angleDifference(end.yaw, to.yaw)) > kPoseTolerance)
                return 0;
            // The robot's search cost (penalties of turns, reversing and gear changes; a wait costs a step
            // length) must not rise, if asked; waits only add to it.
            const double stepLength = context_.settings().stepLength;
            double cost = 0.0;
            if (keepCost_)
            {
                candidateMotions_.assign(path.motions.begin(), path.motions.begin() + a);
                candidateMotions_.insert(candidateMotions_.end(), curveMotions_.begin(), curveMotions_.end());
                candidateMotions_.insert(candidateMotions_.end(), path.motions.begin() + b, path.motions.end());
                cost = detail::motionsCost(parameters_, stepLength, candidateMotions_);
                if (cost > path.cost + 1e-9)
                    return 0;
            }
            // The static world: only the new steps are new.
            curveSweeps_.clear();
            for (int k = 0; k < m; ++k)
            {
                const detail::PoseFrame frame(curvePoses_[k]);
                if (context_.obstacles().collides(model.staticSweep(frame, curveMotions_[k])))
                    return 0;
                curveSweeps_.push_back(model.robotSweep(frame, curveMotions_[k]));
            }
            // The others, from step a on: the curve, w waits at pose b, then the rest of the path re-timed.
            for (int waits = 0; span - m - waits > least; ++waits)
            {
                if (keepCost_ && cost + waits * stepLength > path.cost + 1e-9)
                    return 0;
                newSweeps_.assign(curveSweeps_.begin(), curveSweeps_.end());
                newSweeps_.insert(newSweeps_.end(), static_cast<std::size_t>(waits), model.robotSweep(to, {}));
                const int gain = span - m - waits;
                if (!clearOfOthers(robot, a, b, gain))
                    continue;
                RobotPath shorter;
                shorter.poses.assign(path.poses.begin(), path.poses.begin() + a);
                shorter.poses.insert(shorter.poses.end(), curvePoses_.begin(), curvePoses_.end());
                shorter.poses.insert(shorter.poses.end(), static_cast<std::size_t>(waits), to);
                shorter.poses.insert(shorter.poses.end(), path.poses.begin() + b, path.poses.end());
                shorter.motions.assign(path.motions.begin(), path.motions.begin() + a);
                shorter.motions.insert(shorter.motions.end(), curveMotions_.begin(), curveMotions_.end());
                shorter.motions.insert(shorter.motions.end(), static_cast<std::size_t>(waits), ArcMotion{});
                shorter.motions.insert(shorter.motions.end(), path.motions.begin() + b, path.motions.end());
                shorter.sweeps.assign(path.sweeps.begin(), path.sweeps.begin() + a);
                shorter.sweeps.insert(shorter.sweeps.end(), newSweeps_.begin(), newSweeps_.end());
                shorter.sweeps.insert(shorter.sweeps.end(), path.sweeps.begin() + b, path.sweeps.end());
                shorter.parked = path.parked;
                shorter.cost = detail::motionsCost(parameters_, stepLength, shorter.motions);
                boundingBox(shorter.sweeps, 0, shorter.parked, shorter.minX, shorter.minY, shorter.maxX, shorter.maxY);
                best_ = std::move(shorter);
                return gain;
            }
            return 0;
        }

        /** Whether the robot's path with steps a..b replaced by newSweeps_ (from step a on), its steps from b on
            running \e gain steps earlier and then parked at its goal clears every other robot, in lock-step
            (whoever has arrived waits at its goal). The re-timed steps do not depend on a and b, only on the
            gain: they are memoised until the robot's path changes. */
        bool clearOfOthers(int robot, int a, int b, int gain)
        {
            const RobotPath &path = paths_[robot];
            const double resolution = context_.settings().sweepResolution;
            double minX = INFINITY, minY = INFINITY, maxX = -INFINITY, maxY = -INFINITY;
            for (const SweptFootprint &sweep : newSweeps_)
            {
                minX = std::min(minX, sweep.startX - sweep.reach);
                maxX = std::max(maxX, sweep.startX + sweep.reach);
                minY = std::min(minY, sweep.startY - sweep.reach);
                maxY = std::max(maxY, sweep.startY + sweep.reach);
            }
            // Re-timed steps already known to collide refuse the candidate at once.
            const std::size_t g = static_cast<std::size_t>(gain);
            if (g < memo_.size() && !memo_[g].empty())
                for (int k = b; k <= path.arrival(); ++k)
                    if (memo_[g][static_cast<std::size_t>(k)] == 0)
                        return false;
            // The new steps in time order (a contact ends the check early), against the robots near them.
            const int count = static_cast<int>(newSweeps_.size());
            near_.clear();
            for (int other = 0; count > 0 && other < static_cast<int>(paths_.size()); ++other)
            {
                const RobotPath &them = paths_[other];
                if (other != robot && them.maxX >= minX && them.minX <= maxX && them.maxY >= minY && them.minY <= maxY)
                    near_.push_back(other);
            }
            for (int k = 0; k < count; ++k)
                for (const int other : near_)
                    if (detail::sweptOverlap(newSweeps_[k], paths_[other].sweepAt(a + k), resolution))
                        return false;
            for (int k = b; k <= path.arrival(); ++k)
                if (!shiftedClear(robot, k, gain))
                    return false;
            return true;
        }

        /** Whether the robot's step \e k (k = arrival: its parking from then on) run \e gain steps earlier
            clears every other robot. */
        bool shiftedClear(int robot, int k, int gain)
        {
            if (memo_.size() <= static_cast<std::size_t>(gain))
                memo_.resize(static_cast<std::size_t>(gain) + 1);
            std::vector<signed char> &known = memo_[static_cast<std::size_t>(gain)];
            const RobotPath &path = paths_[robot];
            if (known.empty())
                known.assign(static_cast<std::size_t>(path.arrival()) + 1, -1);
            signed char &entry = known[static_cast<std::size_t>(k)];
            if (entry >= 0)
                return entry == 1;
            const double resolution = context_.settings().sweepResolution;
            const int at = k - gain;
            bool clear = true;
            for (int other = 0; clear && other < static_cast<int>(paths_.size()); ++other)
            {
                if (other == robot)
                    continue;
                const RobotPath &them = paths_[other];
                if (k < path.arrival())
                {
                    clear = !detail::sweptOverlap(path.sweeps[k], them.sweepAt(at), resolution);
                    continue;
                }
                // Parked from step `at` on; the last step's sweep ends at both parked poses.
                const SweptFootprint &parked = path.parked;
                if (them.maxX < parked.startX - parked.reach || them.minX > parked.startX + parked.reach ||
                    them.maxY < parked.startY - parked.reach || them.minY > parked.startY + parked.reach)
                    continue;
                for (int step = at; clear && step < them.arrival(); ++step)
                    clear = !detail::sweptOverlap(parked, them.sweeps[step], resolution);
            }
            entry = clear ? 1 : 0;
            return clear;
        }

        detail::PlanningContext context_;
        CLCBSParameters parameters_;
        std::size_t maxAttempts_;
        bool keepCost_;
        ShortcutStatistics &statistics_;
        std::vector<RobotPath> paths_;
        /** Every robot's model steering with Dubins curves (see tryShortcut()). */
        std::vector<detail::RobotPlanningModel> forwardOnly_;
        RobotPath best_;
        std::shared_ptr<ob::SE2StateSpace> se2_;
        ob::State *from_{nullptr};
        ob::State *to_{nullptr};
        std::vector<Pose2> curvePoses_;
        std::vector<ArcMotion> curveMotions_;
        std::vector<SweptFootprint> curveSweeps_;
        std::vector<SweptFootprint> newSweeps_;
        std::vector<int> near_;
        std::vector<ArcMotion> candidateMotions_;
        /** memo_[gain][k]: whether the robot's step k run gain steps earlier is clear (-1 unknown). */
        std::vector<std::vector<signed char>> memo_;
    };

    MultiRobotShortcutter::MultiRobotShortcutter(MultiRobotProblem problem, CLCBSParameters parameters)
        : problem_(std::move(problem)), parameters_(parameters)
    {
        // Fails early on a malformed problem or bad parameters, as the searches do.
        detail::PlanningContext(problem_, parameters_, "MultiRobotShortcutter");
    }

    MultiRobotShortcutter::~MultiRobotShortcutter() = default;

    MultiRobotSolution MultiRobotShortcutter::shortcut(const MultiRobotSolution &solution, double timeLimit)
    {
        return shortcut(solution, timeLimitCondition(timeLimit));
    }

    MultiRobotSolution MultiRobotShortcutter::shortcut(const MultiRobotSolution &solution,
                                                       const ob::PlannerTerminationCondition &ptc)
    {
        const auto begin = std::chrono::steady_clock::now();
        statistics_ = ShortcutStatistics();
        auto finish = [&](const MultiRobotSolution &result)
        {
            statistics_.makespanAfter = result.makespan;
            statistics_.flowtimeAfter = result.flowtime;
            statistics_.runtime = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
            return result;
        };
        statistics_.makespanBefore = solution.makespan;
        statistics_.flowtimeBefore = solution.flowtime;
        if (!solution.solved())
        {
            statistics_.skipped = "the solution is not solved";
            return finish(solution);
        }
        Pass pass(problem_, parameters_, maxAttempts_, keepCost_, statistics_);
        statistics_.skipped = pass.read(solution.trajectories);
        if (!statistics_.skipped.empty())
        {
            OMPL_WARN("MultiRobotShortcutter: not shortened: %s", statistics_.skipped.c_str());
            return finish(solution);
        }
        const double dt = problem_.stepDuration;
        const std::vector<int> before = pass.arrivals();
        const double costBefore = pass.cost();
        statistics_.makespanBefore = dt * *std::max_element(before.begin(), before.end());
        statistics_.flowtimeBefore = dt * std::accumulate(before.begin(), before.end(), 0);

        std::size_t saved = 0;
        for (unsigned round = 0; round < std::max(1u, maxPasses_); ++round)
        {
            const std::size_t savedBefore = saved;
            if (!pass.run(ptc, saved) || saved == savedBefore)
                break;
        }
        statistics_.stepsSaved = saved;
        if (saved == 0)
        {
            MultiRobotSolution unchanged = solution;
            unchanged.makespan = statistics_.makespanBefore;
            unchanged.flowtime = statistics_.flowtimeBefore;
            return finish(unchanged);
        }

        MultiRobotSolution shorter = solution;
        shorter.trajectories = pass.trajectories();
        const std::vector<int> after = pass.arrivals();
        shorter.makespan = dt * *std::max_element(after.begin(), after.end());
        shorter.flowtime = dt * std::accumulate(after.begin(), after.end(), 0);
        shorter.cost = solution.cost + (pass.cost() - costBefore);
        const PlanValidationReport report = validatePlan(problem_, shorter.trajectories);
        if (!report.valid)
        {
            statistics_.reverted = true;
            OMPL_WARN(
                "MultiRobotShortcutter: the plan validator rejects the shortened plan (%zu violations%s%s); "
                "returning the plan unchanged",
                report.violationCount, report.violations.empty() ? "" : ", first: ",
                report.violations.empty() ? "" : report.violations.front().c_str());
            MultiRobotSolution unchanged = solution;
            unchanged.makespan = statistics_.makespanBefore;
            unchanged.flowtime = statistics_.flowtimeBefore;
            return finish(unchanged);
        }
        OMPL_INFORM(
            "MultiRobotShortcutter: %zu shortcuts in %zu attempts: makespan %.2f -> %.2f s, flowtime %.2f -> "
            "%.2f s",
            statistics_.accepted, statistics_.attempts, statistics_.makespanBefore, shorter.makespan,
            statistics_.flowtimeBefore, shorter.flowtime);
        return finish(shorter);
    }
}  // namespace ompl_pushr
