// `pushr clcbs` on instances in CSDO's convention (obstacles [x, y, r], yaw counter-clockwise), made
// here by hand: each plan is accepted by the independent plan validator (the command's "validated")
// and re-checked below from the solution file alone, with geometry written from scratch: the car's
// rectangle against every disc at its own radius, and the yaw's sign against the direction each
// step drives.
#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include "CliTestSupport.h"

using namespace ompl_pushr::test;

namespace
{
    using Pose = std::array<double, 3>;  // x, y, yaw (counter-clockwise)
    using Disc = std::array<double, 3>;  // x, y, radius

    struct Agent
    {
        Pose start, goal;
    };

    // The car of both benchmarks: 2 m ahead of the reference point, 1 m behind, 2 m wide.
    constexpr double kFront = 2.0, kBack = 1.0, kHalfWidth = 1.0;

    std::string csdoInstance(double width, double height, const std::vector<Disc> &obstacles,
                             const std::vector<Agent> &agents)
    {
        std::ostringstream out;
        out.precision(10);
        out << "agents:\n";
        for (std::size_t i = 0; i < agents.size(); ++i)
        {
            const Agent &a = agents[i];
            out << "  - start: [" << a.start[0] << ", " << a.start[1] << ", " << a.start[2] << "]\n"
                << "    name: agent" << i << "\n"
                << "    goal: [" << a.goal[0] << ", " << a.goal[1] << ", " << a.goal[2] << "]\n";
        }
        out << "map:\n  dimensions: [" << width << ", " << height << "]\n  obstacles:\n";
        for (const Disc &d : obstacles)
            out << "  - [" << d[0] << ", " << d[1] << ", " << d[2] << "]\n";
        return out.str();
    }

    /** A room-like wall of touching discs of radius 0.5 along y = \e y from x = 0 to \e width, with
        a door: no disc centre in (doorFrom, doorTo). */
    std::vector<Disc> wallWithDoor(double y, double width, double doorFrom, double doorTo)
    {
        std::vector<Disc> wall;
        for (double x = 0.0; x <= doorFrom + 1e-9; x += 1.0)
            wall.push_back({x, y, 0.5});
        for (double x = doorTo; x <= width + 1e-9; x += 1.0)
            wall.push_back({x, y, 0.5});
        return wall;
    }

    /** Distance from the point to the car's rectangle at \e pose (0 inside). */
    double distanceToCar(const Pose &pose, double x, double y)
    {
        const double c = std::cos(pose[2]), s = std::sin(pose[2]);
        const double dx = x - pose[0], dy = y - pose[1];
        const double along = c * dx + s * dy, across = -s * dx + c * dy;
        const double outX = std::max({-kBack - along, along - kFront, 0.0});
        const double outY = std::max(std::abs(across) - kHalfWidth, 0.0);
        return std::hypot(outX, outY);
    }

    std::vector<std::vector<Pose>> schedules(const YAML::Node &solution, std::size_t agents)
    {
        std::vector<std::vector<Pose>> result(agents);
        for (std::size_t i = 0; i < agents; ++i)
            for (const auto &point : solution["schedule"]["agent" + std::to_string(i)])
                result[i].push_back({point["x"].as<double>(), point["y"].as<double>(), point["yaw"].as<double>()});
        return result;
    }

    /** Every scheduled pose keeps the car off every disc at the disc's own radius, and every step
        drives along its headings: a chord of an arc or a straight points along the mean of the yaws
        at its ends (up to the gear), which fails for a yaw of the wrong sign on any step that is not
        parallel to an axis. */
    void expectScheduleHonoursTheInstance(const std::vector<std::vector<Pose>> &plan, const std::vector<Disc> &discs)
    {
        std::size_t diagonalSteps = 0;
        for (std::size_t i = 0; i < plan.size(); ++i)
        {
            for (const Pose &pose : plan[i])
                for (const Disc &d : discs)
                    ASSERT_GT(distanceToCar(pose, d[0], d[1]), d[2])
                        << "agent" << i << " at (" << pose[0] << ", " << pose[1] << ") touches the disc at (" << d[0]
                        << ", " << d[1] << ") of radius " << d[2];
            for (std::size_t k = 0; k + 1 < plan[i].size(); ++k)
            {
                const Pose &a = plan[i][k], &b = plan[i][k + 1];
                const double chord = std::hypot(b[0] - a[0], b[1] - a[1]);
                if (chord < 1e-6)
                    continue;
                const double heading = a[2] + 0.5 * std::remainder(b[2] - a[2], 2.0 * M_PI);
                const double chordAngle = std::atan2(b[1] - a[1], b[0] - a[0]);
                EXPECT_NEAR(std::sin(chordAngle - heading), 0.0, 1e-3) << "agent" << i << " step " << k;
                if (std::abs(std::sin(2.0 * chordAngle)) > 0.1)
                    ++diagonalSteps;
            }
        }
        EXPECT_GT(diagonalSteps, 0u) << "no step tells a yaw from its negation";
    }

