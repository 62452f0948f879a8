#include "ompl_pushr/io/ScenarioJson.h"

namespace ompl_pushr
{
    namespace
    {
        const char *formatCode(ScenarioFormat format)
        {
            switch (format)
            {
                case ScenarioFormat::PerCarWaypoints:
                    return "A";
                case ScenarioFormat::CarsAndTasks:
                    return "B";
                default:
                    return "unspecified";
            }
        }
    }  // namespace

    nlohmann::json toJson(const Pose2 &pose)
    {
        return {{"x", pose.x}, {"y", pose.y}, {"yaw", pose.yaw}};
    }

    nlohmann::json toJson(const WorkspaceBounds &bounds)
    {
        return {{"min_x", bounds.minX}, {"min_y", bounds.minY}, {"max_x", bounds.maxX}, {"max_y", bounds.maxY}};
    }

    nlohmann::json toJson(const PushingPhysics &physics, double blockSize)
    {
        const ContactModel &contact = physics.contact;
        return {{"bumper_friction", contact.bumperFriction},
                {"floor_friction", contact.floorFriction},
                {"support", toString(contact.pressure)},
                {"block_size", blockSize},
                {"stable_push_steering_rad", physics.stableSteeringLimit(blockSize)}};
    }

    nlohmann::json toJson(const Scenario &scenario)
    {
        nlohmann::json robots = nlohmann::json::array();
        for (const auto &robot : scenario.robots)
            robots.push_back({{"name", robot.name}, {"start", toJson(robot.start)}});
        nlohmann::json blocks = nlohmann::json::array();
        for (const auto &block : scenario.blocks)
            blocks.push_back({{"name", block.name},
                              {"start", toJson(block.start)},
                              {"goal", toJson(block.goal)},
                              {"size", block.size}});
        nlohmann::json obstacles = nlohmann::json::array();
        for (const auto &box : scenario.boxObstacles)
            obstacles.push_back({{"type", "box"},
                                 {"x", box.centerX},
                                 {"y", box.centerY},
                                 {"yaw", box.yaw},
                                 {"length", 2.0 * box.halfLength},
                                 {"width", 2.0 * box.halfWidth}});
        for (const auto &circle : scenario.circleObstacles)
            obstacles.push_back(
                {{"type", "circle"}, {"x", circle.centerX}, {"y", circle.centerY}, {"radius", circle.radius}});

        nlohmann::json json;
        json["name"] = scenario.name;
        json["source"] = scenario.sourcePath;
        json["format"] = formatCode(scenario.format);
        json["bounds"] = toJson(scenario.bounds);
        json["arena_margin"] = scenario.arenaMargin;
        json["physics"] = toJson(scenario.physics, scenario.blocks.empty() ? 0.1 : scenario.blocks.front().size);
        json["scale"] = scenario.scale;
        json["randomness"] = {
            {"dx", scenario.randomness.dx}, {"dy", scenario.randomness.dy}, {"dyaw", scenario.randomness.dyaw}};
        json["robots"] = robots;
        json["blocks"] = blocks;
        json["obstacles"] = obstacles;
        json["given_assignment"] = scenario.givenAssignment ? nlohmann::json(*scenario.givenAssignment) : nullptr;
        return json;
    }

    nlohmann::json toJson(const InputError &error)
    {
        return {{"message", error.what()},
                {"file", error.file()},
                {"key", error.key()},
                {"problem", error.problem()},
                {"value", error.value()}};
    }
}  // namespace ompl_pushr
