#include "ompl_pushr/validity/FclCollisionBackend.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>
#include <fcl/narrowphase/distance.h>

#include "ompl_pushr/validity/Collision2D.h"

namespace ompl_pushr
{
    namespace
    {
        /* Heights of the extrusion. Everything is centred on z = 0, so overlap and positive distance are
           planar whatever the heights. FCL bounds a rotated object by the cube around its circumsphere, so
           the broadphase needs flat prisms (kFlatHalfHeight) to stay tight in the plane. A 3-D penetration
           depth, though, may escape along z after the sum of the half heights; for the depth in collision
           each flat object has a tall twin (kTallHalfHeight, walls kWallThickness deep) so that the planar
           escape is always the shortest. The depth comes from FCL's closed-form box-box and sphere-box
           contacts: its libccd EPA signed distance aborts on such flat or tall boxes (degenerate faces). */
        constexpr double kFlatHalfHeight = 0.01;
        constexpr double kTallHalfHeight = 100.0;
        constexpr double kWallThickness = 100.0;

        fcl::Transform3d planarTransform(double x, double y, double cosYaw, double sinYaw)
        {
            fcl::Transform3d transform = fcl::Transform3d::Identity();
            fcl::Matrix3d rotation;
            rotation << cosYaw, -sinYaw, 0.0, sinYaw, cosYaw, 0.0, 0.0, 0.0, 1.0;
            transform.linear() = rotation;
            transform.translation() = fcl::Vector3d(x, y, 0.0);
            return transform;
        }

        /** One car prism, re-posed per query. CollisionObject's constructor and computeLocalAABB() write
            into the geometry, so the prisms are per thread rather than shared. */
        struct CarPrism
        {
            std::shared_ptr<fcl::Boxd> box{std::make_shared<fcl::Boxd>(1.0, 1.0, 1.0)};
            fcl::CollisionObjectd object{box};

            void resize(double length, double width, double height)
            {
                box->side = fcl::Vector3d(length, width, height);
                box->computeLocalAABB();
            }
        };

        /** The car prisms of one thread: flat for collision and distance, tall for penetration depth. */
        struct CarQuery
        {
            CarPrism flat;
            CarPrism tall;
            /** Reused so that recording a contact does not allocate after the first one. */
            fcl::CollisionResultd collisionResult;
            double length{-1.0};
            double width{-1.0};

            /** Poses the flat prism (and the tall one if \e withTall) at the footprint's placement. */
            void place(const Footprint &footprint, const Pose2 &pose, bool withTall)
            {
                const double carLength = footprint.front + footprint.back;
                const double carWidth = 2.0 * footprint.halfWidth;
                if (carLength != length || carWidth != width)
                {
                    length = carLength;
                    width = carWidth;
                    flat.resize(carLength, carWidth, 2.0 * kFlatHalfHeight);
                    // A disc's escape along z (half height + radius) must beat its planar one (at most the
                    // radius + the smaller half side).
                    tall.resize(carLength, carWidth, 2.0 * (1.0 + 0.5 * carLength + 0.5 * carWidth));
                }
                const double cosYaw = std::cos(pose.yaw);
                const double sinYaw = std::sin(pose.yaw);
                const double centerOffset = 0.5 * (footprint.front - footprint.back);
                const fcl::Transform3d transform =
                    planarTransform(pose.x + centerOffset * cosYaw, pose.y + centerOffset * sinYaw, cosYaw, sinYaw);
                flat.object.setTransform(transform);
                flat.object.computeAABB();
                if (withTall)
                {
                    tall.object.setTransform(transform);
                    tall.object.computeAABB();
                }
            }
        };

        CarQuery &carQuery()
        {
            thread_local CarQuery query;
            return query;
        }

        struct CollisionQuery
        {
            const fcl::CollisionRequestd *request;
            fcl::CollisionResultd *result;
            bool done;
        };

