#ifndef OMPL_PUSHR_IO_CLCBS_INSTANCE_FORMAT_H
#define OMPL_PUSHR_IO_CLCBS_INSTANCE_FORMAT_H

#include <optional>
#include <string>
#include <vector>

#include "ompl_pushr/multirobot/CLCBSParameters.h"
#include "ompl_pushr/multirobot/MultiRobotProblem.h"

namespace ompl_pushr
{
    /** \brief The original CL-CBS benchmark's car (APRIL-ZJU/CL-CBS src/config.yaml) in our terms.

        The original has no wheelbase, speed or clock: a car is a turning radius r = 3 m and a
        heading change per arc step deltat = 0.706 rad, so every primitive covers r * deltat =
        2.118 m and takes one time index. We map that onto a RobotModel and a MultiRobotProblem by
        - wheelbase 2 m (any value works; only the radius matters) and steering atan(2 / 3), so the
          minimum turning radius is 3 m;
        - one step = one second: stepDuration 1 s and speed 2.118 m/s, so a time index of the
          original is our time in seconds, and its makespan and flowtime (step counts * 2.118) are
          our seconds * speed;
        - footprint LF 2 m ahead of the rear axle, LB 1 m behind, width 2 m (no inflation: the
          original's 1.1 scale only applies with PRCISE_COLLISION, which it leaves undefined);
        - point obstacles as discs of radius 0.8 m (the original tests the point against the
          footprint grown by 0.8 m as a rectangle, slightly more conservative at the corners);
        - reverse allowed (six primitives); the search parameters (penalties turning 1.5, reversing
          2.0, change of direction 2.0, constraints lasting 2 steps, batches of 10) are
          CLCBSParameters::originalBenchmark();
        - only the reference point must stay in the map, [0, W] x [0, H] (BoundsPolicy::ReferencePointOnly).

        Yaw: the files' yaw is clockwise-positive (the original rotates by -yaw), so a file yaw
        psi is our counter-clockwise yaw -psi, normalised to [-pi, pi). */
    struct ClcbsOriginalCar
    {
        static constexpr double kTurningRadius = 3.0;       ///< m
        static constexpr double kArcStepAngle = 0.706;      ///< rad of heading change per arc step
        static constexpr double kStepLength = 3.0 * 0.706;  ///< m per primitive (2.118)
        static constexpr double kWheelbase = 2.0;           ///< m, our choice
        static constexpr double kStepDuration = 1.0;        ///< s per primitive, our choice
        static constexpr double kFront = 2.0;               ///< m, LF
        static constexpr double kBack = 1.0;                ///< m, LB
        static constexpr double kWidth = 2.0;               ///< m, carWidth
        static constexpr double kObstacleRadius = 0.8;      ///< m, obsRadius

        /** \brief The RobotModel of the original's car. */
        static RobotModel robotModel();
    };

    /** \brief The two conventions of the CL-CBS instance format in use.

        CSDO (Yang et al., "CSDO: Enhancing Efficiency and Success in Large-Scale Multi-Vehicle
        Trajectory Planning", RA-L 2024; YangSVM/CSDOTrajectoryPlanning) keeps CL-CBS's car and schema
        but gives every obstacle its own radius and measures yaw counter-clockwise. */
    enum class ClcbsFormat
    {
        Auto,   ///< detect from the file (see readClcbsInstance())
        Clcbs,  ///< APRIL-ZJU/CL-CBS: obstacles `[x, y]` of radius 0.8, yaw clockwise-positive
        Csdo    ///< CSDO: obstacles `[x, y, r]`, yaw counter-clockwise-positive (ours)
    };

    /** \brief "auto", "clcbs" or "csdo". */
    const char *toString(ClcbsFormat format);

    /** \brief The format named "auto", "clcbs" or "csdo"; std::nullopt for any other name. */
    std::optional<ClcbsFormat> parseClcbsFormat(const std::string &name);

    /** \brief One CL-CBS benchmark instance, ready to plan. */
    struct ClcbsInstance
    {
        std::string path;                        ///< the file it was read from
        ClcbsFormat format{ClcbsFormat::Clcbs};  ///< the convention it was read in (never Auto)
        double width{0.0};                       ///< map dimensions, m
        double height{0.0};
        std::vector<std::string> agentNames;  ///< as in the file, in robot order
        MultiRobotProblem problem;            ///< the original's car for every agent
        /** \brief CLCBSParameters::originalBenchmark(): the original's penalties, constraint duration
            and batch size. */
        CLCBSParameters parameters;
    };

    /** \brief The original's statistics block for a solution: cost as our search reports it,
        makespan and flowtime in the original's units (step counts * 2.118), runtime in seconds. */
    struct ClcbsStatistics
    {
        double cost{0.0};
        double makespan{0.0};
        double flowtime{0.0};
        double runtime{0.0};
    };

    /** \brief Reads a CL-CBS benchmark instance: `map: {dimensions: [W, H], obstacles: [[x, y], ...]}`
        ([-1, -1] entries are placeholders and skipped) and `agents: [{name, start: [x, y, yaw],
        goal: [x, y, yaw]}]`, yaw clockwise-positive; or a CSDO instance, the same with obstacles
        `[x, y, r]` and yaw counter-clockwise-positive. With ClcbsFormat::Auto the obstacles decide:
        three numbers each is CSDO, two is CL-CBS, and a map without any obstacle entry is CSDO's (the
        CL-CBS generator always writes a [-1, -1] placeholder). Throws InputError naming the file, the
        key and the value on anything malformed: unknown keys, non-numbers, NaN, obstacles of mixed
        or wrong arity, a radius that is not positive, no agents, duplicate names, a start or goal
        outside the map.

        The original's config.yaml loader reads penaltyReversing and penaltyCOD from the
        penaltyTurning key (so it actually ran with 1.5 for all three); we use the values the file
        states (2.0 and 2.0). */
    ClcbsInstance readClcbsInstance(const std::string &path, ClcbsFormat format = ClcbsFormat::Auto);

    /** \brief The time at which each robot reaches its final pose for good: the first point after
        which the trajectory no longer moves (0 for an empty trajectory). */
    std::vector<double> arrivalTimes(const std::vector<Trajectory> &trajectories);

    /** \brief The statistics the original would print for \e solution of \e instance. */
    ClcbsStatistics clcbsStatistics(const ClcbsInstance &instance, const MultiRobotSolution &solution);

    /** \brief Writes \e solution in the original's output schema, atomically:
        `statistics: {cost, makespan, flowtime, runtime}` and `schedule: {agentK: [{x, y, yaw, t}, ...]}`,
        yaw in the instance file's convention, t the integer step index, each agent's schedule ending when it
        arrives (as the original's do). Throws std::runtime_error if the file cannot be written. */
    void writeClcbsSolution(const std::string &path, const ClcbsInstance &instance, const MultiRobotSolution &solution);
}  // namespace ompl_pushr

#endif
