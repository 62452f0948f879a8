// Placeholder until the scenario loader lands (issue: foundation); replaced by the scenario helper.
#include <iostream>

#include "CliSupport.h"
#include "Commands.h"

namespace ompl_pushr::cli
{
    int runValidate(const std::vector<std::string> &arguments)
    {
        (void)arguments;
        std::cerr << "pushr validate: not built yet\n";
        return kExitInternalError;
    }
}  // namespace ompl_pushr::cli
