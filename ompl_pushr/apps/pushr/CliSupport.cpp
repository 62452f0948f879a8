#include "CliSupport.h"

#include <cstdlib>
#include <filesystem>

namespace ompl_pushr::cli
{
    std::string bundledScenarioDir()
    {
        if (const char *fromEnvironment = std::getenv("OMPL_PUSHR_DATA_DIR"))
            return std::string(fromEnvironment) + "/scenarios";
        if (std::filesystem::is_directory(OMPL_PUSHR_SOURCE_DATA_DIR "/scenarios"))
            return OMPL_PUSHR_SOURCE_DATA_DIR "/scenarios";
        return OMPL_PUSHR_INSTALLED_DATA_DIR "/scenarios";
    }
}  // namespace ompl_pushr::cli
