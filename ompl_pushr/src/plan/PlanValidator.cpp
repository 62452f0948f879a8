#include "ompl_pushr/plan/PlanValidator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>

#include "ompl_pushr/state_spaces/CarKinematics.h"

namespace ompl_pushr
{
    const char *toString(PlanViolationKind kind)
    {
        switch (kind)
        {
            case PlanViolationKind::MalformedPlan:
                return "malformed plan";
            case PlanViolationKind::WrongStart:
                return "wrong start";
            case PlanViolationKind::TimeOrder:
                return "time order";
            case PlanViolationKind::NotACarMotion:
                return "not a car motion";
            case PlanViolationKind::TooTightTurn:
                return "too tight turn";
            case PlanViolationKind::ForbiddenReverse:
                return "forbidden reverse";
            case PlanViolationKind::TooFast:
                return "too fast";
            case PlanViolationKind::MovingWait:
                return "moving wait";
            case PlanViolationKind::ObstacleCollision:
                return "obstacle collision";
            case PlanViolationKind::OutOfBounds:
                return "out of bounds";
            case PlanViolationKind::RobotOverlap:
                return "robot overlap";
            case PlanViolationKind::GoalMissed:
                return "goal missed";
        }
        return "unknown";
    }

    namespace
    {
        // Every shape is extruded to the same slab, so only the planar parts decide contact.
        constexpr double kSlabHeight = 1.0;

        template <typename... Values>
        std::string format(const char *pattern, Values... values)
        {
            char buffer[256];
            std::snprintf(buffer, sizeof(buffer), pattern, values...);
            return buffer;
        }

        std::string robotAt(std::size_t robot, double time)
        {
            return "robot " + std::to_string(robot) + format(", t = %.3f s: ", time);
        }

        bool isFinite(const TrajectoryPoint &point)
        {
            return std::isfinite(point.time) && std::isfinite(point.pose.x) && std::isfinite(point.pose.y) &&
                   std::isfinite(point.pose.yaw);
        }

        fcl::Transform3d planarTransform(double x, double y, double yaw)
        {
            fcl::Transform3d transform = fcl::Transform3d::Identity();
            transform.translation() = fcl::Vector3d(x, y, 0.0);
            transform.linear() = fcl::AngleAxisd(yaw, fcl::Vector3d::UnitZ()).toRotationMatrix();
            return transform;
        }

        /** The pose a fraction \e u along a step; steps that are no car motion are blended linearly,
            so that their sweep is still checked for collisions. */
        Pose2 poseAlongStep(const Pose2 &from, const Pose2 &to, const std::optional<ArcMotion> &arc, double u)
        {
            return arc ? poseAlongArc(from, *arc, u) : blendPoses(from, to, u);
        }

        /** One robot's plan prepared for queries: per step the rebuilt motion. */
        struct RobotTimeline
        {
            const Trajectory *points{nullptr};
            std::vector<std::optional<ArcMotion>> steps;  // steps[i] joins points[i] and points[i + 1]

            bool empty() const { return points == nullptr || points->empty(); }

            /** The pose at \e time; before the first point the first pose, after the last the last. */
            Pose2 poseAt(double time, std::size_t &cursor) const
            {
                const Trajectory &trajectory = *points;
                while (cursor + 1 < trajectory.size() && trajectory[cursor + 1].time <= time)
                    ++cursor;
                if (cursor + 1 >= trajectory.size() || time <= trajectory[cursor].time)
                    return trajectory[cursor].pose;
                const TrajectoryPoint &a = trajectory[cursor];
                const TrajectoryPoint &b = trajectory[cursor + 1];
                if (a.direction == Direction::Stopped)
                    return a.pose;
                return poseAlongStep(a.pose, b.pose, steps[cursor], (time - a.time) / (b.time - a.time));
            }
        };

        struct StaticObstacle
        {
            std::string description;
        };

        class PlanChecker
        {
        public:
            PlanChecker(const MultiRobotProblem &problem, const std::vector<Trajectory> &trajectories,
                        const PlanValidatorOptions &options)
                : problem_(problem), trajectories_(trajectories), options_(options)
            {
            }

            PlanValidationReport run()
            {
                if (!checkShape())
                    return finish();
                buildGeometry();
                timelines_.resize(trajectories_.size());
                for (std::size_t robot = 0; robot < trajectories_.size(); ++robot)
                    checkRobot(robot);
                checkRobotPairs();
                return finish();
            }

