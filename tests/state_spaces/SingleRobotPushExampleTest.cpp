// Runs examples/single_robot_push on ex1.yaml and checks its CSV with geometry written here, independent
// of the project's validity code.
#include <sys/wait.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace fs = std::filesystem;

namespace
{
    struct Row
    {
        double x, y, yaw;
    };

    // ex1.yaml block 0: (1, 4, 1.5708) -> (4, 6, 0); the car's rear axle sits 0.45 m behind the block
    // (docs/original-pushr.md §2.2: car goals (1.0, 3.55) and (3.55, 6.0)). The other block is at (3, 4).
    constexpr Row kCarStart{1.0, 3.55, 1.5708};
    constexpr Row kCarGoal{3.55, 6.0, 0.0};
    constexpr double kGoalThreshold = 0.02;
    // MuSHR footprint with a 0.1 m block on the bumper; workspace 4 x 6 m grown by 0.5 m.
    constexpr double kFront = 0.5, kBack = 0.1, kHalfWidth = 0.175;
    constexpr double kMinX = -0.5, kMaxX = 4.5, kMinY = -0.5, kMaxY = 6.5;
    const double kPushRadius = 0.29 / std::tan(0.17);  // the paper's pushing limit on MuSHR
    constexpr double kSampleSpacing = 0.05;

    using Corners = std::array<std::array<double, 2>, 4>;

    Corners rectangle(double cx, double cy, double yaw, double ahead, double behind, double halfWidth)
    {
        const double c = std::cos(yaw), s = std::sin(yaw);
        Corners corners;
        const double along[4] = {ahead, ahead, -behind, -behind};
        const double across[4] = {halfWidth, -halfWidth, -halfWidth, halfWidth};
        for (int i = 0; i < 4; ++i)
            corners[i] = {cx + along[i] * c - across[i] * s, cy + along[i] * s + across[i] * c};
        return corners;
    }

    /** Two convex quadrilaterals overlap unless some edge normal separates them. */
    bool overlap(const Corners &a, const Corners &b)
    {
        for (const Corners *shape : {&a, &b})
            for (int i = 0; i < 4; ++i)
            {
                const auto &p = (*shape)[i];
                const auto &q = (*shape)[(i + 1) % 4];
                const double nx = q[1] - p[1], ny = p[0] - q[0];
                double minA = 1e300, maxA = -1e300, minB = 1e300, maxB = -1e300;
                for (const auto &v : a)
                {
                    minA = std::min(minA, nx * v[0] + ny * v[1]);
                    maxA = std::max(maxA, nx * v[0] + ny * v[1]);
                }
                for (const auto &v : b)
                {
                    minB = std::min(minB, nx * v[0] + ny * v[1]);
                    maxB = std::max(maxB, nx * v[0] + ny * v[1]);
                }
                if (maxA < minB || maxB < minA)
                    return false;
            }
        return true;
    }

    bool carIsValid(const Row &row)
    {
        const Corners car = rectangle(row.x, row.y, row.yaw, kFront, kBack, kHalfWidth);
        for (const auto &corner : car)
            if (corner[0] < kMinX || corner[0] > kMaxX || corner[1] < kMinY || corner[1] > kMaxY)
                return false;
        return !overlap(car, rectangle(3.0, 4.0, 1.5708, 0.05, 0.05, 0.05));
    }

    std::string example()
    {
        return std::string(OMPL_PUSHR_BINARY_DIR) + "/bin/single_robot_push";
    }

    fs::path outputDirectory()
    {
        const fs::path directory = fs::path(OMPL_PUSHR_BINARY_DIR) / "test_output" / "single_robot_push";
        fs::create_directories(directory);
        return directory;
    }

    int runExample(const std::string &arguments, const fs::path &log)
    {
        const std::string command = example() + " " + arguments + " > " + log.string() + " 2>&1";
        const int status = std::system(command.c_str());
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    }

    std::vector<Row> readCsv(const fs::path &path)
    {
        std::ifstream in(path);
        std::string line;
        std::getline(in, line);
        EXPECT_EQ(line, "x,y,yaw");
        std::vector<Row> rows;
        while (std::getline(in, line))
        {
            Row row{};
            char comma1 = 0, comma2 = 0;
            std::istringstream fields(line);
            fields >> row.x >> comma1 >> row.y >> comma2 >> row.yaw;
            EXPECT_TRUE(fields && comma1 == ',' && comma2 == ',') << "bad row '" << line << "'";
            rows.push_back(row);
        }
        return rows;
    }

    std::string readAll(const fs::path &path)
    {
        std::ifstream in(path);
        std::ostringstream content;
        content << in.rdbuf();
        return content.str();
    }

