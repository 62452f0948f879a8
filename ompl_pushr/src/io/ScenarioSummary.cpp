#include "ompl_pushr/io/ScenarioSummary.h"

#include <cstdio>
#include <sstream>

namespace ompl_pushr
{
    namespace
    {
        std::string number(double value)
        {
            char text[32];
            std::snprintf(text, sizeof text, "%g", value);
            return text;
        }

        std::string pose(const Pose2 &pose)
        {
            char text[64];
            std::snprintf(text, sizeof text, "(%6.3f, %6.3f, %6.3f)", pose.x, pose.y, pose.yaw);
            return text;
        }

        std::string padded(const std::string &text, std::size_t width)
        {
            return text.size() >= width ? text + " " : text + std::string(width - text.size(), ' ');
        }
    }  // namespace

    std::string formatScenarioSummary(const Scenario &scenario, const std::vector<std::string> &warnings)
    {
        constexpr std::size_t kLabel = 12;
        std::size_t nameWidth = 6;
        for (const auto &robot : scenario.robots)
            nameWidth = std::max(nameWidth, robot.name.size() + 2);
        for (const auto &block : scenario.blocks)
            nameWidth = std::max(nameWidth, block.name.size() + 2);

        std::ostringstream out;
        const auto &bounds = scenario.bounds;
        out << padded("scenario", kLabel) << scenario.name;
        if (!scenario.sourcePath.empty())
            out << "  (" << scenario.sourcePath << ")";
        out << "\n" << padded("format", kLabel) << formatName(scenario.format) << "\n";
        out << padded("workspace", kLabel) << "x [" << number(bounds.minX) << ", " << number(bounds.maxX) << "], y ["
            << number(bounds.minY) << ", " << number(bounds.maxY) << "] m (" << number(bounds.width()) << " x "
            << number(bounds.height()) << " m), arena walls " << number(scenario.arenaMargin) << " m outside\n";
        {
            const double blockSize = scenario.blocks.empty() ? 0.1 : scenario.blocks.front().size;
            const ContactModel &contact = scenario.physics.contact;
            out << padded("physics", kLabel) << "bumper friction " << number(contact.bumperFriction)
                << ", floor friction " << number(contact.floorFriction) << ", " << toString(contact.pressure)
                << " support: stable push steering " << number(scenario.physics.stableSteeringLimit(blockSize))
                << " rad\n";
        }
        out << padded("scale", kLabel) << number(scenario.scale) << " (ECBS-TA cell " << number(1.0 / scenario.scale)
            << " m, CL-CBS step " << number(1.0 / scenario.scale) << " s)\n";
        out << padded("randomness", kLabel) << "dx " << number(scenario.randomness.dx) << " m, dy "
            << number(scenario.randomness.dy) << " m, dyaw " << number(scenario.randomness.dyaw) << " rad\n";

        out << padded("robots", kLabel) << scenario.robots.size() << "  start (x, y, yaw)\n";
        for (const auto &robot : scenario.robots)
            out << "  " << padded(robot.name, nameWidth) << pose(robot.start) << "\n";

        out << padded("blocks", kLabel) << scenario.blocks.size();
        if (!scenario.blocks.empty())
            out << "  " << number(scenario.blocks.front().size) << " m, start -> goal (x, y, yaw)";
        out << "\n";
        for (const auto &block : scenario.blocks)
            out << "  " << padded(block.name, nameWidth) << pose(block.start) << " -> " << pose(block.goal) << "\n";

        const std::size_t obstacleCount = scenario.boxObstacles.size() + scenario.circleObstacles.size();
        out << padded("obstacles", kLabel) << (obstacleCount == 0 ? std::string("none") : std::to_string(obstacleCount))
            << "\n";
        for (const auto &box : scenario.boxObstacles)
            out << "  box     centre (" << number(box.centerX) << ", " << number(box.centerY) << "), yaw "
                << number(box.yaw) << ", " << number(2.0 * box.halfLength) << " x " << number(2.0 * box.halfWidth)
                << " m\n";
        for (const auto &circle : scenario.circleObstacles)
            out << "  circle  centre (" << number(circle.centerX) << ", " << number(circle.centerY) << "), radius "
                << number(circle.radius) << " m\n";

        out << padded("assignment", kLabel);
        if (scenario.givenAssignment)
        {
            out << "given by the file\n";
            const auto &assignment = *scenario.givenAssignment;
            for (std::size_t k = 0; k < assignment.size() && k < scenario.robots.size(); ++k)
            {
                out << "  " << padded(scenario.robots[k].name, nameWidth) << "->";
                if (assignment[k].empty())
                    out << " (idle)";
                for (std::size_t i = 0; i < assignment[k].size(); ++i)
                {
                    const int block = assignment[k][i];
                    out << (i == 0 ? " " : ", ")
                        << (block >= 0 && static_cast<std::size_t>(block) < scenario.blocks.size()
                                ? scenario.blocks[block].name
                                : "?" + std::to_string(block));
                }
                out << "\n";
            }
        }
        else
        {
            out << "none (ECBS-TA will assign)";
            const std::size_t robots = scenario.robots.size();
            const std::size_t blocks = scenario.blocks.size();
            if (robots > 0 && blocks > robots)
                out << "; " << blocks << " blocks for " << robots << " robots need at least "
                    << (blocks + robots - 1) / robots << " rounds";
            else if (blocks < robots)
                out << "; " << robots - blocks << " robot(s) will idle";
            out << "\n";
        }

        out << padded("warnings", kLabel) << (warnings.empty() ? std::string("none") : std::to_string(warnings.size()))
            << "\n";
        for (const auto &warning : warnings)
            out << "  " << warning << "\n";
        return out.str();
    }
}  // namespace ompl_pushr
