#include "detail/BlockTracker.h"

#include <algorithm>
#include <cmath>

namespace ompl_pushr::plan_check
{
    namespace
    {
        /** The Push-phase runs of the first \e points points: [first Push point, the point that ends the run]. */
        std::vector<std::pair<std::size_t, std::size_t>> pushRuns(const Trajectory &trajectory, std::size_t points)
        {
            std::vector<std::pair<std::size_t, std::size_t>> runs;
            for (std::size_t i = 0; i < points;)
            {
                if (trajectory[i].phase != Phase::Push)
                {
                    ++i;
                    continue;
                }
                std::size_t next = i + 1;
                while (next < points &&
                       (trajectory[next].phase == Phase::Push || trajectory[next].phase == Phase::Wait))
                    ++next;
                runs.emplace_back(i, std::min(next, points - 1));
                i = next;
            }
            return runs;
        }

    }  // namespace

    std::string blockLabel(const Scenario &scenario, int block)
    {
        const std::string &name = scenario.blocks[block].name;
        if (name.empty())
            return "block " + std::to_string(block);
        return name.rfind("block", 0) == 0 ? name : "block " + name;
    }

    BlockTracker::BlockTracker(const Scenario &scenario, const Plan &plan, const std::vector<std::size_t> &points,
                               const PlanCheckerOptions &options, ViolationLog &log)
        : scenario_(scenario),
          car_(options.physics ? options.physics->car : scenario.physics.car),
          carries_(points.size()),
          pushesOf_(scenario.blockCount())
    {
        readCarries(plan, points, log);
        followBlocks(plan, options, log);
    }

    void BlockTracker::readCarries(const Plan &plan, const std::vector<std::size_t> &points, ViolationLog &log)
    {
        for (std::size_t i = 0; i < points.size(); ++i)
        {
            const int robot = static_cast<int>(i);
            const std::vector<int> none;
            const std::vector<int> &blocks = i < plan.blocksOfRobot.size() ? plan.blocksOfRobot[i] : none;
            const auto runs = points[i] > 0 ? pushRuns(plan.trajectories[i], points[i])
                                            : std::vector<std::pair<std::size_t, std::size_t>>{};
            if (runs.size() != blocks.size() && points[i] > 0)
                log.add(PlanViolationKind::MalformedPlan, robot, std::nan(""),
                        "pushes " + std::to_string(runs.size()) +
                            " time(s) (runs of Push-phase points) but the plan "
                            "assigns it " +
                            std::to_string(blocks.size()) + " block(s)");
            for (std::size_t k = 0; k < std::min(runs.size(), blocks.size()); ++k)
            {
                if (blocks[k] < 0 || static_cast<std::size_t>(blocks[k]) >= scenario_.blockCount())
                    continue;  // reported with the assignment
                const Trajectory &trajectory = plan.trajectories[i];
                Carry carry;
                carry.robot = robot;
                carry.block = blocks[k];
                carry.firstPoint = runs[k].first;
                carry.endPoint = runs[k].second;
                carry.start = trajectory[carry.firstPoint].time;
                carry.end = trajectory[carry.endPoint].time;
                carries_[i].push_back(carry);
            }
        }
    }

    void BlockTracker::followBlocks(const Plan &plan, const PlanCheckerOptions &options, ViolationLog &log)
    {
        std::vector<std::pair<int, std::size_t>> order;
        for (std::size_t i = 0; i < carries_.size(); ++i)
            for (std::size_t k = 0; k < carries_[i].size(); ++k)
                order.emplace_back(static_cast<int>(i), k);
        std::stable_sort(order.begin(), order.end(),
                         [&](const auto &a, const auto &b)
                         { return carries_[a.first][a.second].start < carries_[b.first][b.second].start; });
        std::vector<Pose2> rest(scenario_.blockCount());
        std::vector<double> freeFrom(scenario_.blockCount(), -std::numeric_limits<double>::infinity());
        for (std::size_t b = 0; b < rest.size(); ++b)
            rest[b] = scenario_.blocks[b].start;
        for (const auto &[robot, k] : order)
        {
            Carry &carry = carries_[robot][k];
            if (carry.start < freeFrom[carry.block])
                log.add(PlanViolationKind::MalformedPlan, robot, carry.start,
                        blockLabel(scenario_, carry.block) + " is pushed while another robot still pushes it");
            const Trajectory &trajectory = plan.trajectories[robot];
            carry.offset = relativePose(trajectory[carry.firstPoint].pose, rest[carry.block]);
            checkOnBumper(carry, options, log);
            carry.restAfter = composePoses(trajectory[carry.endPoint].pose, carry.offset);
            rest[carry.block] = carry.restAfter;
            freeFrom[carry.block] = carry.end;
            pushesOf_[carry.block].emplace_back(robot, k);
        }
    }

