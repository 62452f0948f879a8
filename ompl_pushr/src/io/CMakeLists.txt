# File formats and their errors: the only library besides the CLI that reads or writes files.
ompl_pushr_add_library(io
    INCLUDE_DIR ${OMPL_PUSHR_CORE_INCLUDE_DIR}
    SOURCES
        InputError.cpp
        InputFile.cpp
        OutputTarget.cpp
        AtomicFileWriter.cpp
        ScenarioLoader.cpp
        ScenarioJson.cpp
        ScenarioSummary.cpp
        ScenarioYaml.cpp
        PlanJson.cpp
        PlanSvg.cpp
        EcbsTaFormat.cpp
        ClcbsInstanceFormat.cpp
        MPCParametersYaml.cpp
        detail/YamlReading.cpp
        detail/TemporaryRegistry.cpp
    DEPENDS
        ompl_pushr::plan ompl_pushr::assignment ompl_pushr::multirobot ompl_pushr::control yaml-cpp nlohmann_json::nlohmann_json)
