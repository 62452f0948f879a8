#include "ompl_pushr/pipeline/ScenarioFeasibility.h"

#include <cstdio>

#include "ompl_pushr/pipeline/PushOrder.h"
#include "ompl_pushr/validity/Collision2D.h"

namespace ompl_pushr
{
    namespace
    {
        std::string describePose(const Pose2 &pose)
        {
            char text[64];
            std::snprintf(text, sizeof text, "(%.2f, %.2f, %.2f)", pose.x, pose.y, pose.yaw);
            return text;
        }

        /** What a footprint at a pose hits in the static world, or "". */
        std::string staticContact(const Footprint &footprint, const Pose2 &pose, const Environment &environment)
        {
            const CollisionResult result = collide(footprint, pose, environment);
            switch (result.contact)
            {
                case CollisionResult::Contact::None:
                    return "";
                case CollisionResult::Contact::Bounds:
                    return "leaves the arena";
                case CollisionResult::Contact::BoxObstacle:
                    return "hits box obstacle " + std::to_string(result.obstacleIndex + 1);
                case CollisionResult::Contact::CircleObstacle:
                    return "hits circle obstacle " + std::to_string(result.obstacleIndex + 1);
            }
            return "collides";
        }

        std::optional<std::string> findBlockedPlace(const Scenario &scenario)
        {
            const Environment environment = scenario.staticEnvironment();
            const CarGeometry &car = scenario.physics.car;
            for (const Block &block : scenario.blocks)
            {
                const Pose2 standoff = car.standoffPose(block.start, block.size);
                if (const std::string hit = staticContact(Footprint::planning(car), standoff, environment);
                    !hit.empty())
                    return block.name + ": no car can get behind it: at " + describePose(standoff) + " the car " + hit;
                const Footprint carrying = Footprint::carrying(block.size, car);
                const Pose2 contact = car.contactPose(block.goal, block.size);
                if (const std::string hit = staticContact(carrying, contact, environment); !hit.empty())
                    return block.name + ": no car can deliver it to its goal: at " + describePose(contact) +
                           " the car with the block " + hit;
            }
            return std::nullopt;
        }
    }  // namespace

    std::optional<std::string> findInfeasibility(const Scenario &scenario)
    {
        if (auto blocked = findBlockedPlace(scenario))
            return blocked;
        for (std::size_t i = 0; i < scenario.blockCount(); ++i)
            for (std::size_t j = i + 1; j < scenario.blockCount(); ++j)
            {
                const Block &a = scenario.blocks[i];
                const Block &b = scenario.blocks[j];
                if (overlaps(OrientedBox::square(a.goal, a.size), OrientedBox::square(b.goal, b.size)))
                    return a.name + " and " + b.name + ": their goals overlap";
            }
        if (auto cycle = PushOrder(scenario, 0.0).findCycle())
            return "no order of pushes works: " + *cycle;
        return std::nullopt;
    }
}  // namespace ompl_pushr
