ompl_pushr_add_library(validity
    SOURCES
        src/Footprint.cpp
        src/Collision2D.cpp
        src/CollisionBackend.cpp
        src/SatCollisionBackend.cpp
        src/FclCollisionBackend.cpp
        src/FootprintValidityChecker.cpp
        src/CurveMotionValidator.cpp
        src/CarSpaceSetup.cpp
    DEPENDS
        ompl_pushr::state_spaces fcl)
