#include "ompl_pushr/scenario/ScenarioGenerator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <random>
#include <sstream>

#include "ompl_pushr/state_spaces/CarKinematics.h"
#include "ompl_pushr/validity/Collision2D.h"
#include "ompl_pushr/validity/Footprint.h"

#include "detail/CarReachability.h"

namespace ompl_pushr
{
    namespace
    {
        /** The rules' numbers (rules() prints them). */
        constexpr double kWallClearance = 0.05;      ///< every footprint this far inside the arena's walls
        constexpr double kBlockClearance = 0.05;     ///< corridors keep this from other blocks' starts and goals
        constexpr double kRobotClearance = 0.05;     ///< corridors keep this from parked robots
        constexpr double kObstacleClearance = 0.15;  ///< obstacles keep this from every corridor
        constexpr double kEntryLength = 0.8;         ///< each robot has a free lane this long ahead of its start
        constexpr double kApproachRoom = 0.4;        ///< free room behind the straight final approach
        constexpr double kFinalStraight = 0.6;       ///< every push ends with a straight at least this long
        constexpr double kPushRadiusFactor = 1.3;    ///< push arcs are at least this times the stable radius
        constexpr double kMaxPushTurn = M_PI / 2.0;  ///< total heading change of a push
        constexpr double kReachPosition = 0.15;      ///< the reachability search's tolerance, metres
        constexpr double kReachHeading = 0.2;        ///< and radians
        constexpr double kSweepStep = 0.05;
        constexpr double kCloseGoalBand = 0.3;
        constexpr double kBorderGoalProbability = 0.4;
        constexpr double kWorkspaceStep = 0.5;
        constexpr std::size_t kBlockAttempts = 300;
        constexpr std::size_t kObstacleAttempts = 300;
        constexpr std::size_t kRobotAttempts = 200;
        constexpr std::size_t kScenarioAttempts = 30;
        constexpr std::size_t kSettingDraws = 8;

        std::uint64_t splitMix64(std::uint64_t value)
        {
            value += 0x9e3779b97f4a7c15ULL;
            value = (value ^ (value >> 30)) * 0xbf58476d1ce4e5b9ULL;
            value = (value ^ (value >> 27)) * 0x94d049bb133111ebULL;
            return value ^ (value >> 31);
        }

        /** Uniform draws defined by this code, not by the standard library's distributions (whose
            algorithms differ between implementations), so a seed gives the same files everywhere. */
        class Draw
        {
        public:
            explicit Draw(std::uint64_t seed) : engine_(seed) {}

            /** Uniform in [low, high). */
            double real(double low, double high)
            {
                return low + (high - low) * static_cast<double>(engine_() >> 11) * 0x1.0p-53;
            }

            /** Uniform in [low, high]. */
            std::size_t count(std::size_t low, std::size_t high)
            {
                return low + static_cast<std::size_t>(engine_() % (high - low + 1));
            }

            bool chance(double probability) { return real(0.0, 1.0) < probability; }

            template <typename T>
            const T &pick(const std::vector<T> &values)
            {
                return values[count(0, values.size() - 1)];
            }

        private:
            std::mt19937_64 engine_;
        };

        /** To 1 / perUnit (the division makes it the double the decimal text reads back as). */
        double roundTo(double value, double perUnit)
        {
            const double rounded = std::round(value * perUnit) / perUnit;
            return rounded == 0.0 ? 0.0 : rounded;  // no "-0"
        }

        /** Millimetres. */
        double roundLength(double value)
        {
            return roundTo(value, 1000.0);
        }

        /** Milliradians inside [-pi, pi), so that the loader keeps the value bit for bit. */
        double roundYaw(double yaw)
        {
            const double rounded = roundLength(normalizeAngle(yaw));
            return rounded > 3.141 || rounded < -3.141 ? -3.141 : rounded;
        }

        Pose2 rounded(const Pose2 &pose)
        {
            return {roundLength(pose.x), roundLength(pose.y), roundYaw(pose.yaw)};
        }

