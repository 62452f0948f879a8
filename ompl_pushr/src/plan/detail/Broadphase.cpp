#include "detail/Broadphase.h"

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision_object.h>

namespace ompl_pushr::plan_check
{
    namespace
    {
        /** What a broadphase object stands for. */
        struct Tag
        {
            bool isObstacle;
            std::size_t index;
        };

        struct VisitData
        {
            const WindowBroadphase::PairVisitor *onMovers;
            const WindowBroadphase::PairVisitor *onObstacle;
        };

        bool visitPair(fcl::CollisionObjectd *first, fcl::CollisionObjectd *second, void *data)
        {
            const auto *a = static_cast<const Tag *>(first->getUserData());
            const auto *b = static_cast<const Tag *>(second->getUserData());
            const auto *visitors = static_cast<const VisitData *>(data);
            if (a->isObstacle && b->isObstacle)
                return false;
            if (a->isObstacle || b->isObstacle)
                (*visitors->onObstacle)(a->isObstacle ? b->index : a->index, a->isObstacle ? a->index : b->index);
            else
                (*visitors->onMovers)(std::min(a->index, b->index), std::max(a->index, b->index));
            return false;  // visit every pair
        }

        fcl::Transform3d placedAt(double x, double y, double yaw)
        {
            fcl::Transform3d transform = fcl::Transform3d::Identity();
            transform.translation() = fcl::Vector3d(x, y, 0.0);
            transform.linear() = fcl::AngleAxisd(yaw, fcl::Vector3d::UnitZ()).toRotationMatrix();
            return transform;
        }
    }  // namespace

    struct WindowBroadphase::Objects
    {
        std::vector<Tag> moverTags;
        std::vector<Tag> obstacleTags;
        /** One axis-aligned box per mover, resized and moved to its window box. */
        std::vector<std::shared_ptr<fcl::Boxd>> moverBoxes;
        std::vector<std::unique_ptr<fcl::CollisionObjectd>> movers;
        std::vector<std::unique_ptr<fcl::CollisionObjectd>> obstacles;
        fcl::DynamicAABBTreeCollisionManagerd moverTree;
        fcl::DynamicAABBTreeCollisionManagerd obstacleTree;
    };

    WindowBroadphase::WindowBroadphase(const Scene &scene, double margin)
        : scene_(scene), margin_(margin), cursors_(scene.movers.size(), 0), objects_(std::make_unique<Objects>())
    {
        Objects &objects = *objects_;
        const std::size_t movers = scene.movers.size();
        objects.moverTags.reserve(movers);
        for (std::size_t i = 0; i < movers; ++i)
        {
            objects.moverTags.push_back({false, i});
            objects.moverBoxes.push_back(std::make_shared<fcl::Boxd>(1.0, 1.0, 1.0));
            objects.movers.push_back(std::make_unique<fcl::CollisionObjectd>(objects.moverBoxes.back()));
            objects.movers.back()->setUserData(&objects.moverTags.back());
        }
        objects.obstacleTags.reserve(scene.obstacles.size());
        for (std::size_t i = 0; i < scene.obstacles.size(); ++i)
        {
            const StaticObstacle &obstacle = scene.obstacles[i];
            std::shared_ptr<fcl::CollisionGeometryd> shape;
            fcl::Transform3d transform;
            if (obstacle.isCircle)
            {
                shape = std::make_shared<fcl::Sphered>(obstacle.circle.radius);
                transform = placedAt(obstacle.circle.centerX, obstacle.circle.centerY, 0.0);
            }
            else
            {
                shape = std::make_shared<fcl::Boxd>(2.0 * obstacle.box.halfLength, 2.0 * obstacle.box.halfWidth, 1.0);
                transform = placedAt(obstacle.box.centerX, obstacle.box.centerY, obstacle.box.yaw);
            }
            objects.obstacleTags.push_back({true, i});
            objects.obstacles.push_back(std::make_unique<fcl::CollisionObjectd>(shape, transform));
            objects.obstacles.back()->computeAABB();
            objects.obstacles.back()->setUserData(&objects.obstacleTags.back());
            objects.obstacleTree.registerObject(objects.obstacles.back().get());
        }
        objects.obstacleTree.setup();
    }

    WindowBroadphase::~WindowBroadphase() = default;

    Aabb WindowBroadphase::windowBox(std::size_t mover, double from, double to)
    {
        const Mover &self = scene_.movers[mover];
        std::size_t &cursor = cursors_[mover];
        while (cursor + 1 < self.steps.size() && self.steps[cursor].end < from)
            ++cursor;
        Aabb box;
        for (std::size_t k = cursor; k < self.steps.size() && self.steps[k].start <= to; ++k)
            box.add(self.stepBoxes[k]);
        return box;
    }

    void WindowBroadphase::visit(double from, double to, const PairVisitor &onMovers, const PairVisitor &onObstacle)
    {
        Objects &objects = *objects_;
        std::vector<fcl::CollisionObjectd *> active;
        for (std::size_t i = 0; i < scene_.movers.size(); ++i)
        {
            Aabb box = windowBox(i, from, to);
            if (box.empty())
                continue;  // absent for the whole window (a block being carried)
            box.grow(0.5 * margin_);
            objects.moverBoxes[i]->side = fcl::Vector3d(box.maxX - box.minX, box.maxY - box.minY, 1.0);
            objects.moverBoxes[i]->computeLocalAABB();
            objects.movers[i]->setTranslation(
                fcl::Vector3d(0.5 * (box.minX + box.maxX), 0.5 * (box.minY + box.maxY), 0.0));
            objects.movers[i]->computeAABB();
            active.push_back(objects.movers[i].get());
        }
        VisitData data{&onMovers, &onObstacle};
        objects.moverTree.clear();
        objects.moverTree.registerObjects(active);
        objects.moverTree.setup();
        objects.moverTree.collide(&data, visitPair);
        if (!objects.obstacles.empty())
            objects.moverTree.collide(&objects.obstacleTree, &data, visitPair);
    }
}  // namespace ompl_pushr::plan_check
