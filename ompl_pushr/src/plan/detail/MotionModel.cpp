#include "detail/MotionModel.h"

#include <algorithm>
#include <cmath>

#include "detail/ViolationLog.h"

namespace ompl_pushr::plan_check
{
    namespace
    {
        /** Whether some angle target + 2 pi k lies in [low, high]. */
        bool containsAngle(double low, double high, double target)
        {
            const double k = std::ceil((low - target) / (2.0 * M_PI));
            return target + 2.0 * M_PI * k <= high;
        }

        /** Extent of a point turning by \e turn about (cx, cy), starting at (x, y): the circle's extremes where
            the swept angle passes an axis direction, its end points otherwise. */
        void sweepCircleArc(double cx, double cy, double x, double y, double turn, Aabb &box)
        {
            const double radius = std::hypot(x - cx, y - cy);
            const double startAngle = std::atan2(y - cy, x - cx);
            const double low = std::min(startAngle, startAngle + turn);
            const double high = std::max(startAngle, startAngle + turn);
            if (containsAngle(low, high, 0.0))
                box.add(cx + radius, cy);
            if (containsAngle(low, high, M_PI))
                box.add(cx - radius, cy);
            if (containsAngle(low, high, 0.5 * M_PI))
                box.add(cx, cy + radius);
            if (containsAngle(low, high, -0.5 * M_PI))
                box.add(cx, cy - radius);
        }

        void sweepArcPoint(const MotionStep &step, double localX, double localY, Aabb &box)
        {
            const Pose2 start = composePoses(step.from, {localX, localY, 0.0});
            const Pose2 end = composePoses(poseAlongArc(step.from, step.arc, 1.0), {localX, localY, 0.0});
            Aabb local;
            local.add(start.x, start.y);
            local.add(end.x, end.y);
            const double turn = step.arc.turn();
            if (std::fabs(step.arc.curvature) < 1e-6)
            {
                // So nearly straight that the turning centre is too far to compute: the chord grown by the
                // point's sagitta, at most R turn^2 / 8 with R <= 1 / |k| + |q|.
                local.grow(std::fabs(turn) *
                           (std::fabs(step.arc.length) + std::hypot(localX, localY) * std::fabs(turn)) / 8.0);
            }
            else
            {
                const double cx = step.from.x - std::sin(step.from.yaw) / step.arc.curvature;
                const double cy = step.from.y + std::cos(step.from.yaw) / step.arc.curvature;
                sweepCircleArc(cx, cy, start.x, start.y, turn, local);
            }
            box.add(local);
        }
    }  // namespace

    void Aabb::add(double x, double y)
    {
        minX = std::min(minX, x);
        minY = std::min(minY, y);
        maxX = std::max(maxX, x);
        maxY = std::max(maxY, y);
    }

    void Aabb::add(const Aabb &other)
    {
        if (other.empty())
            return;
        add(other.minX, other.minY);
        add(other.maxX, other.maxY);
    }

    void Aabb::grow(double margin)
    {
        if (empty())
            return;
        minX -= margin;
        minY -= margin;
        maxX += margin;
        maxY += margin;
    }

    void ShapeSet::add(const OrientedBox &box, std::string label)
    {
        boxes.push_back(box);
        labels.push_back(std::move(label));
        forEachCorner([&](double x, double y) { reach = std::max(reach, std::hypot(x, y)); });
    }

    Pose2 MotionStep::poseAt(double time) const
    {
        const double span = end - start;
        const double fraction = span > 0.0 ? std::clamp((time - start) / span, 0.0, 1.0) : 1.0;
        switch (motion)
        {
            case StepMotion::Still:
                return from;
            case StepMotion::Arc:
                return poseAlongArc(from, arc, fraction);
            case StepMotion::Blend:
                return blendPoses(from, to, fraction);
        }
        return from;
    }

    double MotionStep::pointSpeedBound(double reach) const
    {
        const double span = end - start;
        if (motion == StepMotion::Still || !(span > 0.0))
            return 0.0;
        if (motion == StepMotion::Arc)
            return std::fabs(arc.length) / span * (1.0 + std::fabs(arc.curvature) * reach);
        return (distanceXY(from, to) + reach * std::fabs(angleDifference(to.yaw, from.yaw))) / span;
    }

    void sweepPoint(const MotionStep &step, double localX, double localY, Aabb &box)
    {
        if (step.motion == StepMotion::Arc)
            return sweepArcPoint(step, localX, localY, box);
        const Pose2 start = composePoses(step.from, {localX, localY, 0.0});
        Aabb local;
        local.add(start.x, start.y);
        if (step.motion == StepMotion::Blend)
            local.grow(distanceXY(step.from, step.to) +
                       std::hypot(localX, localY) * std::fabs(angleDifference(step.to.yaw, step.from.yaw)));
        box.add(local);
    }

    Aabb sweptBox(const MotionStep &step, const ShapeSet &shapes)
    {
        Aabb box;
        shapes.forEachCorner([&](double x, double y) { sweepPoint(step, x, y, box); });
        return box;
    }

    std::size_t Mover::stepAt(double time) const
    {
        const auto after = std::upper_bound(steps.begin(), steps.end(), time,
                                            [](double t, const MotionStep &step) { return t < step.start; });
        return after == steps.begin() ? 0 : static_cast<std::size_t>(after - steps.begin()) - 1;
    }

    void Mover::computeStepBoxes()
    {
        stepBoxes.clear();
        stepBoxes.reserve(steps.size());
        for (const MotionStep &step : steps)
            stepBoxes.push_back(step.shapes >= 0 ? sweptBox(step, shapeSets[step.shapes]) : Aabb{});
    }

    Mover absentRobot(int robot, double begin, double end)
    {
        Mover mover;
        mover.index = robot;
        mover.name = "robot " + std::to_string(robot);
        MotionStep step;
        step.start = begin;
        step.end = end;
        step.shapes = -1;
        mover.steps.push_back(step);
        mover.computeStepBoxes();
        return mover;
    }

    std::vector<StaticObstacle> staticObstacles(const Environment &environment)
    {
        std::vector<StaticObstacle> obstacles;
        for (std::size_t i = 0; i < environment.boxObstacles.size(); ++i)
        {
            const OrientedBox &box = environment.boxObstacles[i];
            obstacles.push_back(
                {false,
                 box,
                 {},
                 "box obstacle " + std::to_string(i) + formatText(" at (%.3f, %.3f)", box.centerX, box.centerY)});
        }
        for (std::size_t i = 0; i < environment.circleObstacles.size(); ++i)
        {
            const Circle &circle = environment.circleObstacles[i];
            obstacles.push_back({true,
                                 {},
                                 circle,
                                 "circle obstacle " + std::to_string(i) +
                                     formatText(" at (%.3f, %.3f)", circle.centerX, circle.centerY)});
        }
        return obstacles;
    }

    WorkspaceBounds arenaOf(const Environment &environment)
    {
        WorkspaceBounds arena = environment.bounds;
        if (environment.boundsPolicy == BoundsPolicy::FootprintInside)
        {
            arena.minX -= environment.boundsMargin;
            arena.minY -= environment.boundsMargin;
            arena.maxX += environment.boundsMargin;
            arena.maxY += environment.boundsMargin;
        }
        return arena;
    }
}  // namespace ompl_pushr::plan_check