        /** Poses every kSweepStep (and at both ends) along a constant-curvature motion of signed length. */
        void appendSweep(std::vector<Pose2> &poses, double curvature, double length)
        {
            const Pose2 from = poses.back();
            const int steps = std::max(1, static_cast<int>(std::ceil(std::abs(length) / kSweepStep)));
            for (int i = 1; i <= steps; ++i)
                poses.push_back(advanceAlongArc(from, curvature, length * i / steps));
        }

        /** A block with the pushing car's path and the regions that must stay free for it. */
        struct PlacedBlock
        {
            Block block;
            double pushLength{0.0};
            /** The carrying footprint along the push and the approach lane behind the block. */
            std::vector<OrientedBox> corridor;
            /** Where the approach lane begins: a car must be able to get here. */
            Pose2 approachEntry;
        };

        struct PlacedRobot
        {
            Robot robot;
            OrientedBox body;  ///< planning footprint at the start
            OrientedBox lane;  ///< the start footprint stretched kEntryLength forward
            Pose2 laneEnd;
        };

        class ScenarioBuilder
        {
        public:
            ScenarioBuilder(const ScenarioGeneratorSettings &settings, std::uint64_t seed)
                : settings_(settings), draw_(seed)
            {
                const PushingPhysics physics;
                car_ = Footprint::planning(physics.car);
                carrying_ = Footprint::carrying(settings.blockSize, physics.car);
                geometry_ = physics.car;
                minPushRadius_ = kPushRadiusFactor * physics.stableTurningRadius(settings.blockSize);
            }

            /** Draws the scenario's settings, then places everything, restarting the placement when a step
                runs out of attempts; a drawn combination that leaves no room (4 robots, 4 blocks and 4
                obstacles in 3 x 4 m) is drawn again, within the same ranges. */
            Scenario build(const std::string &name)
            {
                for (std::size_t draw = 0; draw < kSettingDraws; ++draw)
                {
                    drawSettings();
                    for (std::size_t attempt = 0; attempt < kScenarioAttempts; ++attempt)
                        if (placeAll())
                            return assemble(name);
                }
                std::ostringstream message;
                message << "scenario " << name << ": no placement of " << robotCount_ << " robots, " << blockCount_
                        << " blocks and " << obstacleCount_ << " obstacles in " << bounds_.width() << " x "
                        << bounds_.height() << " m satisfies the generator's rules after " << kScenarioAttempts
                        << " attempts (the last of " << kSettingDraws
                        << " draws of the settings); widen the workspace range or lower the counts or spacings";
                throw ScenarioGenerationError(message.str());
            }

        private:
            void drawSettings()
            {
                robotCount_ = draw_.count(settings_.robots.min, settings_.robots.max);
                blockCount_ = draw_.count(settings_.blocks.min, settings_.blocks.max);
                bounds_ = {0.0, 0.0, drawSide(settings_.width), drawSide(settings_.height)};
                scale_ = draw_.pick(settings_.scales);
                obstacleCount_ = draw_.count(settings_.obstacles.min, settings_.obstacles.max);
                format_ = draw_.pick(settings_.formats);
            }

            /** A side length on the kWorkspaceStep grid inside the range (the range itself if it holds none). */
            double drawSide(const LengthRange &range)
            {
                const double low = std::ceil(range.min / kWorkspaceStep - 1e-9);
                const double high = std::floor(range.max / kWorkspaceStep + 1e-9);
                if (high < low)
                    return roundLength(draw_.real(range.min, range.max));
                return kWorkspaceStep *
                       (low + static_cast<double>(draw_.count(0, static_cast<std::size_t>(high - low))));
            }

            bool placeAll()
            {
                robots_.clear();
                blocks_.clear();
                obstacles_.clear();
                for (std::size_t k = 0; k < robotCount_; ++k)
                    if (!placeRobot())
                        return false;
                for (std::size_t j = 0; j < blockCount_; ++j)
                    if (!placeBlock())
                        return false;
                for (std::size_t o = 0; o < obstacleCount_; ++o)
                    if (!placeObstacle())
                        return false;
                return reachable();
            }

            // ---- robots: on the border, facing in -------------------------------------------------

