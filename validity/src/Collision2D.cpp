#include "ompl_pushr/validity/Collision2D.h"

namespace ompl_pushr
{
    namespace
    {
        /** Circumradius of an obstacle box without trigonometry, so far obstacles cost no sin/cos. */
        double circumradius(const OrientedBox &box)
        {
            return std::sqrt(box.halfLength * box.halfLength + box.halfWidth * box.halfWidth);
        }

        bool circumcirclesDisjoint(const BoxFrame &car, const OrientedBox &box)
        {
            const double dx = box.centerX - car.centerX;
            const double dy = box.centerY - car.centerY;
            const double reach = car.boundingRadius + circumradius(box);
            return dx * dx + dy * dy > reach * reach;
        }
    }  // namespace

    CollisionResult collide(const Footprint &footprint, const Pose2 &pose, const Environment &environment,
                            const CollisionRequest &request)
    {
        CollisionResult result;
        const BoxFrame car = makeBoxFrame(footprint, pose);
        auto recordContact = [&](CollisionResult::Contact contact, std::size_t index)
        {
            if (!result.collision)
            {
                result.collision = true;
                result.contact = contact;
                result.obstacleIndex = index;
            }
        };

        if (!request.computeClearance)
        {
            // The clearance stays +inf: not computed.
            if (!satisfiesBoundsPolicy(car, pose, environment))
            {
                recordContact(CollisionResult::Contact::Bounds, 0);
                return result;
            }
            for (std::size_t i = 0; i < environment.boxObstacles.size(); ++i)
            {
                const OrientedBox &box = environment.boxObstacles[i];
                if (!circumcirclesDisjoint(car, box) && overlaps(car, makeBoxFrame(box)))
                {
                    recordContact(CollisionResult::Contact::BoxObstacle, i);
                    return result;
                }
            }
            for (std::size_t i = 0; i < environment.circleObstacles.size(); ++i)
                if (overlaps(car, environment.circleObstacles[i]))
                {
                    recordContact(CollisionResult::Contact::CircleObstacle, i);
                    return result;
                }
            return result;
        }

        // The collision flag comes from the same tests as above, so it never depends on the request; the
        // clearance is <= 0 exactly when it is set (up to the rounding of a square root at touching).
        result.clearance = boundsPolicyClearance(car, pose, environment);
        if (!satisfiesBoundsPolicy(car, pose, environment))
            recordContact(CollisionResult::Contact::Bounds, 0);
        for (std::size_t i = 0; i < environment.boxObstacles.size(); ++i)
        {
            const OrientedBox &box = environment.boxObstacles[i];
            // A box whose circumcircle is farther than the best clearance so far cannot improve it.
            const double dx = box.centerX - car.centerX;
            const double dy = box.centerY - car.centerY;
            const double lowerBound = std::sqrt(dx * dx + dy * dy) - car.boundingRadius - circumradius(box);
            if (lowerBound > result.clearance)
                continue;
            const BoxFrame frame = makeBoxFrame(box);
            result.clearance = std::min(result.clearance, signedDistance(car, frame));
            if (overlaps(car, frame))
                recordContact(CollisionResult::Contact::BoxObstacle, i);
        }
        for (std::size_t i = 0; i < environment.circleObstacles.size(); ++i)
        {
            const Circle &circle = environment.circleObstacles[i];
            result.clearance = std::min(result.clearance, signedDistance(car, circle));
            if (overlaps(car, circle))
                recordContact(CollisionResult::Contact::CircleObstacle, i);
        }
        return result;
    }

    bool footprintCollides(const Footprint &footprint, const Pose2 &pose, const Environment &environment)
    {
        const BoxFrame car = makeBoxFrame(footprint, pose);
        if (!satisfiesBoundsPolicy(car, pose, environment))
            return true;
        for (const OrientedBox &box : environment.boxObstacles)
            if (!circumcirclesDisjoint(car, box) && overlaps(car, makeBoxFrame(box)))
                return true;
        for (const Circle &circle : environment.circleObstacles)
            if (overlaps(car, circle))
                return true;
        return false;
    }

    double footprintClearance(const Footprint &footprint, const Pose2 &pose, const Environment &environment)
    {
        CollisionRequest request;
        request.computeClearance = true;
        return collide(footprint, pose, environment, request).clearance;
    }

    bool footprintsOverlap(const Footprint &a, const Pose2 &poseA, const Footprint &b, const Pose2 &poseB)
    {
        const BoxFrame boxA = makeBoxFrame(a, poseA);
        const BoxFrame boxB = makeBoxFrame(b, poseB);
        return !boundingCirclesDisjoint(boxA, boxB) && overlaps(boxA, boxB);
    }

    double footprintDistance(const Footprint &a, const Pose2 &poseA, const Footprint &b, const Pose2 &poseB)
    {
        return signedDistance(makeBoxFrame(a, poseA), makeBoxFrame(b, poseB));
    }
}  // namespace ompl_pushr