        bool stopAtFirstContact(fcl::CollisionObjectd *o1, fcl::CollisionObjectd *o2, void *data)
        {
            auto *query = static_cast<CollisionQuery *>(data);
            if (query->done)
                return true;
            fcl::collide(o1, o2, *query->request, *query->result);
            query->done = query->result->isCollision();
            return query->done;
        }

        struct DistanceQuery
        {
            const fcl::DistanceRequestd *request;
            double minDistance;
        };

        struct PenetrationQuery
        {
            const fcl::CollisionRequestd *request;
            fcl::CollisionResultd *result;
            /** The tall car, whose flat twin is the broadphase query object. */
            const fcl::CollisionObjectd *tallCar;
            const fcl::CollisionObjectd *flatCar;
            double deepest;
        };

        bool nearestDistance(fcl::CollisionObjectd *o1, fcl::CollisionObjectd *o2, void *data, double &distance)
        {
            auto *query = static_cast<DistanceQuery *>(data);
            fcl::DistanceResultd result;
            fcl::distance(o1, o2, *query->request, result);
            // Unsigned FCL distance reports -1 for overlapping shapes.
            query->minDistance = std::min(query->minDistance, std::max(result.min_distance, 0.0));
            distance = query->minDistance;
            // The tree only visits AABBs closer than `distance`, never closer than 0, so once in contact
            // the deepest penetration needs the sweep below.
            return distance <= 0.0;
        }

        /** Visits every static object whose flat AABB meets the car's and measures the contact of its tall
            twin with the tall car. */
        bool deepestPenetration(fcl::CollisionObjectd *o1, fcl::CollisionObjectd *o2, void *data)
        {
            auto *query = static_cast<PenetrationQuery *>(data);
            const fcl::CollisionObjectd *flatStatic = o1 == query->flatCar ? o2 : o1;
            const auto *tallStatic = static_cast<const fcl::CollisionObjectd *>(flatStatic->getUserData());
            query->result->clear();
            fcl::collide(query->tallCar, tallStatic, *query->request, *query->result);
            for (std::size_t i = 0; i < query->result->numContacts(); ++i)
                query->deepest = std::max(query->deepest, query->result->getContact(i).penetration_depth);
            return false;
        }
    }  // namespace

    struct FclCollisionBackend::Scene
    {
        /** Registered in the manager; each one's user data points to its tall twin. */
        std::vector<std::unique_ptr<fcl::CollisionObjectd>> flatObjects;
        std::vector<std::unique_ptr<fcl::CollisionObjectd>> tallObjects;
        fcl::DynamicAABBTreeCollisionManagerd manager;
        fcl::CollisionRequestd collisionRequest;
        fcl::DistanceRequestd distanceRequest;
        fcl::CollisionRequestd contactRequest;

        void add(std::shared_ptr<fcl::CollisionGeometryd> flat, std::shared_ptr<fcl::CollisionGeometryd> tall,
                 const fcl::Transform3d &transform)
        {
            flatObjects.push_back(std::make_unique<fcl::CollisionObjectd>(std::move(flat), transform));
            tallObjects.push_back(std::make_unique<fcl::CollisionObjectd>(std::move(tall), transform));
            flatObjects.back()->setUserData(tallObjects.back().get());
        }

        void addBox(double centerX, double centerY, double cosYaw, double sinYaw, double length, double width)
        {
            add(std::make_shared<fcl::Boxd>(length, width, 2.0 * kFlatHalfHeight),
                std::make_shared<fcl::Boxd>(length, width, 2.0 * kTallHalfHeight),
                planarTransform(centerX, centerY, cosYaw, sinYaw));
        }
    };

