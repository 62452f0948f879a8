#ifndef OMPL_PUSHR_PIPELINE_SCENARIO_FEASIBILITY_H
#define OMPL_PUSHR_PIPELINE_SCENARIO_FEASIBILITY_H

#include <optional>
#include <string>

#include "ompl_pushr/scenario/Scenario.h"

namespace ompl_pushr
{
    /** \brief Why no team of pushing cars can solve the scenario, found before any search, or nothing:
        a block whose start leaves no room for a car behind it or whose goal leaves none for the car that
        delivers it (arena edge or obstacle, named), a block goal on an obstacle, two goals that overlap, or
        blocks that must each be delivered before the other (PushOrder::findCycle). Everything reported is
        a fact of the geometry, independent of the assignment and of any search. */
    std::optional<std::string> findInfeasibility(const Scenario &scenario);
}  // namespace ompl_pushr

#endif