    void BlockTracker::checkOnBumper(const Carry &carry, const PlanCheckerOptions &options, ViolationLog &log) const
    {
        const double size = scenario_.blocks[carry.block].size;
        const double gap = carry.offset.x - car_.bumperAhead - 0.5 * size;
        const double offCentre = std::fabs(carry.offset.y);
        const double turned = std::fabs(std::remainder(carry.offset.yaw, 0.5 * M_PI));
        if (gap >= -options.contactTolerance && gap <= options.maxPushGap &&
            offCentre <= options.pushCentringTolerance && turned <= options.pushSquareTolerance)
            return;
        log.add(PlanViolationKind::PushOffBumper, carry.robot, carry.start,
                blockLabel(scenario_, carry.block) +
                    formatText(" is not on the bumper when its push starts: gap %.4f m (allowed 0 to %.3f), %.4f m off "
                               "centre (allowed %.3f), turned %.4f rad from square (allowed %.3f)",
                               gap, options.maxPushGap, offCentre, options.pushCentringTolerance, turned,
                               options.pushSquareTolerance));
    }

    const Carry *BlockTracker::carryAt(int robot, std::size_t point) const
    {
        for (const Carry &carry : carries_[robot])
            if (point >= carry.firstPoint && point < carry.endPoint)
                return &carry;
        return nullptr;
    }

    std::array<int, 2> BlockTracker::touchableAt(int robot, std::size_t point) const
    {
        std::array<int, 2> blocks{{-1, -1}};
        for (const Carry &carry : carries_[robot])
        {
            if (carry.endPoint <= point)
                blocks[0] = carry.block;  // the latest one delivered
            else if (carry.firstPoint > point && blocks[1] < 0)
                blocks[1] = carry.block;  // the next one to push
        }
        return blocks;
    }

    Mover BlockTracker::blockMover(int block, double begin, double end, double contactTolerance) const
    {
        const Block &data = scenario_.blocks[block];
        Mover mover;
        mover.kind = Mover::Kind::Block;
        mover.index = block;
        mover.name = blockLabel(scenario_, block);
        mover.shapeSets.emplace_back().add(OrientedBox::square({}, data.size), "");
        mover.shapeSets.emplace_back().add(OrientedBox::square({}, std::max(data.size - 4.0 * contactTolerance, 0.0)),
                                           "");
        mover.touchShapes = 1;
        auto rest = [&](double from, double to, const Pose2 &pose, int shapes)
        {
            MotionStep step;
            step.start = from;
            step.end = to;
            step.from = step.to = pose;
            step.shapes = shapes;
            mover.steps.push_back(step);
        };
        Pose2 pose = data.start;
        double time = begin;
        for (const auto &[robot, k] : pushesOf_[block])
        {
            const Carry &carry = carries_[robot][k];
            if (carry.start > time)
                rest(time, carry.start, pose, 0);
            if (carry.end > std::max(time, carry.start))
                rest(std::max(time, carry.start), carry.end, pose, -1);
            pose = carry.restAfter;
            time = std::max(time, carry.end);
        }
        if (time < end || mover.steps.empty())
            rest(time, std::max(time, end), pose, 0);
        mover.computeStepBoxes();
        return mover;
    }

    void BlockTracker::checkGoals(double tolerance, double end, ViolationLog &log) const
    {
        for (std::size_t b = 0; b < scenario_.blockCount(); ++b)
        {
            const int block = static_cast<int>(b);
            Pose2 pose = scenario_.blocks[b].start;
            int robot = -1;
            if (!pushesOf_[b].empty())
            {
                const auto &[last, k] = pushesOf_[b].back();
                pose = carries_[last][k].restAfter;
                robot = last;
            }
            const Pose2 &goal = scenario_.blocks[b].goal;
            const double miss = distanceXY(pose, goal);
            if (miss > tolerance)
                log.add(PlanViolationKind::BlockGoalMissed, robot, end,
                        blockLabel(scenario_, block) + " ends at " + formatPose(pose.x, pose.y, pose.yaw) +
                            formatText(", %.4f m from its goal (%.3f, %.3f); allowed %.3f m", miss, goal.x, goal.y,
                                       tolerance));
        }
    }
}  // namespace ompl_pushr::plan_check
