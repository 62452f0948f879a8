#ifndef OMPL_PUSHR_TESTS_SUPPORT_TEST_DATA_H
#define OMPL_PUSHR_TESTS_SUPPORT_TEST_DATA_H

// Where the tests find the data the repository bundles. Paths come from the CMake-defined source
// folder, never from the working directory, so ctest passes from any folder.
#include <string>

namespace ompl_pushr::test
{
    /** \brief The repository's root folder. */
    inline std::string sourceDir()
    {
        return OMPL_PUSHR_SOURCE_DIR;
    }

    /** \brief One of the paper's eight scenarios bundled in data/scenarios ("ex3" -> .../ex3.yaml). */
    inline std::string scenarioFile(const std::string &stem)
    {
        return sourceDir() + "/data/scenarios/" + stem + ".yaml";
    }

    /** \brief The bundled CL-CBS benchmark instances (APRIL-ZJU/CL-CBS), without a trailing slash. */
    inline std::string clcbsInstanceDir()
    {
        return sourceDir() + "/benchmarks/data/clcbs";
    }

    /** \brief The bundled ECBS-TA instances (converted from libMultiRobotPlanning), with a trailing slash. */
    inline std::string ecbsTaInstanceDir()
    {
        return sourceDir() + "/benchmarks/data/ecbs_ta/";
    }
}  // namespace ompl_pushr::test

#endif