            bool placeRobot()
            {
                for (std::size_t attempt = 0; attempt < kRobotAttempts; ++attempt)
                {
                    PlacedRobot robot = drawRobot();
                    if (robotFits(robot))
                    {
                        robot.robot.name = "car" + std::to_string(robots_.size() + 1);
                        robots_.push_back(robot);
                        return true;
                    }
                }
                return false;
            }

            PlacedRobot drawRobot()
            {
                const double width = bounds_.width(), height = bounds_.height();
                double along = draw_.real(0.0, 2.0 * (width + height));
                Pose2 start;
                if (along < width)
                    start = {bounds_.minX + along, bounds_.minY, M_PI / 2.0};
                else if ((along -= width) < height)
                    start = {bounds_.maxX, bounds_.minY + along, M_PI};
                else if ((along -= height) < width)
                    start = {bounds_.maxX - along, bounds_.maxY, -M_PI / 2.0};
                else
                    start = {bounds_.minX, bounds_.maxY - (along - width), 0.0};
                // The paper's starts lie on a 0.5 m grid along the border; ours on a 0.1 m one.
                start = rounded({roundTo(start.x, 10.0), roundTo(start.y, 10.0), start.yaw});
                PlacedRobot robot;
                robot.robot.start = start;
                robot.body = car_.at(start);
                robot.lane = Footprint{car_.front + kEntryLength, car_.back, car_.halfWidth}.at(start);
                robot.laneEnd = offsetAlongHeading(start, kEntryLength);
                return robot;
            }

            bool robotFits(const PlacedRobot &robot) const
            {
                if (!insideArena(robot.lane))
                    return false;
                for (const PlacedRobot &other : robots_)
                    if (distanceXY(robot.robot.start, other.robot.start) < settings_.startSpacing ||
                        overlaps(inflate(robot.lane, kRobotClearance), other.body) ||
                        overlaps(inflate(other.lane, kRobotClearance), robot.body))
                        return false;
                return true;
            }

            // ---- blocks: goal first, then the push back from it to the start ----------------------

            bool placeBlock()
            {
                for (std::size_t attempt = 0; attempt < kBlockAttempts; ++attempt)
                {
                    PlacedBlock block;
                    if (drawBlock(block) && blockFits(block))
                    {
                        blocks_.push_back(std::move(block));
                        return true;
                    }
                }
                return false;
            }

            Pose2 drawGoal()
            {
                if (!blocks_.empty() && draw_.chance(settings_.closeGoalProbability))
                {
                    const Pose2 &near = draw_.pick(blocks_).block.goal;
                    const double distance =
                        draw_.real(settings_.goalSpacing + 0.01, settings_.goalSpacing + kCloseGoalBand);
                    const double direction = draw_.real(-M_PI, M_PI);
                    return {near.x + distance * std::cos(direction), near.y + distance * std::sin(direction),
                            draw_.real(-M_PI, M_PI)};
                }
                if (draw_.chance(kBorderGoalProbability))
                {
                    // A drop-off at the border, as the paper's: pushed outwards, give or take 40 degrees.
                    const double width = bounds_.width(), height = bounds_.height();
                    double along = draw_.real(0.0, 2.0 * (width + height));
                    const double inset = draw_.real(0.0, 0.3);
                    const double turn = draw_.real(-0.7, 0.7);
                    if (along < width)
                        return {bounds_.minX + along, bounds_.minY + inset, -M_PI / 2.0 + turn};
                    if ((along -= width) < height)
                        return {bounds_.maxX - inset, bounds_.minY + along, turn};
                    if ((along -= height) < width)
                        return {bounds_.maxX - along, bounds_.maxY - inset, M_PI / 2.0 + turn};
                    return {bounds_.minX + inset, bounds_.maxY - (along - width), M_PI + turn};
                }
                return {draw_.real(bounds_.minX, bounds_.maxX), draw_.real(bounds_.minY, bounds_.maxY),
                        draw_.real(-M_PI, M_PI)};
            }