        private:
            void add(PlanViolationKind kind, const std::string &message)
            {
                ++report_.violationCount;
                ++report_.countByKind[static_cast<std::size_t>(kind)];
                if (report_.violations.size() < options_.maxReportedViolations)
                    report_.violations.push_back(message);
            }

            PlanValidationReport finish()
            {
                report_.valid = report_.violationCount == 0;
                return report_;
            }

            bool checkShape()
            {
                const std::size_t robots = problem_.robots.size();
                bool usable = true;
                if (problem_.starts.size() != robots || problem_.goals.size() != robots)
                {
                    add(PlanViolationKind::MalformedPlan, "problem: " + std::to_string(robots) + " robots but " +
                                                              std::to_string(problem_.starts.size()) + " starts and " +
                                                              std::to_string(problem_.goals.size()) + " goals");
                    usable = false;
                }
                if (trajectories_.size() != robots)
                {
                    add(PlanViolationKind::MalformedPlan, std::to_string(trajectories_.size()) + " trajectories for " +
                                                              std::to_string(robots) + " robots");
                    usable = false;
                }
                if (!(options_.timeResolution > 0.0) || !std::isfinite(options_.timeResolution))
                {
                    add(PlanViolationKind::MalformedPlan, "validator: time resolution must be positive");
                    usable = false;
                }
                return usable;
            }

            void buildGeometry()
            {
                const Environment &environment = problem_.environment;
                obstacles_.reserve(environment.obstacleCount());
                descriptions_.reserve(environment.obstacleCount());
                for (std::size_t i = 0; i < environment.boxObstacles.size(); ++i)
                {
                    const OrientedBox &box = environment.boxObstacles[i];
                    auto shape = std::make_shared<fcl::Boxd>(2.0 * box.halfLength, 2.0 * box.halfWidth, kSlabHeight);
                    obstacles_.push_back(std::make_unique<fcl::CollisionObjectd>(
                        shape, planarTransform(box.centerX, box.centerY, box.yaw)));
                    descriptions_.push_back(
                        {"box obstacle " + std::to_string(i) + format(" at (%.3f, %.3f)", box.centerX, box.centerY)});
                }
                for (std::size_t i = 0; i < environment.circleObstacles.size(); ++i)
                {
                    const Circle &circle = environment.circleObstacles[i];
                    auto shape = std::make_shared<fcl::Cylinderd>(circle.radius, kSlabHeight);
                    obstacles_.push_back(std::make_unique<fcl::CollisionObjectd>(
                        shape, planarTransform(circle.centerX, circle.centerY, 0.0)));
                    descriptions_.push_back({"circle obstacle " + std::to_string(i) +
                                             format(" at (%.3f, %.3f)", circle.centerX, circle.centerY)});
                }
                for (std::size_t i = 0; i < obstacles_.size(); ++i)
                {
                    obstacles_[i]->setUserData(&descriptions_[i]);
                    obstacleManager_.registerObject(obstacles_[i].get());
                }
                obstacleManager_.setup();

                for (const RobotModel &robot : problem_.robots)
                {
                    const Footprint &footprint = robot.footprint;
                    footprintShapes_.push_back(std::make_shared<fcl::Boxd>(footprint.front + footprint.back,
                                                                           2.0 * footprint.halfWidth, kSlabHeight));
                    boundingRadii_.push_back(
                        std::hypot(std::max(footprint.front, footprint.back), footprint.halfWidth));
                }
            }

            /** The FCL transform of a robot's footprint box, whose centre sits (front - back) / 2
                ahead of the rear axle. */
            fcl::Transform3d footprintTransform(std::size_t robot, const Pose2 &pose) const
            {
                const Footprint &footprint = problem_.robots[robot].footprint;
                const double ahead = 0.5 * (footprint.front - footprint.back);
                return planarTransform(pose.x + ahead * std::cos(pose.yaw), pose.y + ahead * std::sin(pose.yaw),
                                       pose.yaw);
            }

            bool insideWorkspace(std::size_t robot, const Pose2 &pose) const
            {
                const Environment &environment = problem_.environment;
                const WorkspaceBounds &bounds = environment.bounds;
                const double slack = options_.tolerance;
                auto inside = [&](double x, double y, double margin)
                {
                    return x >= bounds.minX - margin - slack && x <= bounds.maxX + margin + slack &&
                           y >= bounds.minY - margin - slack && y <= bounds.maxY + margin + slack;
                };
                if (environment.boundsPolicy == BoundsPolicy::ReferencePointOnly)
                    return inside(pose.x, pose.y, 0.0);
                const Footprint &footprint = problem_.robots[robot].footprint;
                const double c = std::cos(pose.yaw);
                const double s = std::sin(pose.yaw);
                for (const double along : {footprint.front, -footprint.back})
                    for (const double across : {footprint.halfWidth, -footprint.halfWidth})
                        if (!inside(pose.x + along * c - across * s, pose.y + along * s + across * c,
                                    environment.boundsMargin))
                            return false;
                return true;
            }

