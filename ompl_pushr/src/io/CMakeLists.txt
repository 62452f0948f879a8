# File formats and their errors: the only library besides the CLI that reads or writes files.
ompl_pushr_add_library(io
    INCLUDE_DIR ${OMPL_PUSHR_CORE_INCLUDE_DIR}
    SOURCES
        InputError.cpp
        AtomicFileWriter.cpp
    DEPENDS
        ompl_pushr::plan yaml-cpp nlohmann_json::nlohmann_json)