            /** Goal, push path (final straight, arc, straight, traced backwards from the goal) and corridor. */
            bool drawBlock(PlacedBlock &placed)
            {
                const Pose2 goal = rounded(drawGoal());
                if (!bounds_.contains(goal.x, goal.y))
                    return false;
                const double length = draw_.real(settings_.pushLength.min, settings_.pushLength.max);
                const double finalStraight = draw_.real(kFinalStraight, std::max(kFinalStraight, 0.4 * length));
                const double arc = draw_.real(0.0, length - finalStraight);
                const double maxCurvature = std::min(1.0 / minPushRadius_, arc > 0.0 ? kMaxPushTurn / arc : 0.0);
                const double curvature = draw_.real(-maxCurvature, maxCurvature);

                std::vector<Pose2> path{geometry_.contactPose(goal, settings_.blockSize)};
                appendSweep(path, 0.0, -finalStraight);
                appendSweep(path, curvature, -arc);
                appendSweep(path, 0.0, -(length - finalStraight - arc));
                const Pose2 start = rounded(geometry_.blockOnBumper(path.back(), settings_.blockSize));
                if (!bounds_.contains(start.x, start.y))
                    return false;

                placed.block.start = start;
                placed.block.goal = goal;
                placed.block.size = settings_.blockSize;
                placed.pushLength = length;
                for (const Pose2 &pose : path)
                    placed.corridor.push_back(carrying_.at(pose));
                const Pose2 standoff = geometry_.standoffPose(start, settings_.blockSize);
                const double laneLength = 0.5 + kApproachRoom;  // the planner's final approach and room behind it
                placed.corridor.push_back(Footprint{car_.front, car_.back + laneLength, car_.halfWidth}.at(standoff));
                placed.approachEntry = offsetAlongHeading(standoff, -laneLength);
                return true;
            }

            OrientedBox square(const Pose2 &centre, double clearance) const
            {
                return OrientedBox::square(centre, settings_.blockSize + 2.0 * clearance);
            }

            bool blockFits(const PlacedBlock &placed) const
            {
                const Block &block = placed.block;
                for (const PlacedBlock &other : blocks_)
                {
                    const Block &o = other.block;
                    if (distanceXY(block.goal, o.goal) < settings_.goalSpacing ||
                        distanceXY(block.start, o.start) < settings_.blockSpacing ||
                        distanceXY(block.start, o.goal) < settings_.blockSpacing ||
                        distanceXY(block.goal, o.start) < settings_.blockSpacing)
                        return false;
                    for (const OrientedBox &box : placed.corridor)
                        if (overlaps(box, square(o.start, kBlockClearance)) ||
                            overlaps(box, square(o.goal, kBlockClearance)))
                            return false;
                    for (const OrientedBox &box : other.corridor)
                        if (overlaps(box, square(block.start, kBlockClearance)) ||
                            overlaps(box, square(block.goal, kBlockClearance)))
                            return false;
                }
                for (const OrientedBox &box : placed.corridor)
                {
                    if (!insideArena(box))
                        return false;
                    for (const PlacedRobot &robot : robots_)
                        if (overlaps(box, inflate(robot.body, kRobotClearance)))
                            return false;
                }
                for (const PlacedRobot &robot : robots_)
                    if (overlaps(robot.lane, square(block.start, kBlockClearance)) ||
                        overlaps(robot.lane, square(block.goal, kBlockClearance)))
                        return false;
                return true;
            }

            // ---- obstacles: boxes clear of every corridor, lane and block -------------------------

            bool placeObstacle()
            {
                for (std::size_t attempt = 0; attempt < kObstacleAttempts; ++attempt)
                {
                    const double length = roundTo(draw_.real(0.3, 1.2), 100.0);
                    const double width = roundTo(draw_.real(0.2, 0.5), 100.0);
                    const OrientedBox box{roundLength(draw_.real(bounds_.minX, bounds_.maxX)),
                                          roundLength(draw_.real(bounds_.minY, bounds_.maxY)),
                                          roundYaw(draw_.real(-M_PI, M_PI)), 0.5 * length, 0.5 * width};
                    if (obstacleFits(box))
                    {
                        obstacles_.push_back(box);
                        return true;
                    }
                }
                return false;
            }

