# Grid task assignment (ECBS-TA) and PuSHR's rounds on top of it. I/O-free.
ompl_pushr_add_library(assignment
    INCLUDE_DIR ${OMPL_PUSHR_CORE_INCLUDE_DIR}
    SOURCES
        GridMap.cpp
        GridDistanceCache.cpp
        AssignmentEnumerator.cpp
        LowLevelSearch.cpp
        ConflictDetection.cpp
        PriorityRepair.cpp
        ECBSTA.cpp
        ScenarioAssignment.cpp
        AssignmentRanking.cpp
    DEPENDS
        ompl_pushr::plan ompl::ompl)
