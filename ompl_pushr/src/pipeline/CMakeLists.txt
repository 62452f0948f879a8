# PuSHR end to end: assignment -> CL-CBS approach and push -> Plan, and Monte-Carlo trials of a plan in
# the simulator. I/O-free.
ompl_pushr_add_library(pipeline
    INCLUDE_DIR ${OMPL_PUSHR_CORE_INCLUDE_DIR}
    SOURCES
        PendingBlocks.cpp
        SegmentRequest.cpp
        SegmentPlanners.cpp
        PreGoalSelection.cpp
        PlanAssembly.cpp
        PushOrder.cpp
        ScenarioFeasibility.cpp
        Parking.cpp
        RoundPlanner.cpp
        PushrPlanner.cpp
        MonteCarloTrials.cpp
    DEPENDS
        ompl_pushr::plan ompl_pushr::multirobot ompl_pushr::assignment ompl_pushr::sim ompl::ompl Threads::Threads)