    /** [first, last] time index at which agent's car overlaps the band |y - wallY| <= 0.5. */
    std::pair<int, int> timeInWall(const std::vector<Pose> &schedule, double wallY)
    {
        int first = -1, last = -1;
        for (std::size_t k = 0; k < schedule.size(); ++k)
        {
            const Pose &p = schedule[k];
            const double c = std::cos(p[2]), s = std::sin(p[2]);
            double low = INFINITY, high = -INFINITY;
            for (const double along : {-kBack, kFront})
                for (const double across : {-kHalfWidth, kHalfWidth})
                {
                    const double y = p[1] + s * along + c * across;
                    low = std::min(low, y);
                    high = std::max(high, y);
                }
            if (high >= wallY - 0.5 && low <= wallY + 0.5)
            {
                if (first < 0)
                    first = static_cast<int>(k);
                last = static_cast<int>(k);
            }
        }
        return {first, last};
    }

    class ClcbsCsdoCommand : public PushrCommandTest
    {
    protected:
        ClcbsCsdoCommand() : PushrCommandTest("clcbs") {}

        /** Solves, requires the validator's approval, reads the schedule back. */
        std::vector<std::vector<Pose>> solve(const std::string &name, const std::string &content, std::size_t agents)
        {
            const std::string instance = write(name + ".yaml", content);
            const CommandRun result = run({instance, "-o", file(name + "_solution.yaml"), "--json"});
            EXPECT_EQ(result.exitCode, 0) << result.out << result.err;
            if (result.exitCode != 0)
                return {};
            const nlohmann::json json = result.json();
            EXPECT_EQ(json["format"], "csdo");
            EXPECT_EQ(json["validated"], true);
            return schedules(YAML::LoadFile(file(name + "_solution.yaml")), agents);
        }
    };
}  // namespace

// Disc A lies 0.5 m beside agent0's straight line and is only 0.3 m in radius, so the straight line
// passes it; disc B, 2 m beside the line with radius 2.5, blocks it (at CL-CBS's 0.8 m it would not).
// agent1 drives north-east from a start facing north: its yaws are the test of the sign.
TEST_F(ClcbsCsdoCommand, KeepsEachObstaclesRadiusAndTheCounterClockwiseYaw)
{
    const std::vector<Disc> discs = {{15.0, 11.5, 0.3}, {25.0, 7.0, 2.5}, {30.0, 25.0, 0.8}};
    const std::vector<Agent> agents = {{{5.0, 10.0, 0.0}, {35.0, 10.0, 0.0}},
                                       {{8.0, 18.0, M_PI / 2}, {30.0, 32.0, 0.0}}};
    const auto plan = solve("radius", csdoInstance(40.0, 40.0, discs, agents), agents.size());
    ASSERT_EQ(plan.size(), 2u);
    for (std::size_t i = 0; i < agents.size(); ++i)
    {
        ASSERT_GE(plan[i].size(), 2u);
        for (int c = 0; c < 3; ++c)
        {
            EXPECT_NEAR(plan[i].front()[c], agents[i].start[c], 1e-6) << "agent" << i;
            EXPECT_NEAR(plan[i].back()[c], agents[i].goal[c], 1e-3) << "agent" << i;
        }
    }
    expectScheduleHonoursTheInstance(plan, discs);
    // Disc B forces agent0 off its straight line: some pose leaves y = 10.
    double widest = 0.0;
    for (const Pose &pose : plan[0])
        widest = std::max(widest, std::abs(pose[1] - 10.0));
    EXPECT_GT(widest, 0.1);

    // CL-CBS's format has no radius column: forcing it on this file is an input error naming the first obstacle.
    const std::string instance = write("forced.yaml", csdoInstance(40.0, 40.0, discs, agents));
    const CommandRun forced = run({instance, "--format", "clcbs"});
    EXPECT_EQ(forced.exitCode, 1) << forced.out << forced.err;
    EXPECT_NE(forced.err.find("map.obstacles[0]"), std::string::npos) << forced.err;
}