    FclCollisionBackend::FclCollisionBackend(Environment environment)
        : CollisionBackend(std::move(environment)), scene_(std::make_unique<Scene>())
    {
        Scene &scene = *scene_;
        for (const OrientedBox &box : environment_.boxObstacles)
            scene.addBox(box.centerX, box.centerY, std::cos(box.yaw), std::sin(box.yaw), 2.0 * box.halfLength,
                         2.0 * box.halfWidth);
        for (const Circle &circle : environment_.circleObstacles)
        {
            // One sphere serves both: its flat AABB is tight, and its z escape already beats the planar one.
            auto sphere = std::make_shared<fcl::Sphered>(circle.radius);
            scene.add(sphere, sphere, planarTransform(circle.centerX, circle.centerY, 1.0, 0.0));
        }

        if (environment_.boundsPolicy == BoundsPolicy::FootprintInside)
        {
            // The outside of the grown bounds as four walls, each reaching kWallThickness past the corners
            // so that a footprint sticking out leaves every wall along its normal, as the 2-D clearance
            // (the largest violation of a bound line) has it.
            const WorkspaceBounds &bounds = environment_.bounds;
            const double margin = environment_.boundsMargin;
            const double minX = bounds.minX - margin;
            const double maxX = bounds.maxX + margin;
            const double minY = bounds.minY - margin;
            const double maxY = bounds.maxY + margin;
            const double sideLength = maxY - minY + 2.0 * kWallThickness;
            const double capLength = maxX - minX + 2.0 * kWallThickness;
            const double midX = 0.5 * (minX + maxX);
            const double midY = 0.5 * (minY + maxY);
            const double halfThickness = 0.5 * kWallThickness;
            scene.addBox(minX - halfThickness, midY, 1.0, 0.0, kWallThickness, sideLength);
            scene.addBox(maxX + halfThickness, midY, 1.0, 0.0, kWallThickness, sideLength);
            scene.addBox(midX, minY - halfThickness, 1.0, 0.0, capLength, kWallThickness);
            scene.addBox(midX, maxY + halfThickness, 1.0, 0.0, capLength, kWallThickness);
        }

        for (const auto &object : scene.flatObjects)
            scene.manager.registerObject(object.get());
        scene.manager.setup();

        scene.collisionRequest.num_max_contacts = 1;
        scene.collisionRequest.enable_contact = false;
        scene.distanceRequest.enable_signed_distance = false;
        scene.distanceRequest.enable_nearest_points = false;
        // Box-box contacts come as a manifold of up to 8 points; the deepest one is the depth.
        scene.contactRequest.num_max_contacts = 8;
        scene.contactRequest.enable_contact = true;
    }

    FclCollisionBackend::~FclCollisionBackend() = default;

    bool FclCollisionBackend::collides(const Footprint &footprint, const Pose2 &pose) const
    {
        if (environment_.boundsPolicy == BoundsPolicy::ReferencePointOnly &&
            !environment_.bounds.contains(pose.x, pose.y))
            return true;
        CarQuery &car = carQuery();
        car.place(footprint, pose, false);
        car.collisionResult.clear();
        CollisionQuery query{&scene_->collisionRequest, &car.collisionResult, false};
        scene_->manager.collide(&car.flat.object, &query, stopAtFirstContact);
        return query.done;
    }

    double FclCollisionBackend::clearance(const Footprint &footprint, const Pose2 &pose) const
    {
        const double pointClearance = environment_.boundsPolicy == BoundsPolicy::ReferencePointOnly
                                          ? pointBoundsClearance(pose.x, pose.y, environment_.bounds)
                                          : std::numeric_limits<double>::infinity();
        if (scene_->flatObjects.empty())
            return pointClearance;
        CarQuery &car = carQuery();
        car.place(footprint, pose, true);
        DistanceQuery query{&scene_->distanceRequest, std::numeric_limits<double>::infinity()};
        scene_->manager.distance(&car.flat.object, &query, nearestDistance);
        if (query.minDistance > 0.0)
            return std::min(pointClearance, query.minDistance);
        PenetrationQuery penetration{&scene_->contactRequest, &car.collisionResult, &car.tall.object, &car.flat.object,
                                     0.0};
        scene_->manager.collide(&car.flat.object, &penetration, deepestPenetration);
        return std::min(pointClearance, -penetration.deepest);
    }
}  // namespace ompl_pushr
