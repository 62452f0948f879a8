# Third-party dependencies, all from Debian 12 packages.

find_package(ompl 1.5 REQUIRED)
# Debian's OMPL 1.5.2 exports variables only; ompl::ompl exists from OMPL 1.7 on.
if(NOT TARGET ompl::ompl)
    add_library(ompl::ompl INTERFACE IMPORTED)
    set_target_properties(ompl::ompl PROPERTIES
        INTERFACE_INCLUDE_DIRECTORIES "${OMPL_INCLUDE_DIRS}"
        INTERFACE_LINK_LIBRARIES "${OMPL_LIBRARIES}")
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fcl 0.7 REQUIRED)           # imported target `fcl` (links ccd, Eigen, octomap)
find_package(yaml-cpp REQUIRED)          # imported target `yaml-cpp`
find_package(nlohmann_json 3 REQUIRED)   # imported target `nlohmann_json::nlohmann_json`
find_package(Threads REQUIRED)