            bool obstacleFits(const OrientedBox &box) const
            {
                if (!insideBounds(box, bounds_, 0.0))
                    return false;
                const OrientedBox grown = inflate(box, kObstacleClearance);
                for (const OrientedBox &other : obstacles_)
                    if (overlaps(grown, other))
                        return false;
                for (const PlacedRobot &robot : robots_)
                    if (overlaps(grown, robot.lane))
                        return false;
                for (const PlacedBlock &block : blocks_)
                {
                    if (overlaps(grown, square(block.block.start, 0.0)) ||
                        overlaps(grown, square(block.block.goal, 0.0)))
                        return false;
                    for (const OrientedBox &corridor : block.corridor)
                        if (overlaps(grown, corridor))
                            return false;
                }
                return true;
            }

            /** Every block's approach lane entry is reachable by a forward-only car of the free turning
                radius from every robot's start, and (for later rounds, reverse allowed) from where each
                delivering car releases its block; other robots, every block start and goal, and the
                obstacles in the way (CarReachability, the generator's own solver). */
            bool reachable() const
            {
                const double radius = turningRadius(geometry_.wheelbase, kPaperFreeSteeringLimit);
                std::vector<Pose2> entries;
                for (const PlacedBlock &block : blocks_)
                    entries.push_back(block.approachEntry);
                for (std::size_t k = 0; k < robots_.size(); ++k)
                {
                    std::vector<OrientedBox> boxes = blockedBy(-1);
                    for (std::size_t i = 0; i < robots_.size(); ++i)
                        if (i != k)
                            boxes.push_back(robots_[i].body);
                    const detail::CarReachability search(bounds_, scenarioArenaMargin(), car_, radius, boxes);
                    for (const bool reached :
                         search.reachable(robots_[k].robot.start, entries, false, kReachPosition, kReachHeading))
                        if (!reached)
                            return false;
                }
                if (blocks_.size() <= robots_.size())
                    return true;
                for (std::size_t j = 0; j < blocks_.size(); ++j)
                {
                    const detail::CarReachability search(bounds_, scenarioArenaMargin(), car_, radius,
                                                         blockedBy(static_cast<int>(j)));
                    const Pose2 released =
                        offsetAlongHeading(geometry_.contactPose(blocks_[j].block.goal, settings_.blockSize), -0.1);
                    std::vector<Pose2> others = entries;
                    others.erase(others.begin() + static_cast<std::ptrdiff_t>(j));
                    for (const bool reached : search.reachable(released, others, true, kReachPosition, kReachHeading))
                        if (!reached)
                            return false;
                }
                return true;
            }

            /** The obstacles and every block start and goal, but block \e except's goal. */
            std::vector<OrientedBox> blockedBy(int except) const
            {
                std::vector<OrientedBox> boxes = obstacles_;
                for (std::size_t j = 0; j < blocks_.size(); ++j)
                {
                    boxes.push_back(square(blocks_[j].block.start, 0.0));
                    if (static_cast<int>(j) != except)
                        boxes.push_back(square(blocks_[j].block.goal, 0.0));
                }
                return boxes;
            }

            // ---- helpers and the result ------------------------------------------------------------

            static double scenarioArenaMargin() { return kDefaultArenaMargin; }

            bool insideArena(const OrientedBox &box) const
            {
                return insideBounds(box, bounds_, scenarioArenaMargin() - kWallClearance);
            }

            static OrientedBox inflate(const OrientedBox &box, double margin)
            {
                return {box.centerX, box.centerY, box.yaw, box.halfLength + margin, box.halfWidth + margin};
            }

