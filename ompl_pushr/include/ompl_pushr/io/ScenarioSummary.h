#ifndef OMPL_PUSHR_IO_SCENARIO_SUMMARY_H
#define OMPL_PUSHR_IO_SCENARIO_SUMMARY_H

#include <string>
#include <vector>

#include "ompl_pushr/scenario/Scenario.h"

namespace ompl_pushr
{
    /** \brief A one-screen, human-readable description of a scenario (what `pushr validate` prints):
        name, format, bounds, scale, robots, blocks start -> goal, obstacles, the given assignment and
        the loader's \e warnings. Ends with a newline. */
    std::string formatScenarioSummary(const Scenario &scenario, const std::vector<std::string> &warnings = {});
}  // namespace ompl_pushr

#endif
