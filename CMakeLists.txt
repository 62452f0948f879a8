cmake_minimum_required(VERSION 3.16)
project(ompl_pushr VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)

option(OMPL_PUSHR_BUILD_TESTS "Build the GoogleTest suite" ON)
option(OMPL_PUSHR_BUILD_BENCHMARKS "Build the benchmark programs" ON)
option(OMPL_PUSHR_BUILD_EXAMPLES "Build the examples" ON)

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(OmplPushrDependencies)   # ompl::ompl shim, fcl, Eigen, yaml-cpp, nlohmann_json
include(OmplPushrHelpers)        # ompl_pushr_add_library / ompl_pushr_add_test

if(OMPL_PUSHR_BUILD_TESTS)
    enable_testing()
    find_package(GTest REQUIRED)
    include(GoogleTest)
endif()

# Libraries, lowest layer first: data flows state_spaces -> validity -> ompl_pushr.
add_subdirectory(state_spaces)
add_subdirectory(validity)
add_subdirectory(ompl_pushr)
add_subdirectory(hw_bridge)
if(OMPL_PUSHR_BUILD_EXAMPLES)
    add_subdirectory(examples)
endif()
if(OMPL_PUSHR_BUILD_BENCHMARKS)
    add_subdirectory(benchmarks)
endif()
if(OMPL_PUSHR_BUILD_TESTS)
    add_subdirectory(tests)
endif()

include(OmplPushrPackaging)      # install(EXPORT) + ompl_pushrConfig.cmake
include(OmplPushrDocs)           # the `docs` target (Doxygen)
