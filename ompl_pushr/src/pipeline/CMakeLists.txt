# PuSHR end to end: assignment -> CL-CBS approach and push -> Plan, and Monte-Carlo trials of a plan in
# the simulator. I/O-free.
set(_pipeline_dependencies ompl_pushr::plan ompl_pushr::multirobot ompl_pushr::assignment ompl_pushr::sim)
foreach(dependency ${_pipeline_dependencies})
    if(NOT TARGET ${dependency})
        message(STATUS "ompl_pushr: pipeline skipped until ${dependency} exists")
        return()
    endif()
endforeach()
ompl_pushr_add_library(pipeline
    INCLUDE_DIR ${OMPL_PUSHR_CORE_INCLUDE_DIR}
    SOURCES
        PushrPlanner.cpp
        MonteCarloTrials.cpp
    DEPENDS
        ${_pipeline_dependencies} ompl::ompl Threads::Threads)