            /** Format A's assignment: blocks to robots (at most ceil(m / n) each, in block order) minimising
                the longest robot's drive plus push distance, then the sum. */
            std::vector<std::vector<int>> assignment() const
            {
                const std::size_t n = robots_.size(), m = blocks_.size();
                const std::size_t capacity = (m + n - 1) / n;
                std::vector<std::vector<int>> best, current(n);
                double bestWorst = std::numeric_limits<double>::infinity(), bestSum = bestWorst;
                const auto cost = [&](std::size_t k)
                {
                    double total = 0.0;
                    Pose2 at = robots_[k].robot.start;
                    for (const int j : current[k])
                    {
                        total += distanceXY(at, blocks_[j].block.start) + blocks_[j].pushLength;
                        at = blocks_[j].block.goal;
                    }
                    return total;
                };
                std::function<void(std::size_t)> assign = [&](std::size_t j)
                {
                    if (j == m)
                    {
                        double worst = 0.0, sum = 0.0;
                        for (std::size_t k = 0; k < n; ++k)
                        {
                            worst = std::max(worst, cost(k));
                            sum += cost(k);
                        }
                        if (worst < bestWorst - 1e-9 || (worst < bestWorst + 1e-9 && sum < bestSum - 1e-9))
                        {
                            bestWorst = worst;
                            bestSum = sum;
                            best = current;
                        }
                        return;
                    }
                    for (std::size_t k = 0; k < n; ++k)
                        if (current[k].size() < capacity)
                        {
                            current[k].push_back(static_cast<int>(j));
                            assign(j + 1);
                            current[k].pop_back();
                        }
                };
                assign(0);
                return best;
            }

            Scenario assemble(const std::string &name) const
            {
                Scenario scenario;
                scenario.name = name;
                scenario.bounds = bounds_;
                scenario.scale = scale_;
                scenario.randomness = settings_.randomness;
                scenario.format = format_;
                for (const PlacedRobot &robot : robots_)
                    scenario.robots.push_back(robot.robot);
                scenario.boxObstacles = obstacles_;
                if (format_ == ScenarioFormat::PerCarWaypoints)
                {
                    // Format A numbers the blocks in car order (block1 is car1's first).
                    const std::vector<std::vector<int>> byRobot = assignment();
                    std::vector<std::vector<int>> renumbered;
                    for (const std::vector<int> &list : byRobot)
                    {
                        renumbered.emplace_back();
                        for (const int j : list)
                        {
                            renumbered.back().push_back(static_cast<int>(scenario.blocks.size()));
                            scenario.blocks.push_back(blocks_[j].block);
                            scenario.blocks.back().name = "block" + std::to_string(scenario.blocks.size());
                        }
                    }
                    scenario.givenAssignment = renumbered;
                }
                else
                    for (const PlacedBlock &block : blocks_)
                    {
                        scenario.blocks.push_back(block.block);
                        scenario.blocks.back().name = "task" + std::to_string(scenario.blocks.size());
                    }
                return scenario;
            }

            const ScenarioGeneratorSettings &settings_;
            Draw draw_;
            Footprint car_;
            Footprint carrying_;
            CarGeometry geometry_;
            double minPushRadius_{0.0};

            std::size_t robotCount_{0}, blockCount_{0}, obstacleCount_{0};
            WorkspaceBounds bounds_;
            double scale_{2.0};
            ScenarioFormat format_{ScenarioFormat::CarsAndTasks};

            std::vector<PlacedRobot> robots_;
            std::vector<PlacedBlock> blocks_;
            std::vector<OrientedBox> obstacles_;
        };

        std::string rangeProblem(const char *what, double min, double max, double floor, double ceiling)
        {
            std::ostringstream out;
            if (!(min <= max))
                out << what << ": the range " << min << "-" << max << " is upside down";
            else if (min < floor || max > ceiling)
                out << what << ": " << min << "-" << max << " lies outside the generator's " << floor << "-" << ceiling;
            return out.str();
        }
    }  // namespace

