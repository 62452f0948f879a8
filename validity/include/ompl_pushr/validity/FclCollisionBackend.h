#ifndef OMPL_PUSHR_VALIDITY_FCL_COLLISION_BACKEND_H
#define OMPL_PUSHR_VALIDITY_FCL_COLLISION_BACKEND_H

#include <memory>

#include "ompl_pushr/validity/CollisionBackend.h"

namespace ompl_pushr
{
    OMPL_CLASS_FORWARD(FclCollisionBackend);

    /** \brief The FCL 0.7 reference backend: the planar world extruded along z.

        The static geometry is built once and registered in a DynamicAABBTree broadphase manager: box
        obstacles as boxes, circle obstacles as spheres at z = 0 (a sphere meets the car prism exactly
        when its equatorial disc meets the rectangle, and FCL's sphere-box test is closed-form, where a
        cylinder would go through GJK with a 1e-6 tolerance), and, under BoundsPolicy::FootprintInside,
        the outside of the grown bounds as four thick wall boxes. The reference-point bounds policy is a
        plain point test. The car is a box prism kept per thread and only re-posed per query, so this
        layer allocates nothing per query and queries are thread-safe (FCL itself still fills a small
        contact vector on a box-box contact, and builds libccd shapes for each GJK distance).

        Prisms are flat for a tight broadphase (FCL bounds a rotated object by its circumsphere's cube);
        penetration depths in clearance() come from tall twins, so that leaving along z is never shorter
        than leaving in the plane. */
    class FclCollisionBackend : public CollisionBackend
    {
    public:
        /** \brief Builds and registers the static geometry of \e environment. */
        explicit FclCollisionBackend(Environment environment);

        ~FclCollisionBackend() override;

        bool collides(const Footprint &footprint, const Pose2 &pose) const override;

        double clearance(const Footprint &footprint, const Pose2 &pose) const override;

        CollisionBackendType getType() const override { return CollisionBackendType::Fcl; }

    private:
        struct Scene;
        std::unique_ptr<Scene> scene_;
    };
}  // namespace ompl_pushr

#endif
