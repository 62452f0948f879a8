# The ablation study of the paper's Sec. V-A: the baselines (LC, TA-LC, GP, GP-CA) beside PuSHR behind one
# algorithm interface, and the study that runs them on the same simulator. I/O-free.
ompl_pushr_add_library(ablation
    INCLUDE_DIR ${OMPL_PUSHR_CORE_INCLUDE_DIR}
    SOURCES
        AblationAlgorithm.cpp
        AblationStudy.cpp
        AlgorithmRegistry.cpp
        LocalControlAlgorithm.cpp
        LocalController.cpp
        ManualAssignment.cpp
        PlanAndTrackAlgorithm.cpp
    DEPENDS
        ompl_pushr::pipeline ompl_pushr::assignment ompl_pushr::sim Threads::Threads)