// Two cars cross a wall of touching discs through a door 3.6 m wide (the cars are 2 m wide, so
// only one fits at a time) in opposite directions, arriving there at about the same time: one has to
// let the other through.
TEST_F(ClcbsCsdoCommand, DoorIsCrossedOneCarAtATime)
{
    const double wallY = 15.0;
    const std::vector<Disc> discs = wallWithDoor(wallY, 40.0, 17.0, 21.6);
    const std::vector<Agent> agents = {{{12.0, 4.0, M_PI / 2}, {28.0, 26.0, M_PI / 2}},
                                       {{28.0, 24.0, -M_PI / 2}, {12.0, 6.0, -M_PI / 2}}};
    const auto plan = solve("door", csdoInstance(40.0, 30.0, discs, agents), agents.size());
    ASSERT_EQ(plan.size(), 2u);
    expectScheduleHonoursTheInstance(plan, discs);
    const auto [firstFrom, firstTo] = timeInWall(plan[0], wallY);
    const auto [secondFrom, secondTo] = timeInWall(plan[1], wallY);
    ASSERT_GE(firstFrom, 0) << "agent0 never crossed the wall";
    ASSERT_GE(secondFrom, 0) << "agent1 never crossed the wall";
    EXPECT_TRUE(firstTo < secondFrom || secondTo < firstFrom)
        << "both in the door: [" << firstFrom << ", " << firstTo << "] and [" << secondFrom << ", " << secondTo << "]";

    // Each alone is faster than the slower of the two together: one of them yielded.
    int soloMakespan = 0;
    for (std::size_t i = 0; i < agents.size(); ++i)
    {
        const auto alone = solve("door_alone" + std::to_string(i), csdoInstance(40.0, 30.0, discs, {agents[i]}), 1);
        ASSERT_EQ(alone.size(), 1u);
        soloMakespan = std::max(soloMakespan, static_cast<int>(alone[0].size()) - 1);
    }
    const int makespan = static_cast<int>(std::max(plan[0].size(), plan[1].size())) - 1;
    EXPECT_GT(makespan, soloMakespan);
}

// Infeasible only with a true reason: a start on an obstacle names that obstacle; a goal inside a
// closed ring of discs is proven unreachable on the grid, one behind a door narrower than the car by a
// search of its motions alone that runs out of states; nothing is written any time.
TEST_F(ClcbsCsdoCommand, InfeasibleOnlyWithATrueReason)
{
    const std::vector<Agent> agents = {{{5.0, 5.0, 0.0}, {30.0, 30.0, 0.0}}, {{5.0, 30.0, 0.0}, {30.0, 5.0, 0.0}}};
    const std::vector<Disc> onStart = {{20.0, 20.0, 0.5}, {6.5, 30.5, 0.4}};
    const CommandRun start =
        run({write("on_start.yaml", csdoInstance(40.0, 40.0, onStart, agents)), "-o", file("s.yaml"), "--json"});
    EXPECT_EQ(start.exitCode, 3) << start.out << start.err;
    EXPECT_EQ(start.json()["status"], "infeasible");
    const std::string startMessage = start.json()["message"];
    EXPECT_NE(startMessage.find("robot 1"), std::string::npos) << startMessage;
    EXPECT_NE(startMessage.find("obstacle 1"), std::string::npos) << startMessage;
    EXPECT_NE(startMessage.find("(6.500, 30.500) radius 0.400"), std::string::npos) << startMessage;
    EXPECT_FALSE(fs::exists(file("s.yaml")));

    // A ring of touching discs (radius 0.5, 1 m apart) of radius 5 m round agent0's goal.
    std::vector<Disc> ring;
    for (int k = 0; k < 32; ++k)
        ring.push_back({30.0 + 5.0 * std::cos(k * M_PI / 16), 30.0 + 5.0 * std::sin(k * M_PI / 16), 0.5});
    const CommandRun ringed =
        run({write("ringed.yaml", csdoInstance(40.0, 40.0, ring, agents)), "-o", file("s.yaml"), "--json"});
    EXPECT_EQ(ringed.exitCode, 3) << ringed.out << ringed.err;
    EXPECT_EQ(ringed.json()["status"], "infeasible");
    const std::string ringMessage = ringed.json()["message"];
    EXPECT_NE(ringMessage.find("robot 0"), std::string::npos) << ringMessage;
    EXPECT_NE(ringMessage.find("separate its start from its goal"), std::string::npos) << ringMessage;
    EXPECT_FALSE(fs::exists(file("s.yaml")));

    // The same ring with a door 1.9 m wide: the axle's grid finds a way in, the 2 m wide car does not,
    // and only a search of its motions alone that runs out of states shows it.
    std::vector<Disc> narrow;
    for (int k = 0; k < 32; ++k)
        if (k != 16 && k != 17)
            narrow.push_back({30.0 + 5.0 * std::cos(k * M_PI / 16), 30.0 + 5.0 * std::sin(k * M_PI / 16), 0.5});
    const CommandRun door =
        run({write("narrow.yaml", csdoInstance(40.0, 40.0, narrow, agents)), "-o", file("s.yaml"), "--json"});
    EXPECT_EQ(door.exitCode, 3) << door.out << door.err;
    EXPECT_EQ(door.json()["status"], "infeasible");
    const std::string doorMessage = door.json()["message"];
    EXPECT_NE(doorMessage.find("robot 0: unreachable alone on the search's motion lattice"), std::string::npos)
        << doorMessage;
    EXPECT_FALSE(fs::exists(file("s.yaml")));
}