            /** The obstacle the footprint overlaps at \e pose, or nullptr. */
            const StaticObstacle *obstacleHit(std::size_t robot, const Pose2 &pose)
            {
                if (obstacles_.empty())
                    return nullptr;
                fcl::CollisionObjectd body(footprintShapes_[robot], footprintTransform(robot, pose));
                struct Query
                {
                    const StaticObstacle *hit{nullptr};
                } query;
                auto callback = [](fcl::CollisionObjectd *a, fcl::CollisionObjectd *b, void *data)
                {
                    auto *query = static_cast<Query *>(data);
                    fcl::CollisionRequestd request;
                    fcl::CollisionResultd result;
                    if (fcl::collide(a, b, request, result) > 0)
                    {
                        const void *tag = a->getUserData() != nullptr ? a->getUserData() : b->getUserData();
                        query->hit = static_cast<const StaticObstacle *>(tag);
                    }
                    return query->hit != nullptr;
                };
                obstacleManager_.collide(&body, &query, callback);
                return query.hit;
            }

            /** Static checks of one instant; \e outsideBefore and \e hitBefore carry the previous
                instant's verdicts, so that one contact episode is reported once. */
            void checkStatic(std::size_t robot, const Pose2 &pose, double time, const std::string &where,
                             bool &outsideBefore, bool &hitBefore)
            {
                const bool outside = !insideWorkspace(robot, pose);
                if (outside && !outsideBefore)
                    add(PlanViolationKind::OutOfBounds,
                        robotAt(robot, time) +
                            (problem_.environment.boundsPolicy == BoundsPolicy::ReferencePointOnly ? "reference point"
                                                                                                   : "footprint") +
                            format(" leaves the workspace at (%.3f, %.3f, %.3f)", pose.x, pose.y, pose.yaw) + where);
                outsideBefore = outside;
                const StaticObstacle *hit = obstacleHit(robot, pose);
                if (hit != nullptr && !hitBefore)
                    add(PlanViolationKind::ObstacleCollision,
                        robotAt(robot, time) + "footprint" +
                            format(" at (%.3f, %.3f, %.3f)", pose.x, pose.y, pose.yaw) + " overlaps " +
                            hit->description + where);
                hitBefore = hit != nullptr;
            }

