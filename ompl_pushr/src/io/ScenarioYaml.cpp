#include "ompl_pushr/io/ScenarioYaml.h"

#include <charconv>
#include <sstream>
#include <stdexcept>

namespace ompl_pushr
{
    namespace
    {
        /** The shortest decimal that reads back as the same double; "0" for -0. */
        std::string number(double value)
        {
            if (value == 0.0)
                return "0";
            char text[32];
            const auto result = std::to_chars(text, text + sizeof text, value);
            return std::string(text, result.ptr);
        }

        std::string pose(const Pose2 &pose)
        {
            return "[" + number(pose.x) + ", " + number(pose.y) + ", " + number(pose.yaw) + "]";
        }

        const char *supportName(SupportPressure pressure)
        {
            return pressure == SupportPressure::UniformSquare ? "uniform_square" : "uniform_disc";
        }

        /** Throws unless format A's given assignment lists every block once, in car order (as the loader
            numbers format A's blocks). */
        void checkPerCarAssignment(const Scenario &scenario)
        {
            const auto &assignment = scenario.givenAssignment;
            if (!assignment || assignment->size() != scenario.robotCount())
                throw std::invalid_argument("scenario " + scenario.name +
                                            ": format A needs a given assignment with one list per robot");
            int next = 0;
            for (const std::vector<int> &blocks : *assignment)
                for (const int block : blocks)
                    if (block != next++)
                        throw std::invalid_argument("scenario " + scenario.name +
                                                    ": format A's assignment must list the blocks in car order");
            if (static_cast<std::size_t>(next) != scenario.blockCount())
                throw std::invalid_argument("scenario " + scenario.name +
                                            ": format A's assignment must list every block once");
        }

        /** num_waypoint is optional in format A; it can only be written when every car pushes as many blocks. */
        void writeWaypointCount(std::ostream &out, const Scenario &scenario)
        {
            const std::vector<std::vector<int>> &assignment = *scenario.givenAssignment;
            const std::size_t perCar = assignment.front().size();
            bool uniform = perCar > 0;
            for (const std::vector<int> &blocks : assignment)
                uniform = uniform && blocks.size() == perCar;
            if (uniform)
                out << "num_waypoint: " << 2 * perCar << "\n";
        }

        void writeHeader(std::ostream &out, const Scenario &scenario)
        {
            const double blockSize = scenario.blocks.empty() ? 0.1 : scenario.blocks.front().size;
            for (const Block &block : scenario.blocks)
                if (block.size != blockSize)
                    throw std::invalid_argument(
                        "scenario " + scenario.name +
                        ": blocks of different sizes cannot be written (one block_size per file)");
            out << "num_agent: " << scenario.robotCount() << "\n";
            if (scenario.format == ScenarioFormat::PerCarWaypoints)
                writeWaypointCount(out, scenario);
            else
                out << "num_task: " << scenario.blockCount() << "\n";
            out << "scale: " << number(scenario.scale) << "\n"
                << "minx: " << number(scenario.bounds.minX) << "\n"
                << "miny: " << number(scenario.bounds.minY) << "\n"
                << "maxx: " << number(scenario.bounds.maxX) << "\n"
                << "maxy: " << number(scenario.bounds.maxY) << "\n"
                << "randomness: [" << number(scenario.randomness.dx) << ", " << number(scenario.randomness.dy) << ", "
                << number(scenario.randomness.dyaw) << "]\n";
            if (blockSize != 0.1)
                out << "block_size: " << number(blockSize) << "\n";
            if (scenario.arenaMargin != kDefaultArenaMargin)
                out << "arena_margin: " << number(scenario.arenaMargin) << "\n";
            const ContactModel defaults;
            const ContactModel &contact = scenario.physics.contact;
            if (contact.bumperFriction != defaults.bumperFriction || contact.floorFriction != defaults.floorFriction ||
                contact.pressure != defaults.pressure)
                out << "physics: {bumper_friction: " << number(contact.bumperFriction)
                    << ", floor_friction: " << number(contact.floorFriction)
                    << ", support: " << supportName(contact.pressure) << "}\n";
            if (!scenario.boxObstacles.empty() || !scenario.circleObstacles.empty())
            {
                out << "obstacles:\n";
                for (const OrientedBox &box : scenario.boxObstacles)
                    out << "  - box: [" << number(box.centerX) << ", " << number(box.centerY) << ", " << number(box.yaw)
                        << ", " << number(2.0 * box.halfLength) << ", " << number(2.0 * box.halfWidth) << "]\n";
                for (const Circle &circle : scenario.circleObstacles)
                    out << "  - circle: [" << number(circle.centerX) << ", " << number(circle.centerY) << ", "
                        << number(circle.radius) << "]\n";
            }
        }

        void writePerCarWaypoints(std::ostream &out, const Scenario &scenario)
        {
            const auto &assignment = scenario.givenAssignment;
            for (std::size_t k = 0; k < scenario.robotCount(); ++k)
            {
                out << "\n" << scenario.robots[k].name << ":\n  start: " << pose(scenario.robots[k].start) << "\n";
                const std::vector<int> &blocks = (*assignment)[k];
                if (blocks.empty())
                {
                    out << "  waypoints: []\n";
                    continue;
                }
                out << "  waypoints: [\n";
                for (std::size_t i = 0; i < blocks.size(); ++i)
                {
                    const Block &block = scenario.blocks[static_cast<std::size_t>(blocks[i])];
                    out << "    " << pose(block.start) << ",\n    " << pose(block.goal)
                        << (i + 1 < blocks.size() ? ",\n" : "\n");
                }
                out << "  ]\n";
            }
        }

        void writeCarsAndTasks(std::ostream &out, const Scenario &scenario)
        {
            out << "\n";
            for (const Robot &robot : scenario.robots)
                out << robot.name << ": " << pose(robot.start) << "\n";
            for (std::size_t j = 0; j < scenario.blockCount(); ++j)
                out << "\ntask" << j + 1 << ": [\n  " << pose(scenario.blocks[j].start) << ",\n  "
                    << pose(scenario.blocks[j].goal) << "\n]\n";
        }
    }  // namespace

    std::string formatScenarioYaml(const Scenario &scenario, const std::string &comment)
    {
        std::ostringstream out;
        std::istringstream lines(comment);
        for (std::string line; std::getline(lines, line);)
            out << (line.empty() ? "#" : "# " + line) << "\n";
        if (!comment.empty())
            out << "\n";
        for (std::size_t k = 0; k < scenario.robotCount(); ++k)
            if (scenario.robots[k].name != "car" + std::to_string(k + 1))
                throw std::invalid_argument("scenario " + scenario.name + ": robot " + std::to_string(k + 1) +
                                            " is named " + scenario.robots[k].name + ", not car" +
                                            std::to_string(k + 1) + " as the file formats number them");
        if (scenario.format == ScenarioFormat::PerCarWaypoints)
            checkPerCarAssignment(scenario);
        writeHeader(out, scenario);
        if (scenario.format == ScenarioFormat::PerCarWaypoints)
            writePerCarWaypoints(out, scenario);
        else
            writeCarsAndTasks(out, scenario);
        return out.str();
    }
}  // namespace ompl_pushr
