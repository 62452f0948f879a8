#ifndef OMPL_PUSHR_IO_SCENARIO_JSON_H
#define OMPL_PUSHR_IO_SCENARIO_JSON_H

#include <nlohmann/json.hpp>

#include "ompl_pushr/io/InputError.h"
#include "ompl_pushr/scenario/Scenario.h"

namespace ompl_pushr
{
    /** \brief {"x": .., "y": .., "yaw": ..}; shared by every subcommand that prints poses. */
    nlohmann::json toJson(const Pose2 &pose);

    /** \brief {"min_x", "min_y", "max_x", "max_y"} in metres. */
    nlohmann::json toJson(const WorkspaceBounds &bounds);

    /** \brief The whole scenario: name, source, format ("A", "B" or "unspecified"), bounds, scale,
        randomness, block size, robots, blocks, obstacles and "given_assignment" (lists of block
        indices per robot, or null when ECBS-TA must assign). */
    nlohmann::json toJson(const Scenario &scenario);

    /** \brief {"bumper_friction", "floor_friction", "support", "block_size", "stable_push_steering_rad"}: the
        contact model and the stable-pushing limit it gives a block of side \e blockSize. */
    nlohmann::json toJson(const PushingPhysics &physics, double blockSize);

    /** \brief {"message", "file", "key", "problem", "value"} of an input error. */
    nlohmann::json toJson(const InputError &error);
}  // namespace ompl_pushr

#endif
