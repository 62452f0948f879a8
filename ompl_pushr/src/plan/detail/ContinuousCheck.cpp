#include "detail/ContinuousCheck.h"

#include <algorithm>
#include <cmath>

#include "detail/Broadphase.h"
#include "detail/ContinuousPairCheck.h"

namespace ompl_pushr::plan_check
{
    namespace
    {
        // At most this many broadphase windows and contact-following samples per span, whatever the times.
        constexpr double kMaxWindows = 1e6;

        /** How far \e box reaches outside \e arena, metres (negative: inside). */
        double excess(const Aabb &box, const WorkspaceBounds &arena)
        {
            return std::max(
                {arena.minX - box.minX, box.maxX - arena.maxX, arena.minY - box.minY, box.maxY - arena.maxY});
        }

        /** Where a mover's shapes (or its frame's origin) are during \e step: their swept box. */
        Aabb sweptExtent(const Scene &scene, const Mover &mover, std::size_t step)
        {
            if (!scene.referencePointOnly)
                return mover.stepBoxes[step];
            Aabb box;
            sweepPoint(mover.steps[step], 0.0, 0.0, box);
            return box;
        }

        /** The least slack of the mover's corners (or origin) to the arena's sides at \e time. */
        double slackAt(const Scene &scene, const Mover &mover, const MotionStep &step, double time)
        {
            const Pose2 frame = step.poseAt(time);
            double slack = std::numeric_limits<double>::infinity();
            auto visit = [&](double x, double y)
            {
                const Pose2 corner = composePoses(frame, {x, y, 0.0});
                slack = std::min({slack, corner.x - scene.arena.minX, scene.arena.maxX - corner.x,
                                  corner.y - scene.arena.minY, scene.arena.maxY - corner.y});
            };
            if (scene.referencePointOnly)
                visit(0.0, 0.0);
            else
                mover.shapeSets[step.shapes].forEachCorner(visit);
            return slack;
        }

        /** When a step that leaves the arena first does: conservative advancement on the slack. */
        double exitTime(const Scene &scene, const Mover &mover, const MotionStep &step, double tolerance)
        {
            const double reach = scene.referencePointOnly ? 0.0 : mover.shapeSets[step.shapes].reach;
            const double speed = step.pointSpeedBound(reach);
            double time = step.start;
            for (int iteration = 0; iteration < 200; ++iteration)
            {
                const double slack = slackAt(scene, mover, step, time);
                if (slack <= tolerance || !(speed > 0.0))
                    return time;
                time += slack / speed;
                if (time > step.end)
                    break;
            }
            return step.start;
        }

        void checkArena(const Scene &scene, const Mover &mover, double tolerance, ViolationLog &log)
        {
            bool outsideBefore = false;
            for (std::size_t k = 0; k < mover.steps.size(); ++k)
            {
                const MotionStep &step = mover.steps[k];
                if (step.shapes < 0)
                {
                    outsideBefore = false;
                    continue;
                }
                const double outBy = excess(sweptExtent(scene, mover, k), scene.arena);
                const bool outside = outBy > tolerance;
                if (outside && !outsideBefore)
                {
                    const double time = exitTime(scene, mover, step, tolerance);
                    const Pose2 pose = step.poseAt(time);
                    const WorkspaceBounds &arena = scene.arena;
                    log.add(PlanViolationKind::OutOfBounds, mover.kind == Mover::Kind::Robot ? mover.index : -1, time,
                            mover.name + (scene.referencePointOnly ? "'s reference point" : "") + " at " +
                                formatPose(pose.x, pose.y, pose.yaw) +
                                formatText(" leaves the arena [%.3f, %.3f] x [%.3f, %.3f] (by up to %.4f m)",
                                           arena.minX, arena.maxX, arena.minY, arena.maxY, outBy));
                }
                outsideBefore = outside;
            }
        }

        void checkPairs(const Scene &scene, const PlanValidatorOptions &options, PairCheck &pairs)
        {
            const double span = scene.end - scene.begin;
            const double window = std::max(options.broadphaseWindow, span / kMaxWindows);
            const auto windows = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(span / window)));
            WindowBroadphase broadphase(scene, options.clearanceHorizon + 2.0 * options.contactTolerance);
            for (std::size_t k = 0; k < windows; ++k)
            {
                const double from = scene.begin + static_cast<double>(k) * window;
                const double to = k + 1 == windows ? scene.end : scene.begin + static_cast<double>(k + 1) * window;
                broadphase.visit(
                    from, to, [&](std::size_t a, std::size_t b) { pairs.checkMovers(a, b, from, to); },
                    [&](std::size_t mover, std::size_t obstacle) { pairs.checkObstacle(mover, obstacle, from, to); });
            }
        }
    }  // namespace

    std::string optionsProblem(const PlanValidatorOptions &options)
    {
        auto positive = [](double value) { return std::isfinite(value) && value > 0.0; };
        if (!(std::isfinite(options.tolerance) && options.tolerance >= 0.0))
            return "tolerance must be finite and not negative";
        if (!positive(options.contactTolerance))
            return "contactTolerance must be positive";
        if (!positive(options.broadphaseWindow) || !positive(options.contactFollowStep))
            return "broadphaseWindow and contactFollowStep must be positive";
        if (!positive(options.clearanceResolution) || !(options.clearanceHorizon >= 0.0) ||
            !std::isfinite(options.clearanceHorizon))
            return "clearanceResolution must be positive and clearanceHorizon finite and not negative";
        return "";
    }

    double checkScene(const Scene &scene, const PlanValidatorOptions &options, ViolationLog &log)
    {
        for (const Mover &mover : scene.movers)
            checkArena(scene, mover, options.tolerance, log);
        PlanValidatorOptions bounded = options;
        bounded.contactFollowStep = std::max(options.contactFollowStep, (scene.end - scene.begin) / kMaxWindows);
        PairCheck pairs(scene, bounded, log);
        checkPairs(scene, bounded, pairs);
        return pairs.minRobotDistance();
    }
}  // namespace ompl_pushr::plan_check
