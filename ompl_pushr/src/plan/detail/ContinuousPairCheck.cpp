#include "detail/ContinuousPairCheck.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <utility>

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/distance.h>
#include <fcl/narrowphase/distance_result.h>

namespace ompl_pushr::plan_check
{
    namespace
    {
        // Every box is extruded to the same slab around z = 0 (spheres are centred on it), so distances are
        // planar: the nearest points of two such shapes always share a height.
        constexpr double kSlabHeight = 1.0;

        fcl::Transform3d planarTransform(double x, double y, double yaw)
        {
            fcl::Transform3d transform = fcl::Transform3d::Identity();
            transform.translation() = fcl::Vector3d(x, y, 0.0);
            transform.linear() = fcl::AngleAxisd(yaw, fcl::Vector3d::UnitZ()).toRotationMatrix();
            return transform;
        }

        bool isRobot(const Mover *mover)
        {
            return mover != nullptr && mover->kind == Mover::Kind::Robot;
        }
    }  // namespace

    PairCheck::PairCheck(const Scene &scene, const PlanValidatorOptions &options, ViolationLog &log)
        : scene_(scene), options_(options), log_(log), closest_(std::numeric_limits<double>::infinity())
    {
        request_.enable_nearest_points = false;
        request_.enable_signed_distance = false;
        buildGeometry();
    }

    PairCheck::~PairCheck() = default;

    void PairCheck::buildGeometry()
    {
        std::map<std::pair<double, double>, const fcl::CollisionGeometryd *> boxes;
        auto boxGeometry = [&](const OrientedBox &box)
        {
            const auto found = boxes.find({box.halfLength, box.halfWidth});
            if (found != boxes.end())
                return found->second;
            geometries_.push_back(std::make_shared<fcl::Boxd>(2.0 * box.halfLength, 2.0 * box.halfWidth, kSlabHeight));
            return boxes[{box.halfLength, box.halfWidth}] = geometries_.back().get();
        };
        for (const Mover &mover : scene_.movers)
        {
            auto &sets = geometryOf_.emplace_back();
            for (const ShapeSet &shapes : mover.shapeSets)
            {
                if (shapes.boxes.size() > kMaxShapes)
                    throw std::logic_error("plan check: a mover with more than four boxes");
                auto &set = sets.emplace_back();
                for (const OrientedBox &box : shapes.boxes)
                    set.push_back(boxGeometry(box));
            }
        }
        for (const StaticObstacle &obstacle : scene_.obstacles)
        {
            if (obstacle.isCircle)
            {
                geometries_.push_back(std::make_shared<fcl::Sphered>(obstacle.circle.radius));
                obstacleGeometry_.push_back(geometries_.back().get());
            }
            else
                obstacleGeometry_.push_back(boxGeometry(obstacle.box));
        }
    }

    std::uint64_t PairCheck::key(std::size_t a, std::size_t b) const
    {
        return static_cast<std::uint64_t>(a) * (scene_.movers.size() + scene_.obstacles.size() + 1) + b;
    }

    PairCheck::Side PairCheck::moverSide(std::size_t mover, const MotionStep &step, const MotionStep *other) const
    {
        const Mover &self = scene_.movers[mover];
        Side side;
        side.mover = &self;
        side.step = &step;
        side.shapeSet = step.shapes;
        // The car that pushes this block (or has just delivered it) may touch it: the block shrinks.
        if (other != nullptr && step.shapes >= 0 && self.touchShapes >= 0 && other->mayTouch(static_cast<int>(mover)))
            side.shapeSet = self.touchShapes;
        if (side.shapeSet >= 0)
            side.speed = step.pointSpeedBound(self.shapeSets[side.shapeSet].reach);
        return side;
    }

    PairCheck::Side PairCheck::obstacleSide(std::size_t obstacle) const
    {
        Side side;
        side.obstacle = obstacle;
        return side;
    }

    PairCheck::Placement PairCheck::place(const Side &side, double time) const
    {
        Placement placement;
        if (side.mover == nullptr)
        {
            const StaticObstacle &obstacle = scene_.obstacles[side.obstacle];
            Placed &placed = placement.shapes[placement.count++];
            placed.geometry = obstacleGeometry_[side.obstacle];
            if (obstacle.isCircle)
            {
                placed.x = obstacle.circle.centerX;
                placed.y = obstacle.circle.centerY;
                placed.radius = obstacle.circle.radius;
                placed.transform = planarTransform(placed.x, placed.y, 0.0);
            }
            else
            {
                const OrientedBox &box = obstacle.box;
                placed.x = box.centerX;
                placed.y = box.centerY;
                placed.radius = std::hypot(box.halfLength, box.halfWidth);
                placed.transform = planarTransform(box.centerX, box.centerY, box.yaw);
            }
            return placement;
        }
        const std::size_t moverIndex = static_cast<std::size_t>(side.mover - scene_.movers.data());
        const ShapeSet &shapes = side.mover->shapeSets[side.shapeSet];
        const Pose2 frame = side.step->poseAt(time);
        for (std::size_t i = 0; i < shapes.boxes.size(); ++i)
        {
            const OrientedBox &box = shapes.boxes[i];
            const Pose2 centre = composePoses(frame, {box.centerX, box.centerY, box.yaw});
            Placed &placed = placement.shapes[placement.count++];
            placed.geometry = geometryOf_[moverIndex][side.shapeSet][i];
            placed.x = centre.x;
            placed.y = centre.y;
            placed.radius = std::hypot(box.halfLength, box.halfWidth);
            placed.transform = planarTransform(centre.x, centre.y, centre.yaw);
        }
        return placement;
    }

