#include "ompl_pushr/io/PlanSvg.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "ompl_pushr/io/AtomicFileWriter.h"
#include "ompl_pushr/validity/Footprint.h"

namespace ompl_pushr
{
    namespace
    {
        // Colour-blind-safe palette (Okabe-Ito), repeated for larger teams.
        constexpr std::array<const char *, 8> kRobotColours = {"#0072B2", "#D55E00", "#009E73", "#CC79A7",
                                                               "#E69F00", "#56B4E9", "#F0E442", "#000000"};

        const char *robotColour(std::size_t robot)
        {
            return kRobotColours[robot % kRobotColours.size()];
        }

        struct LineStyle
        {
            double width;
            const char *dash;  // stroke-dasharray, "" = solid
        };

        LineStyle styleOf(Phase phase)
        {
            switch (phase)
            {
                case Phase::Approach:
                    return {2.0, "7 4"};
                case Phase::Push:
                    return {4.0, ""};
                case Phase::BackOff:
                    return {2.0, "2 3"};
                case Phase::Wait:
                    break;
            }
            return {1.0, ""};
        }

        std::string escape(const std::string &text)
        {
            std::string result;
            for (char c : text)
            {
                if (c == '<')
                    result += "&lt;";
                else if (c == '>')
                    result += "&gt;";
                else if (c == '&')
                    result += "&amp;";
                else
                    result += c;
            }
            return result;
        }

        /** World metres (y up) to picture pixels (y down). */
        class Canvas
        {
        public:
            Canvas(const WorkspaceBounds &bounds, const PlanSvgOptions &options)
                : bounds_(bounds), scale_(options.pixelsPerMetre), margin_(options.marginMetres)
            {
            }

            double x(double worldX) const { return (worldX - bounds_.minX + margin_) * scale_; }
            double y(double worldY) const { return (bounds_.maxY - worldY + margin_) * scale_ + kTitleHeight; }
            double length(double metres) const { return metres * scale_; }
            double width() const { return (bounds_.width() + 2.0 * margin_) * scale_; }
            double height() const { return (bounds_.height() + 2.0 * margin_) * scale_ + kTitleHeight + kLegendHeight; }
            double legendTop() const { return height() - kLegendHeight; }

            std::string point(double worldX, double worldY) const
            {
                char buffer[48];
                std::snprintf(buffer, sizeof buffer, "%.1f,%.1f", x(worldX), y(worldY));
                return buffer;
            }

            std::string polygon(const OrientedBox &box) const
            {
                const double c = std::cos(box.yaw), s = std::sin(box.yaw);
                std::string points;
                for (const auto &corner : {std::array<double, 2>{1, 1}, {-1, 1}, {-1, -1}, {1, -1}})
                {
                    const double u = corner[0] * box.halfLength, v = corner[1] * box.halfWidth;
                    points += point(box.centerX + c * u - s * v, box.centerY + s * u + c * v) + " ";
                }
                return points;
            }

            static constexpr double kTitleHeight = 28.0;
            static constexpr double kLegendHeight = 50.0;

        private:
            WorkspaceBounds bounds_;
            double scale_;
            double margin_;
        };

        std::string number(double value)
        {
            char buffer[32];
            std::snprintf(buffer, sizeof buffer, "%.1f", value);
            return buffer;
        }

        /** A car outline at a pose with a heading tick from the rear axle. */
        void drawCar(std::ostringstream &out, const Canvas &canvas, const Pose2 &pose, const char *colour,
                     const char *dash, double opacity)
        {
            const OrientedBox box = Footprint::mushrCar().at(pose);
            out << "<polygon points=\"" << canvas.polygon(box) << "\" fill=\"" << colour << "\" fill-opacity=\""
                << 0.15 * opacity << "\" stroke=\"" << colour << "\" stroke-width=\"2\" stroke-opacity=\"" << opacity
                << "\" stroke-dasharray=\"" << dash << "\"/>\n";
            const Pose2 nose = offsetAlongHeading(pose, 0.3);
            out << "<line x1=\"" << number(canvas.x(pose.x)) << "\" y1=\"" << number(canvas.y(pose.y)) << "\" x2=\""
                << number(canvas.x(nose.x)) << "\" y2=\"" << number(canvas.y(nose.y)) << "\" stroke=\"" << colour
                << "\" stroke-width=\"2\" stroke-opacity=\"" << opacity << "\"/>\n";
            out << "<circle cx=\"" << number(canvas.x(pose.x)) << "\" cy=\"" << number(canvas.y(pose.y))
                << "\" r=\"3\" fill=\"" << colour << "\" fill-opacity=\"" << opacity << "\"/>\n";
        }

