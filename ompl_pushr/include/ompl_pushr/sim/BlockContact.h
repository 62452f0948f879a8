#ifndef OMPL_PUSHR_SIM_BLOCK_CONTACT_H
#define OMPL_PUSHR_SIM_BLOCK_CONTACT_H

#include "ompl_pushr/state_spaces/Pose2.h"
#include "ompl_pushr/validity/Collision2D.h"

/* Quasistatic mechanics of a car pushing a block on the floor (Lynch & Mason, "Stable Pushing", IJRR 1996;
   Goyal, Ruina & Papadopoulos 1991 for the limit surface; docs/stable-pushing.md).

   The car is a kinematic pusher (its motion is given); the block has no inertia: at every instant the
   contact forces balance the floor friction, whose wrench lies on the block's limit surface. With the
   ellipsoidal limit surface the block's twist about its centre of friction is proportional to
   (f_x, f_y, m / c^2) for the contact wrench (f, m), c = m_max / f_max. The contact is the car-block
   manifold (a line contact along a face, or a single corner), with Coulomb friction mu at each end point.
   Every contact mode (separate, stick, slide either way, one end lifting off) is tried and the one whose
   velocities and forces are consistent is the block's motion. When the car's motion is inside the stable
   set the mode is "stick" and the block rides rigidly on the bumper; outside it, the block slides along
   the bumper or pivots about a corner, and eventually falls off.

   Free functions over plain values, no allocation. */

namespace ompl_pushr
{
    /** \brief The planar velocity of a rigid body: the velocity (vx, vy) of its point (x, y) and its yaw rate,
        all in the world frame. */
    struct RigidMotion
    {
        double x{0.0};
        double y{0.0};
        double vx{0.0};
        double vy{0.0};
        double omega{0.0};

        /** \brief Velocity of the body's point (px, py). */
        void velocityAt(double px, double py, double &outX, double &outY) const
        {
            outX = vx - omega * (py - y);
            outY = vy + omega * (px - x);
        }
    };

    /** \brief The motion of a car's body driving at signed \e speed with \e curvature (1/m) from \e pose (rear
        axle). */
    RigidMotion carMotion(const Pose2 &pose, double speed, double curvature);

    /** \brief Where a car touches a block: up to two points on one face, with the normal from the car into the
        block. A point counts while its gap is within the finder's tolerance, so contacts about to close in
        the next instant are seen (their gap is kept, and the solver lets the car close it first). */
    struct BlockContactManifold
    {
        unsigned count{0};
        double normalX{1.0};
        double normalY{0.0};
        double pointX[2]{0.0, 0.0};
        double pointY[2]{0.0, 0.0};
        /** \brief Separation at each point, metres (negative = penetration). */
        double gap[2]{0.0, 0.0};
    };

    /** \brief The contact between a car's body and a block (both boxes), the points lying on the reference face
        (the face of least penetration, the car's on ties) and clipped to it. Empty when they are more than
        \e tolerance apart. */
    BlockContactManifold findBlockContact(const BoxFrame &car, const BoxFrame &block, double tolerance);

    /** \brief The contact modes solveQuasistaticPush() distinguishes. */
    enum class PushMode
    {
        Free,       ///< no contact, or the car moves away: the block stays
        Stick,      ///< the block moves rigidly with the car
        Slide,      ///< the block stays on the face but slides along it
        Pivot,      ///< one end point only: the block turns about (and may slide at) a corner
        Unresolved  ///< no mode was consistent (numerically degenerate); the least inconsistent was used
    };

    /** \brief "free", "stick", "slide", "pivot" or "unresolved". */
    const char *toString(PushMode mode);

    /** \brief The block's motion under a pushing car. */
    struct QuasistaticPush
    {
        /** \brief The block's velocity at its centre, and its yaw rate (world frame). */
        RigidMotion block;
        PushMode mode{PushMode::Free};
    };

    /** \brief Block motion over the next \e duration seconds when \e pusher moves as given and touches the block
        (centre \e blockX, \e blockY) at \e contact. \e friction is the car-block Coulomb coefficient,
        \e limitSurfaceRadius the block's c = m_max / f_max (metres). Gaps are closed within \e duration: the
        car must reach the block before it pushes it, and a penetration is undone. */
    QuasistaticPush solveQuasistaticPush(const BlockContactManifold &contact, double blockX, double blockY,
                                         const RigidMotion &pusher, double friction, double limitSurfaceRadius,
                                         double duration);

    /** \brief The pose of a body with reference point at \e pose after moving with the constant \e motion (given
        at that point) for \e duration seconds, exactly along the arc. */
    Pose2 integrateRigidMotion(const Pose2 &pose, const RigidMotion &motion, double duration);
}  // namespace ompl_pushr

#endif
