#ifndef OMPL_PUSHR_PLAN_DETAIL_CONTINUOUS_PAIR_CHECK_H
#define OMPL_PUSHR_PLAN_DETAIL_CONTINUOUS_PAIR_CHECK_H

#include <array>
#include <cstdint>
#include <memory>
#include <unordered_set>
#include <vector>

#include <fcl/geometry/collision_geometry.h>
#include <fcl/common/types.h>
#include <fcl/narrowphase/distance_request.h>

#include "detail/MotionModel.h"
#include "detail/ViolationLog.h"
#include "ompl_pushr/plan/PlanValidator.h"

namespace ompl_pushr::plan_check
{
    /** Continuous collision between two movers, or a mover and a static obstacle, over a time span, by
        conservative advancement: at time t the exact FCL distance d of the two shape sets (or, while their
        bounding discs are apart, the distance of the discs, a lower bound) and a bound s on how fast any
        of their points move (MotionStep::pointSpeedBound) guarantee that they cannot touch before
        t + d / s. Queries are therefore placed so that no contact can hide between them: a contact
        (separation at most contactTolerance) is found at its first query, however short it is. While a
        pair is in contact it is followed every contactFollowStep seconds, so that one contact is reported
        once, and pairs of robots are also sampled finely enough to measure their least distance to within
        clearanceResolution. */
    class PairCheck
    {
    public:
        PairCheck(const Scene &scene, const PlanValidatorOptions &options, ViolationLog &log);
        ~PairCheck();

        /** Movers \e a and \e b over [from, to]. */
        void checkMovers(std::size_t a, std::size_t b, double from, double to);

        /** Mover \e mover against static obstacle \e obstacle over [from, to]. */
        void checkObstacle(std::size_t mover, std::size_t obstacle, double from, double to);

        /** The least distance of two robots measured so far (infinity if none came within the horizon). */
        double minRobotDistance() const { return closest_; }

    private:
        static constexpr std::size_t kMaxShapes = 4;

        struct Placed
        {
            const fcl::CollisionGeometryd *geometry{nullptr};
            fcl::Transform3d transform;
            double x{0.0}, y{0.0}, radius{0.0};  // bounding disc
        };

        struct Placement
        {
            std::array<Placed, kMaxShapes> shapes;
            std::size_t count{0};
        };

        /** One side of a pair during one sub-span: a mover's step (with the shape set it shows the other
            side), or a static obstacle. */
        struct Side
        {
            const Mover *mover{nullptr};
            const MotionStep *step{nullptr};
            int shapeSet{0};
            std::size_t obstacle{0};
            double speed{0.0};
        };

        struct Closest
        {
            double distance;
            std::size_t boxA, boxB;
        };

        void buildGeometry();
        Side moverSide(std::size_t mover, const MotionStep &step, const MotionStep *other) const;
        Side obstacleSide(std::size_t obstacle) const;
        Placement place(const Side &side, double time) const;
        Closest separation(const Placement &a, const Placement &b, double exactBelow) const;
        /** Advances over [time, until] with the sides fixed; returns whether the pair is in contact at the end. */
        bool advance(const Side &a, const Side &b, double time, double until, bool inContact);
        void report(const Side &a, const Side &b, double time, const Closest &closest);
        std::string describe(const Side &side, std::size_t box, double time) const;
        std::uint64_t key(std::size_t a, std::size_t b) const;

        const Scene &scene_;
        const PlanValidatorOptions &options_;
        ViolationLog &log_;
        fcl::DistanceRequestd request_;
        std::vector<std::shared_ptr<fcl::CollisionGeometryd>> geometries_;
        /** geometryOf_[mover][shape set][box] and obstacleGeometry_[obstacle]. */
        std::vector<std::vector<std::vector<const fcl::CollisionGeometryd *>>> geometryOf_;
        std::vector<const fcl::CollisionGeometryd *> obstacleGeometry_;
        /** Pairs in contact at the end of the span last checked, so that the next span continues it. */
        std::unordered_set<std::uint64_t> inContact_;
        double closest_;
    };
}  // namespace ompl_pushr::plan_check

#endif
