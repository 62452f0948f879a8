ompl_pushr_add_library(validity
    SOURCES
        src/Footprint.cpp
    DEPENDS
        ompl_pushr::state_spaces fcl)
