#ifndef OMPL_PUSHR_SCENARIO_SCENARIO_H
#define OMPL_PUSHR_SCENARIO_SCENARIO_H

#include <optional>
#include <string>
#include <vector>

#include "ompl_pushr/state_spaces/Pose2.h"
#include "ompl_pushr/state_spaces/PushingPhysics.h"
#include "ompl_pushr/validity/Environment.h"

namespace ompl_pushr
{
    /** \brief A block to rearrange. The yaw of each pose is the pushing direction there (format A/B):
        the heading the pushing car has when it meets the block, and when it leaves it at the goal. */
    struct Block
    {
        Pose2 start;
        Pose2 goal;
        double size{0.1};  ///< side of the square block, metres
        std::string name;  ///< "task2" (format B) or "block3" (format A, numbered in car order)
    };

    /** \brief A block counts as delivered when its centre is this close to its goal, metres (the paper's
        success criterion, Sec. V-A). */
    constexpr double kBlockGoalTolerance = 0.1;

    /** \brief Whether a block already starts on its goal: it counts as delivered and needs no robot. */
    inline bool isAtGoal(const Block &block, double tolerance = kBlockGoalTolerance)
    {
        return distanceXY(block.start, block.goal) <= tolerance;
    }

    /** \brief A robot of the team and where it starts. */
    struct Robot
    {
        std::string name;  ///< "car1", "car2", ... as in the file
        Pose2 start;
    };

    /** \brief Uniform start perturbation: each robot's start is moved by up to (dx, dy, dyaw). */
    struct StartPerturbation
    {
        double dx{0.0};
        double dy{0.0};
        double dyaw{0.0};
    };

    /** \brief The file format a scenario was read from (docs/original-pushr.md §2). */
    enum class ScenarioFormat
    {
        Unspecified,      ///< built in code
        PerCarWaypoints,  ///< format A: carK: {start, waypoints}; gives an assignment
        CarsAndTasks      ///< format B: carK: [x, y, yaw] and taskJ: [start, goal]
    };

    /** \brief "A (per-car waypoints)", "B (cars + tasks)" or "unspecified". */
    inline const char *formatName(ScenarioFormat format)
    {
        switch (format)
        {
            case ScenarioFormat::PerCarWaypoints:
                return "A (per-car waypoints)";
            case ScenarioFormat::CarsAndTasks:
                return "B (cars + tasks)";
            default:
                return "unspecified";
        }
    }

    /** \brief The default arena margin, metres: the paper's scenarios start cars on the workspace border
        and deliver blocks to its corners, which needs up to half a car (0.45 m with the padding) beyond it. */
    constexpr double kDefaultArenaMargin = 0.5;

    /** \brief A PuSHR rearrangement problem, independent of the file format it came from. Values are
        validated by the loaders: poses lie inside the bounds and yaws are normalised to [-pi, pi). */
    struct Scenario
    {
        std::string name;        ///< file stem, e.g. "ex3"
        std::string sourcePath;  ///< the file it was read from, for messages
        WorkspaceBounds bounds;
        std::vector<Robot> robots;
        std::vector<Block> blocks;
        std::vector<OrientedBox> boxObstacles;  ///< static obstacles (optional in the files)
        std::vector<Circle> circleObstacles;    ///< static obstacles (optional in the files)
        /** \brief Format A's manual assignment: for each robot, the blocks it pushes, in order. */
        std::optional<std::vector<std::vector<int>>> givenAssignment;
        /** \brief Grid cells per metre for ECBS-TA and time steps per second for CL-CBS (the original's
            double use of one number, docs/original-pushr.md §2). */
        double scale{2.0};
        StartPerturbation randomness;
        ScenarioFormat format{ScenarioFormat::Unspecified};
        /** \brief The car and the contact everything is planned, controlled, checked and simulated with
            (optional scenario keys `physics: {bumper_friction, floor_friction, support}`). */
        PushingPhysics physics;
        /** \brief How far the arena's walls stand outside the workspace rectangle, metres (optional key
            `arena_margin`). Blocks and starts are defined in the workspace, but the paper's drop-off goals put
            half a car beyond its edge (docs/original-pushr.md §2.2); cars must stay inside the arena, and the
            simulator's walls are its edges. */
        double arenaMargin{kDefaultArenaMargin};

        std::size_t robotCount() const { return robots.size(); }
        std::size_t blockCount() const { return blocks.size(); }

        /** \brief The arena (the workspace grown by arenaMargin, in which every footprint must stay) and the
            static obstacles, without the blocks (which move). */
        Environment staticEnvironment() const
        {
            Environment environment;
            environment.bounds = bounds;
            environment.boundsPolicy = BoundsPolicy::FootprintInside;
            environment.boundsMargin = arenaMargin;
            environment.boxObstacles = boxObstacles;
            environment.circleObstacles = circleObstacles;
            return environment;
        }
    };
}  // namespace ompl_pushr

#endif