        void drawPolyline(std::ostringstream &out, const Canvas &canvas, const std::vector<Pose2> &poses,
                          const char *colour, const LineStyle &style, double opacity)
        {
            if (poses.size() < 2)
                return;
            out << "<polyline fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"" << style.width
                << "\" stroke-opacity=\"" << opacity << "\" stroke-linecap=\"round\" stroke-linejoin=\"round\"";
            if (*style.dash)
                out << " stroke-dasharray=\"" << style.dash << "\"";
            out << " points=\"";
            for (const Pose2 &pose : poses)
                out << canvas.point(pose.x, pose.y) << " ";
            out << "\"/>\n";
        }

        std::string defaultTitle(const Scenario &scenario, const Plan &plan)
        {
            char buffer[256];
            std::snprintf(buffer, sizeof buffer, "%s: %zu robots, %zu blocks, %s, makespan %.2f s%s",
                          scenario.name.empty() ? "scenario" : scenario.name.c_str(), scenario.robotCount(),
                          scenario.blockCount(), toString(plan.status), plan.makespan,
                          plan.solved() ? (plan.valid ? ", validated" : ", FAILS validation") : "");
            return buffer;
        }
    }  // namespace

    std::string renderPlanSvg(const Scenario &scenario, const Plan &plan, const ExecutedTraces *executed,
                              const PlanSvgOptions &options)
    {
        const Canvas canvas(scenario.bounds, options);
        std::ostringstream out;
        out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << number(canvas.width()) << "\" height=\""
            << number(canvas.height()) << "\" viewBox=\"0 0 " << number(canvas.width()) << " "
            << number(canvas.height()) << "\" font-family=\"Helvetica, Arial, sans-serif\">\n";
        out << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
        out << "<text x=\"10\" y=\"19\" font-size=\"15\" fill=\"#222\">"
            << escape(options.title.empty() ? defaultTitle(scenario, plan) : options.title) << "</text>\n";

        // Workspace with a 1 m grid.
        const WorkspaceBounds &b = scenario.bounds;
        out << "<rect x=\"" << number(canvas.x(b.minX)) << "\" y=\"" << number(canvas.y(b.maxY)) << "\" width=\""
            << number(canvas.length(b.width())) << "\" height=\"" << number(canvas.length(b.height()))
            << "\" fill=\"#f6f6f6\" stroke=\"#444\" stroke-width=\"2\"/>\n";
        out << "<g stroke=\"#ddd\" stroke-width=\"1\">\n";
        for (double gx = std::ceil(b.minX + 1e-9); gx < b.maxX - 1e-9; gx += 1.0)
            out << "<line x1=\"" << number(canvas.x(gx)) << "\" y1=\"" << number(canvas.y(b.minY)) << "\" x2=\""
                << number(canvas.x(gx)) << "\" y2=\"" << number(canvas.y(b.maxY)) << "\"/>\n";
        for (double gy = std::ceil(b.minY + 1e-9); gy < b.maxY - 1e-9; gy += 1.0)
            out << "<line x1=\"" << number(canvas.x(b.minX)) << "\" y1=\"" << number(canvas.y(gy)) << "\" x2=\""
                << number(canvas.x(b.maxX)) << "\" y2=\"" << number(canvas.y(gy)) << "\"/>\n";
        out << "</g>\n";

        for (const OrientedBox &box : scenario.boxObstacles)
            out << "<polygon points=\"" << canvas.polygon(box) << "\" fill=\"#777\"/>\n";
        for (const Circle &circle : scenario.circleObstacles)
            out << "<circle cx=\"" << number(canvas.x(circle.centerX)) << "\" cy=\"" << number(canvas.y(circle.centerY))
                << "\" r=\"" << number(canvas.length(circle.radius)) << "\" fill=\"#777\"/>\n";

        // Planned paths, one polyline per run of equal phase.
        for (std::size_t i = 0; i < plan.trajectories.size(); ++i)
        {
            const Trajectory &trajectory = plan.trajectories[i];
            std::size_t begin = 0;
            while (begin + 1 < trajectory.size())
            {
                const Phase phase = trajectory[begin].phase;
                std::size_t end = begin;
                std::vector<Pose2> run{trajectory[begin].pose};
                while (end + 1 < trajectory.size() && trajectory[end].phase == phase)
                    run.push_back(trajectory[++end].pose);
                if (phase != Phase::Wait)
                    drawPolyline(out, canvas, run, robotColour(i), styleOf(phase), 0.9);
                begin = end;
            }
        }

        // Blocks: start squares and goal circles in the colour of their robot.
        std::vector<int> robotOfBlock(scenario.blockCount(), -1);
        for (std::size_t i = 0; i < plan.blocksOfRobot.size(); ++i)
            for (int block : plan.blocksOfRobot[i])
                if (block >= 0 && static_cast<std::size_t>(block) < robotOfBlock.size())
                    robotOfBlock[block] = static_cast<int>(i);
        for (std::size_t j = 0; j < scenario.blockCount(); ++j)
        {
            const Block &block = scenario.blocks[j];
            const char *colour = robotOfBlock[j] >= 0 ? robotColour(robotOfBlock[j]) : "#888";
            out << "<polygon points=\""
                << canvas.polygon({block.start.x, block.start.y, block.start.yaw, 0.5 * block.size, 0.5 * block.size})
                << "\" fill=\"" << colour << "\" stroke=\"#222\" stroke-width=\"1\"/>\n";
            out << "<circle cx=\"" << number(canvas.x(block.goal.x)) << "\" cy=\"" << number(canvas.y(block.goal.y))
                << "\" r=\"" << number(canvas.length(0.6 * block.size)) << "\" fill=\"none\" stroke=\"" << colour
                << "\" stroke-width=\"3\"/>\n";
            const std::string label = block.name.empty() ? "block" + std::to_string(j + 1) : block.name;
            out << "<text x=\"" << number(canvas.x(block.start.x) + 8) << "\" y=\""
                << number(canvas.y(block.start.y) - 8) << "\" font-size=\"11\" fill=\"#333\">" << escape(label)
                << "</text>\n";
        }

        if (executed != nullptr)
        {
            for (std::size_t i = 0; i < executed->robots.size(); ++i)
            {
                drawPolyline(out, canvas, executed->robots[i], "#222", {1.0, ""}, 0.7);
                if (!executed->robots[i].empty())
                    drawCar(out, canvas, executed->robots[i].back(), robotColour(i), "4 3", 0.8);
            }
            for (const auto &trace : executed->blocks)
                drawPolyline(out, canvas, trace, "#555", {1.0, "1 2"}, 0.9);
        }

        // Start poses.
        for (std::size_t i = 0; i < scenario.robotCount(); ++i)
        {
            const Robot &robot = scenario.robots[i];
            drawCar(out, canvas, robot.start, robotColour(i), "", 1.0);
            out << "<text x=\"" << number(canvas.x(robot.start.x) + 8) << "\" y=\""
                << number(canvas.y(robot.start.y) + 16) << "\" font-size=\"12\" font-weight=\"bold\" fill=\""
                << robotColour(i) << "\">" << escape(robot.name.empty() ? "car" + std::to_string(i + 1) : robot.name)
                << "</text>\n";
        }

        // Legend: line styles on the first row, symbols on the second.
        double top = canvas.legendTop() + 18;
        double x = 10;
        auto legendLine = [&](const char *label, const LineStyle &style, const char *colour)
        {
            out << "<line x1=\"" << x << "\" y1=\"" << top - 4 << "\" x2=\"" << x + 34 << "\" y2=\"" << top - 4
                << "\" stroke=\"" << colour << "\" stroke-width=\"" << style.width << "\"";
            if (*style.dash)
                out << " stroke-dasharray=\"" << style.dash << "\"";
            out << "/>\n<text x=\"" << x + 40 << "\" y=\"" << top << "\" font-size=\"12\" fill=\"#333\">" << label
                << "</text>\n";
            x += 40 + 6.5 * std::char_traits<char>::length(label) + 14;
        };
        legendLine("approach", styleOf(Phase::Approach), "#444");
        legendLine("push", styleOf(Phase::Push), "#444");
        legendLine("back-off", styleOf(Phase::BackOff), "#444");
        if (executed != nullptr)
            legendLine("executed", {1.0, ""}, "#222");
        top += 20;
        x = 10;
        out << "<rect x=\"" << x << "\" y=\"" << top - 10 << "\" width=\"10\" height=\"10\" fill=\"#888\"/>\n"
            << "<text x=\"" << x + 15 << "\" y=\"" << top << "\" font-size=\"12\" fill=\"#333\">block start</text>\n";
        x += 95;
        out << "<circle cx=\"" << x + 5 << "\" cy=\"" << top - 5 << "\" r=\"6\" fill=\"none\" stroke=\"#888\" "
            << "stroke-width=\"3\"/>\n<text x=\"" << x + 16 << "\" y=\"" << top
            << "\" font-size=\"12\" fill=\"#333\">block goal (colour: the robot that pushes it)</text>\n";
        out << "</svg>\n";
        return out.str();
    }

    void writePlanSvg(const std::string &path, const Scenario &scenario, const Plan &plan,
                      const ExecutedTraces *executed, const PlanSvgOptions &options)
    {
        writeFileAtomically(path, renderPlanSvg(scenario, plan, executed, options));
    }
}  // namespace ompl_pushr
