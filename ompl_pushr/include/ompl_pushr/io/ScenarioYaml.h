#ifndef OMPL_PUSHR_IO_SCENARIO_YAML_H
#define OMPL_PUSHR_IO_SCENARIO_YAML_H

#include <string>

#include "ompl_pushr/scenario/Scenario.h"

namespace ompl_pushr
{
    /** \brief The scenario as a PuSHR scenario file (the loader's formats, ScenarioLoader.h) that
        loadScenario() reads back to the same values, bit for bit: numbers are written in their shortest
        exact decimal form. The format is the scenario's own: format A (`carK: {start, waypoints}`, from
        Scenario::givenAssignment) or B (`carK: [x, y, yaw]`, `taskJ: [start, goal]`; also for an
        unspecified format). Keys the loader defaults (block_size 0.1, arena_margin, physics) are written only
        when they differ from the default. \e comment is written first, each line prefixed with "# ".
        Throws std::invalid_argument if the file format cannot hold the scenario: format A without a given
        assignment (or one that does not list every block once, in order), or blocks of different sizes. */
    std::string formatScenarioYaml(const Scenario &scenario, const std::string &comment = "");
}  // namespace ompl_pushr

#endif
