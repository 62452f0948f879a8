#ifndef OMPL_PUSHR_IO_PLAN_JSON_H
#define OMPL_PUSHR_IO_PLAN_JSON_H

#include <string>

#include <nlohmann/json.hpp>

#include "ompl_pushr/multirobot/MultiRobotProblem.h"
#include "ompl_pushr/plan/Plan.h"

namespace ompl_pushr
{
    /** \brief The plan file's "format" value; readPlanJson() accepts nothing else. */
    constexpr const char *kPlanJsonFormat = "ompl_pushr.plan";
    /** \brief The plan file's "version"; readers reject newer ones. */
    constexpr int kPlanJsonVersion = 2;

    /** \brief A trajectory as [{"t", "x", "y", "yaw", "direction", "phase"}, ...] (seconds, metres,
        radians; direction "forward" | "reverse" | "stopped", phase "approach" | "push" | "backoff" |
        "wait"). */
    nlohmann::json toJson(const Trajectory &trajectory);

    /** \brief A multi-robot problem: environment (bounds, bounds policy and margin, box and circle
        obstacles), robots (wheelbase, max steering, reverse, footprint), starts, goals, speed, step
        duration and goal tolerances. */
    nlohmann::json toJson(const MultiRobotProblem &problem);

    /** \brief The whole plan: format and version, scenario, status and message, timings, makespan,
        validation result, "assignment" {source, rounds, blocks_of_robot}, per-robot trajectories and
        the segments (kind, round, start time, duration, planner, problem). Non-finite numbers are
        written as null. */
    nlohmann::json toJson(const Plan &plan);

    /** \brief The inverse of toJson(const Plan &); throws InputError naming \e sourceName and the key
        path ("segments[2].problem.robots[0].footprint") of the first malformed or missing value. */
    Plan planFromJson(const nlohmann::json &json, const std::string &sourceName);

    /** \brief Writes the plan as indented JSON through AtomicFileWriter: a failure leaves no file. */
    void writePlanJson(const std::string &path, const Plan &plan);

    /** \brief Reads a plan file; throws InputError if it cannot be read or is not a plan. */
    Plan readPlanJson(const std::string &path);
}  // namespace ompl_pushr

#endif
