#ifndef OMPL_PUSHR_VALIDITY_COLLISION_BACKEND_H
#define OMPL_PUSHR_VALIDITY_COLLISION_BACKEND_H

#include <memory>
#include <string>

#include <ompl/util/ClassForward.h>

#include "ompl_pushr/state_spaces/Pose2.h"
#include "ompl_pushr/validity/Environment.h"
#include "ompl_pushr/validity/Footprint.h"

namespace ompl_pushr
{
    /** \brief The collision backends behind FootprintValidityChecker. */
    enum class CollisionBackendType
    {
        /** \brief Exact 2-D separating-axis geometry (Collision2D.h): the fast default. */
        Sat2D,
        /** \brief FCL 0.7 over the environment extruded to 3-D: the general reference. */
        Fcl
    };

    /** \brief "sat2d" or "fcl". */
    std::string toString(CollisionBackendType type);

    /** \brief Parses "sat2d"/"sat" or "fcl" (case-insensitive); throws std::invalid_argument otherwise. */
    CollisionBackendType parseCollisionBackendType(const std::string &name);

    OMPL_CLASS_FORWARD(CollisionBackend);

    /** \brief Collision checking of car footprints against one static Environment (bounds policy and
        obstacles), built once and queried many times.

        One interface, several backends (as in tesseract): the exact 2-D SatCollisionBackend and the
        FclCollisionBackend reference answer the same queries and are tested for agreement. Queries are
        const and thread-safe (OMPL requires validity checkers to be), and allocate nothing. Touching an
        obstacle is a collision; a footprint corner exactly on a grown bound line is inside. */
    class CollisionBackend
    {
    public:
        /** \brief A backend over \e environment; throws std::invalid_argument on non-finite or negative
            geometry, or inverted bounds. */
        explicit CollisionBackend(Environment environment);

        virtual ~CollisionBackend() = default;

        CollisionBackend(const CollisionBackend &) = delete;
        CollisionBackend &operator=(const CollisionBackend &) = delete;

        /** \brief Whether \e footprint placed at \e pose (rear axle) violates the bounds policy or touches an
            obstacle. */
        virtual bool collides(const Footprint &footprint, const Pose2 &pose) const = 0;

        /** \brief Signed clearance of \e footprint at \e pose: the least distance to an obstacle or to the
            outside of the bounds under the bounds policy, negative by the penetration depth when in
            collision; +inf when there is nothing to hit. */
        virtual double clearance(const Footprint &footprint, const Pose2 &pose) const = 0;

        /** \brief Which backend this is. */
        virtual CollisionBackendType getType() const = 0;

        /** \brief The environment the backend was built over. */
        const Environment &getEnvironment() const { return environment_; }

    protected:
        /** \brief The static world, as given. */
        const Environment environment_;
    };

    /** \brief Builds a backend of the given type over \e environment, tuned for footprints whose circumradius
        about their centre is at most \e footprintRadiusHint metres (any footprint is answered exactly; the
        2-D backend bins obstacles for this reach). */
    CollisionBackendPtr makeCollisionBackend(CollisionBackendType type, const Environment &environment,
                                             double footprintRadiusHint = 0.5);
}  // namespace ompl_pushr

#endif