    PairCheck::Closest PairCheck::separation(const Placement &a, const Placement &b, double exactBelow) const
    {
        Closest closest{std::numeric_limits<double>::infinity(), 0, 0};
        for (std::size_t i = 0; i < a.count; ++i)
            for (std::size_t j = 0; j < b.count; ++j)
            {
                const Placed &p = a.shapes[i];
                const Placed &q = b.shapes[j];
                // The bounding discs' distance is a lower bound; only near ones need FCL's exact distance.
                double distance = std::hypot(p.x - q.x, p.y - q.y) - p.radius - q.radius;
                if (distance <= exactBelow)
                {
                    fcl::DistanceResultd result;
                    fcl::distance(p.geometry, p.transform, q.geometry, q.transform, request_, result);
                    distance = std::max(result.min_distance, 0.0);
                }
                if (distance < closest.distance)
                    closest = {distance, i, j};
            }
        return closest;
    }

    void PairCheck::checkMovers(std::size_t a, std::size_t b, double from, double to)
    {
        const Mover &first = scene_.movers[a];
        const Mover &second = scene_.movers[b];
        const std::uint64_t pair = key(a, b);
        bool inContact = inContact_.erase(pair) > 0;
        std::size_t i = first.stepAt(from);
        std::size_t j = second.stepAt(from);
        double time = from;
        for (;;)
        {
            const MotionStep &stepA = first.steps[i];
            const MotionStep &stepB = second.steps[j];
            const double until = std::min({stepA.end, stepB.end, to});
            const Side sideA = moverSide(a, stepA, &stepB);
            const Side sideB = moverSide(b, stepB, &stepA);
            inContact = sideA.shapeSet >= 0 && sideB.shapeSet >= 0 && advance(sideA, sideB, time, until, inContact);
            const bool nextA = stepA.end <= until && i + 1 < first.steps.size();
            const bool nextB = stepB.end <= until && j + 1 < second.steps.size();
            if (until >= to || !(nextA || nextB))
                break;
            i += nextA ? 1 : 0;
            j += nextB ? 1 : 0;
            time = until;
        }
        if (inContact)
            inContact_.insert(pair);
    }

    void PairCheck::checkObstacle(std::size_t mover, std::size_t obstacle, double from, double to)
    {
        const Mover &self = scene_.movers[mover];
        const std::uint64_t pair = key(mover, scene_.movers.size() + obstacle);
        bool inContact = inContact_.erase(pair) > 0;
        const Side sideB = obstacleSide(obstacle);
        double time = from;
        for (std::size_t i = self.stepAt(from); i < self.steps.size(); ++i)
        {
            const MotionStep &step = self.steps[i];
            const double until = std::min(step.end, to);
            const Side sideA = moverSide(mover, step, nullptr);
            inContact = sideA.shapeSet >= 0 && advance(sideA, sideB, time, until, inContact);
            if (until >= to)
                break;
            time = until;
        }
        if (inContact)
            inContact_.insert(pair);
    }

    bool PairCheck::advance(const Side &a, const Side &b, double time, double until, bool inContact)
    {
        const double contact = options_.contactTolerance;
        const bool robots = isRobot(a.mover) && isRobot(b.mover);
        const double speed = a.speed + b.speed;
        for (;;)
        {
            const double watched = robots ? std::min(closest_, options_.clearanceHorizon) : 0.0;
            const Closest closest = separation(place(a, time), place(b, time), std::max(contact, watched));
            double step;
            if (closest.distance <= contact)
            {
                if (!inContact)
                    report(a, b, time, closest);
                inContact = true;
                if (robots)
                    closest_ = std::min(closest_, closest.distance);
                if (!(speed > 0.0))
                    return true;  // nothing moves: the contact lasts the whole span
                step = options_.contactFollowStep;
            }
            else
            {
                inContact = false;
                if (robots && closest.distance <= watched)
                    closest_ = closest.distance;  // exact: below the threshold of separation()
                if (!(speed > 0.0))
                    return false;
                step = (closest.distance - 0.5 * contact) / speed;
                if (robots)
                    step = std::min(step, (closest.distance - std::min(closest_, options_.clearanceHorizon) +
                                           options_.clearanceResolution) /
                                              speed);
            }
            time += step;
            if (time >= until)
                return inContact;
        }
    }

    std::string PairCheck::describe(const Side &side, std::size_t box, double time) const
    {
        if (side.mover == nullptr)
            return scene_.obstacles[side.obstacle].name;
        const Pose2 frame = side.step->poseAt(time);
        const std::string &label = side.mover->shapeSets[side.shapeSet].labels[box];
        return (label.empty() ? side.mover->name + " (at rest)" : side.mover->name + "'s " + label) + " at " +
               formatPose(frame.x, frame.y, frame.yaw);
    }

    void PairCheck::report(const Side &a, const Side &b, double time, const Closest &closest)
    {
        const std::string what = describe(a, closest.boxA, time) + " overlaps " + describe(b, closest.boxB, time);
        const int robotA = isRobot(a.mover) ? a.mover->index : -1;
        if (b.mover == nullptr)
            log_.add(PlanViolationKind::ObstacleCollision, robotA, time, what);
        else if (isRobot(a.mover) && isRobot(b.mover))
            log_.add(PlanViolationKind::RobotOverlap, robotA, time, what, b.mover->index);
        else
            log_.add(PlanViolationKind::BlockCollision, robotA >= 0 ? robotA : (isRobot(b.mover) ? b.mover->index : -1),
                     time, what);
    }
}  // namespace ompl_pushr::plan_check