            void checkRobot(std::size_t robot)
            {
                const Trajectory &trajectory = trajectories_[robot];
                const RobotModel &model = problem_.robots[robot];
                const double tolerance = options_.tolerance;
                RobotTimeline &timeline = timelines_[robot];
                if (trajectory.empty())
                {
                    add(PlanViolationKind::MalformedPlan, "robot " + std::to_string(robot) + ": empty trajectory");
                    return;
                }
                for (std::size_t i = 0; i < trajectory.size(); ++i)
                    if (!isFinite(trajectory[i]))
                    {
                        add(PlanViolationKind::MalformedPlan,
                            "robot " + std::to_string(robot) + ": point " + std::to_string(i) + " is not finite");
                        return;
                    }

                const TrajectoryPoint &first = trajectory.front();
                const Pose2 &start = problem_.starts[robot];
                if (std::abs(first.time) > tolerance)
                    add(PlanViolationKind::WrongStart,
                        robotAt(robot, first.time) + "trajectory does not start at t = 0");
                if (distanceXY(first.pose, start) > tolerance ||
                    std::abs(angleDifference(first.pose.yaw, start.yaw)) > tolerance)
                    add(PlanViolationKind::WrongStart,
                        robotAt(robot, first.time) +
                            format("first pose (%.3f, %.3f, %.3f)", first.pose.x, first.pose.y, first.pose.yaw) +
                            format(" is not the start (%.3f, %.3f, %.3f)", start.x, start.y, start.yaw));

                const double minRadius = model.minTurningRadius();
                bool outside = false;
                bool hit = false;
                timeline.points = &trajectory;
                timeline.steps.assign(trajectory.size() > 0 ? trajectory.size() - 1 : 0, std::nullopt);
                checkStatic(robot, first.pose, first.time, "", outside, hit);
                for (std::size_t i = 0; i + 1 < trajectory.size(); ++i)
                {
                    const TrajectoryPoint &a = trajectory[i];
                    const TrajectoryPoint &b = trajectory[i + 1];
                    const double duration = b.time - a.time;
                    const std::string step = format(" (step %zu)", i);
                    if (!(duration > 0.0))
                    {
                        add(PlanViolationKind::TimeOrder,
                            robotAt(robot, b.time) + "time does not increase after point " + std::to_string(i));
                        continue;
                    }
                    const double moved = distanceXY(a.pose, b.pose);
                    const double turned = std::abs(angleDifference(b.pose.yaw, a.pose.yaw));
                    if (a.direction == Direction::Stopped)
                    {
                        if (moved > tolerance || turned > tolerance)
                            add(PlanViolationKind::MovingWait,
                                robotAt(robot, a.time) +
                                    format("moves %.4f m and turns %.4f rad during a wait", moved, turned) + step);
                        // The robot may not stand still and move at once, but the footprints along
                        // the blend are still checked below.
                        if (moved > tolerance || turned > tolerance)
                            checkSweep(robot, i, a, b, std::nullopt, outside, hit);
                        checkStatic(robot, b.pose, b.time, "", outside, hit);
                        continue;
                    }
                    const bool forward = a.direction == Direction::Forward;
                    if (!forward && !model.allowReverse)
                        add(PlanViolationKind::ForbiddenReverse,
                            robotAt(robot, a.time) + "drives in reverse but may not" + step);
                    const std::optional<ArcMotion> arc = reconstructArc(a.pose, b.pose, forward, tolerance);
                    timeline.steps[i] = arc;
                    if (!arc)
                        add(PlanViolationKind::NotACarMotion,
                            robotAt(robot, a.time) +
                                format("(%.3f, %.3f, %.3f) -> (%.3f, %.3f, %.3f) is no single straight or arc driven ",
                                       a.pose.x, a.pose.y, a.pose.yaw, b.pose.x, b.pose.y, b.pose.yaw) +
                                (forward ? "forward" : "in reverse") + step);
                    else
                    {
                        if (arc->radius() < minRadius * (1.0 - 1e-9) - tolerance)
                            add(PlanViolationKind::TooTightTurn,
                                robotAt(robot, a.time) +
                                    format("arc radius %.4f m is below the minimum turning radius %.4f m",
                                           arc->radius(), minRadius) +
                                    step);
                        const double reach = problem_.speed * duration;
                        if (std::abs(arc->length) > reach * (1.0 + 1e-9) + tolerance)
                            add(PlanViolationKind::TooFast, robotAt(robot, a.time) +
                                                                format("covers %.4f m in %.4f s but may cover %.4f m",
                                                                       std::abs(arc->length), duration, reach) +
                                                                step);
                    }
                    checkSweep(robot, i, a, b, arc, outside, hit);
                    checkStatic(robot, b.pose, b.time, "", outside, hit);
                }

                if (options_.requireGoals)
                {
                    const TrajectoryPoint &last = trajectory.back();
                    const Pose2 &goal = problem_.goals[robot];
                    const double miss = distanceXY(last.pose, goal);
                    const double yawMiss = std::abs(angleDifference(last.pose.yaw, goal.yaw));
                    if (miss > problem_.goalPositionTolerance + tolerance ||
                        yawMiss > problem_.goalYawTolerance + tolerance)
                        add(PlanViolationKind::GoalMissed,
                            robotAt(robot, last.time) +
                                format("ends at (%.3f, %.3f, %.3f), ", last.pose.x, last.pose.y, last.pose.yaw) +
                                format("%.4f m and %.4f rad from its goal", miss, yawMiss));
                }
            }

            /** Static checks strictly between two points, every timeResolution seconds. */
            void checkSweep(std::size_t robot, std::size_t step, const TrajectoryPoint &a, const TrajectoryPoint &b,
                            const std::optional<ArcMotion> &arc, bool &outside, bool &hit)
            {
                const std::string where = format(" (mid-step %zu)", step);
                const double duration = b.time - a.time;
                const auto samples = static_cast<std::size_t>(std::ceil(duration / options_.timeResolution - 1e-9));
                for (std::size_t k = 1; k < samples; ++k)
                {
                    const double u = static_cast<double>(k) / static_cast<double>(samples);
                    checkStatic(robot, poseAlongStep(a.pose, b.pose, arc, u), a.time + u * duration, where, outside,
                                hit);
                }
            }

