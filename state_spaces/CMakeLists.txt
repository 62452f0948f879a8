ompl_pushr_add_library(state_spaces
    SOURCES
        src/CarKinematics.cpp
        src/DubinsCurve.cpp
        src/PushReedsSheppStateSpace.cpp
        src/StablePushing.cpp
    DEPENDS
        ompl::ompl Eigen3::Eigen)