    std::string ScenarioGeneratorSettings::problem() const
    {
        for (const std::string &problem :
             {rangeProblem("robots", robots.min, robots.max, 1, 8),
              rangeProblem("blocks", blocks.min, blocks.max, 1, 8),
              rangeProblem("width", width.min, width.max, 2.0, 20.0),
              rangeProblem("height", height.min, height.max, 2.0, 20.0),
              rangeProblem("obstacles", obstacles.min, obstacles.max, 0, 20),
              rangeProblem("push length", pushLength.min, pushLength.max, 1.0, 6.0),
              rangeProblem("goal spacing", goalSpacing, goalSpacing, 0.8, 5.0),
              rangeProblem("block spacing", blockSpacing, blockSpacing, 0.8, 5.0),
              rangeProblem("start spacing", startSpacing, startSpacing, 0.7, 5.0),
              rangeProblem("close-goal probability", closeGoalProbability, closeGoalProbability, 0.0, 1.0),
              rangeProblem("block size", blockSize, blockSize, 0.05, 0.3)})
            if (!problem.empty())
                return problem;
        if (scales.empty())
            return "scales: none given";
        for (const double scale : scales)
            if (!(scale >= 1.0 && scale <= 8.0))
                return "scales: " + std::to_string(scale) + " lies outside 1-8";
        if (formats.empty())
            return "formats: none given";
        for (const ScenarioFormat format : formats)
            if (format == ScenarioFormat::Unspecified)
                return "formats: only A (per-car waypoints) and B (cars + tasks) can be written";
        return "";
    }

    ScenarioGenerator::ScenarioGenerator(ScenarioGeneratorSettings settings) : settings_(std::move(settings))
    {
        if (const std::string problem = settings_.problem(); !problem.empty())
            throw std::invalid_argument("scenario generator: " + problem);
    }

    Scenario ScenarioGenerator::generate(std::uint64_t seed, std::size_t index) const
    {
        ScenarioBuilder builder(settings_, splitMix64(splitMix64(seed) ^ static_cast<std::uint64_t>(index)));
        return builder.build(scenarioName(seed, index));
    }

    std::vector<Scenario> ScenarioGenerator::generateSet(std::uint64_t seed, std::size_t count) const
    {
        std::vector<Scenario> scenarios;
        scenarios.reserve(count);
        for (std::size_t index = 0; index < count; ++index)
            scenarios.push_back(generate(seed, index));
        return scenarios;
    }

    std::string ScenarioGenerator::scenarioName(std::uint64_t seed, std::size_t index)
    {
        char digits[32];
        std::snprintf(digits, sizeof digits, "%04zu", index);
        return "gen" + std::to_string(seed) + "_" + digits;
    }

    std::string ScenarioGenerator::rules()
    {
        std::ostringstream out;
        out << "Placement rules (car = MuSHR planning footprint 0.50 x 0.35 m; arena = workspace + "
            << kDefaultArenaMargin << " m):\n"
            << "- robots start on the workspace border facing straight in, at least the start spacing apart, each\n"
            << "  with a free lane " << kEntryLength << " m long ahead of it;\n"
            << "- a block is pushed "
            << "along a forward path the car can follow: a straight, one arc of radius\n"
            << "  >= " << kPushRadiusFactor
            << " x the stable-pushing radius (total turn <= 90 deg), and a final straight >= " << kFinalStraight
            << " m;\n"
            << "  yaws anywhere; " << 100.0 * kBorderGoalProbability
            << "% of goals are drop-offs at the border, pushed outwards (as the paper's);\n"
            << "- behind every block start, a straight approach lane (the planner's 0.5 m final approach plus "
            << kApproachRoom << " m) is free;\n"
            << "- goals are at least the goal spacing apart; starts, and a start and another block's goal, at least\n"
            << "  the block spacing;\n"
            << "- no push corridor (carrying footprint along the push) or approach lane touches another block's start\n"
            << "  or goal (+" << kBlockClearance << " m) or a robot's start (+" << kRobotClearance
            << " m), so the blocks can be delivered in any order;\n"
            << "- every footprint stays " << kWallClearance << " m inside the arena; box obstacles lie inside the "
            << "workspace,\n"
            << "  " << kObstacleClearance << " m clear of every corridor, lane, block and other obstacle;\n"
            << "- every approach lane's entry is reachable (within " << kReachPosition << " m, " << kReachHeading
            << " rad) by a forward-only car at the\n"
            << "  free steering limit from every robot start, and, when blocks outnumber robots, from where each\n"
            << "  delivered block is released (reverse allowed), past the obstacles, the other robots and every\n"
            << "  block start and goal (the generator's own lattice search).\n";
        return out.str();
    }
}  // namespace ompl_pushr
