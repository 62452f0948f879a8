ompl_pushr_add_library(state_spaces
    SOURCES
        src/CarKinematics.cpp
    DEPENDS
        ompl::ompl Eigen3::Eigen)
