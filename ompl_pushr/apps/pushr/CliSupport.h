#ifndef OMPL_PUSHR_APPS_PUSHR_CLI_SUPPORT_H
#define OMPL_PUSHR_APPS_PUSHR_CLI_SUPPORT_H

#include <string>

namespace ompl_pushr::cli
{
    /** \brief The folder with the bundled scenarios: $OMPL_PUSHR_DATA_DIR, else the source tree's
        data/scenarios, else the installed share/ompl_pushr/scenarios. */
    std::string bundledScenarioDir();
}  // namespace ompl_pushr::cli

#endif