    double yawError(double a, double b)
    {
        return std::fabs(std::remainder(a - b, 2.0 * M_PI));
    }
}  // namespace

TEST(SingleRobotPushExample, IndependentCheckSeesTheObstacleAndTheBounds)
{
    EXPECT_TRUE(carIsValid(kCarStart));
    EXPECT_TRUE(carIsValid(kCarGoal));
    EXPECT_FALSE(carIsValid({3.0, 3.5, 1.5708}));  // carried block's front meets the other block
    EXPECT_FALSE(carIsValid({3.3, 4.0, 3.1416}));  // the car's tail sweeps over it
    EXPECT_FALSE(carIsValid({4.05, 6.0, 0.0}));    // front beyond x = 4.5
    EXPECT_FALSE(carIsValid({1.0, -0.45, 0.0}));   // side below y = -0.5
}

TEST(SingleRobotPushExample, PushesTheBlockToItsGoalAlongAValidForwardPath)
{
    const fs::path csv = outputDirectory() / "seed5.csv";
    fs::remove(csv);
    ASSERT_EQ(runExample("--scenario " OMPL_PUSHR_SOURCE_DIR
                         "/data/scenarios/ex1.yaml --seed 5 --iterations 1500 --time 120 --output " +
                             csv.string(),
                         outputDirectory() / "seed5.log"),
              0)
        << readAll(outputDirectory() / "seed5.log");
    ASSERT_TRUE(fs::exists(csv));
    const std::vector<Row> rows = readCsv(csv);
    ASSERT_GE(rows.size(), 10u);

    EXPECT_NEAR(rows.front().x, kCarStart.x, 1e-4);
    EXPECT_NEAR(rows.front().y, kCarStart.y, 1e-4);
    EXPECT_LT(yawError(rows.front().yaw, kCarStart.yaw), 1e-4);
    EXPECT_LE(std::hypot(rows.back().x - kCarGoal.x, rows.back().y - kCarGoal.y), kGoalThreshold);
    EXPECT_LT(yawError(rows.back().yaw, kCarGoal.yaw), kGoalThreshold);

    for (std::size_t i = 0; i < rows.size(); ++i)
    {
        ASSERT_TRUE(carIsValid(rows[i])) << "row " << i << ": " << rows[i].x << ", " << rows[i].y << ", "
                                         << rows[i].yaw;
        ASSERT_GE(rows[i].yaw, -M_PI);
        ASSERT_LT(rows[i].yaw, M_PI);
        if (i == 0)
            continue;
        const Row &a = rows[i - 1], &b = rows[i];
        const double step = std::hypot(b.x - a.x, b.y - a.y);
        EXPECT_LE(step, kSampleSpacing + 1e-9) << "row " << i;
        // Forward only, and never sharper than the pushing radius (the chord is shorter than the arc).
        EXPECT_GT((b.x - a.x) * std::cos(a.yaw) + (b.y - a.y) * std::sin(a.yaw), 0.0) << "row " << i;
        EXPECT_LE(yawError(b.yaw, a.yaw), 1.001 * 2.0 * std::asin(std::min(1.0, step / (2.0 * kPushRadius))) + 1e-9)
            << "row " << i;
    }
}

TEST(SingleRobotPushExample, SameSeedGivesTheSameCsv)
{
    const fs::path first = outputDirectory() / "repeat1.csv", second = outputDirectory() / "repeat2.csv";
    const std::string arguments =
        "--scenario " OMPL_PUSHR_SOURCE_DIR "/data/scenarios/ex1.yaml --seed 11 --iterations 800 --time 120 --output ";
    ASSERT_EQ(runExample(arguments + first.string(), outputDirectory() / "repeat1.log"), 0);
    ASSERT_EQ(runExample(arguments + second.string(), outputDirectory() / "repeat2.log"), 0);
    EXPECT_FALSE(readAll(first).empty());
    EXPECT_EQ(readAll(first), readAll(second));
}

TEST(SingleRobotPushExample, BadArgumentsFailWithoutOutput)
{
    const fs::path csv = outputDirectory() / "bad.csv";
    fs::remove(csv);
    EXPECT_NE(runExample("--seed nope --output " + csv.string(), outputDirectory() / "bad1.log"), 0);
    EXPECT_NE(runExample("--scenario " OMPL_PUSHR_SOURCE_DIR "/data/scenarios/missing.yaml --output " + csv.string(),
                         outputDirectory() / "bad2.log"),
              0);
    EXPECT_NE(runExample("--block 7 --output " + csv.string(), outputDirectory() / "bad3.log"), 0);
    EXPECT_FALSE(fs::exists(csv));
    EXPECT_NE(readAll(outputDirectory() / "bad2.log").find("missing.yaml"), std::string::npos);
}