            void checkRobotPairs()
            {
                const std::size_t robots = timelines_.size();
                std::vector<double> instants;
                double end = 0.0;
                for (const RobotTimeline &timeline : timelines_)
                {
                    if (timeline.empty())
                        continue;
                    for (const TrajectoryPoint &point : *timeline.points)
                        instants.push_back(point.time);
                    end = std::max(end, timeline.points->back().time);
                }
                const auto gridCount = static_cast<std::size_t>(std::floor(end / options_.timeResolution));
                for (std::size_t k = 0; k <= gridCount; ++k)
                    instants.push_back(static_cast<double>(k) * options_.timeResolution);
                std::sort(instants.begin(), instants.end());
                instants.erase(
                    std::unique(instants.begin(), instants.end(), [](double a, double b) { return b - a <= 1e-9; }),
                    instants.end());

                std::vector<std::size_t> cursors(robots, 0);
                std::vector<Pose2> poses(robots);
                std::vector<char> inContact(robots * robots, 0);
                std::vector<std::pair<std::size_t, std::size_t>> contacts;  // pairs overlapping at the last instant
                std::vector<std::size_t> byX;
                for (std::size_t i = 0; i < robots; ++i)
                    if (!timelines_[i].empty())
                        byX.push_back(i);
                if (byX.size() < 2)
                    return;
                const double overlapReach = 2.0 * *std::max_element(boundingRadii_.begin(), boundingRadii_.end());
                const fcl::CollisionRequestd request;
                for (const double time : instants)
                {
                    for (const std::size_t i : byX)
                        poses[i] = timelines_[i].poseAt(time, cursors[i]);
                    // A sweep along x: a pair further apart in x than both the overlap reach and the closest
                    // distance so far can neither overlap nor lower minRobotDistance, so the result is the
                    // all-pairs one at O(n log n + close pairs) instead of O(n^2) per instant.
                    std::sort(byX.begin(), byX.end(),
                              [&](std::size_t a, std::size_t b)
                              { return poses[a].x < poses[b].x || (poses[a].x == poses[b].x && a < b); });
                    std::vector<std::pair<std::size_t, std::size_t>> overlapping;
                    for (std::size_t a = 0; a < byX.size(); ++a)
                        for (std::size_t b = a + 1; b < byX.size(); ++b)
                        {
                            if (poses[byX[b]].x - poses[byX[a]].x > std::max(overlapReach, report_.minRobotDistance))
                                break;
                            const std::size_t i = std::min(byX[a], byX[b]);
                            const std::size_t j = std::max(byX[a], byX[b]);
                            const double distance = distanceXY(poses[i], poses[j]);
                            report_.minRobotDistance = std::min(report_.minRobotDistance, distance);
                            if (distance > boundingRadii_[i] + boundingRadii_[j])
                                continue;
                            fcl::CollisionResultd result;
                            if (fcl::collide(footprintShapes_[i].get(), footprintTransform(i, poses[i]),
                                             footprintShapes_[j].get(), footprintTransform(j, poses[j]), request,
                                             result) > 0)
                                overlapping.emplace_back(i, j);
                        }
                    // Report the overlaps that start now, in robot order.
                    std::sort(overlapping.begin(), overlapping.end());
                    for (const auto &[i, j] : overlapping)
                        if (inContact[i * robots + j] == 0)
                            add(PlanViolationKind::RobotOverlap,
                                "robots " + std::to_string(i) + " and " + std::to_string(j) +
                                    format(", t = %.3f s: footprints overlap at (%.3f, %.3f) and ", time, poses[i].x,
                                           poses[i].y) +
                                    format("(%.3f, %.3f), %.3f m apart", poses[j].x, poses[j].y,
                                           distanceXY(poses[i], poses[j])));
                    for (const auto &[i, j] : contacts)
                        inContact[i * robots + j] = 0;
                    for (const auto &[i, j] : overlapping)
                        inContact[i * robots + j] = 1;
                    contacts = std::move(overlapping);
                }
            }

            const MultiRobotProblem &problem_;
            const std::vector<Trajectory> &trajectories_;
            const PlanValidatorOptions &options_;
            PlanValidationReport report_;

            std::vector<std::unique_ptr<fcl::CollisionObjectd>> obstacles_;
            std::vector<StaticObstacle> descriptions_;
            fcl::DynamicAABBTreeCollisionManagerd obstacleManager_;
            std::vector<std::shared_ptr<fcl::Boxd>> footprintShapes_;
            std::vector<double> boundingRadii_;
            std::vector<RobotTimeline> timelines_;
        };
    }  // namespace

    PlanValidationReport validatePlan(const MultiRobotProblem &problem, const std::vector<Trajectory> &trajectories,
                                      const PlanValidatorOptions &options)
    {
        return PlanChecker(problem, trajectories, options).run();
    }
}  // namespace ompl_pushr
