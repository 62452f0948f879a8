# Times every hostile command line of tests/hostile/HostileCases.cpp against pushr (wall time, peak memory).
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
add_executable(hostile_input
    hostile_input.cpp
    ${PROJECT_SOURCE_DIR}/tests/hostile/HostileCases.cpp
    ${PROJECT_SOURCE_DIR}/tests/hostile/ChildProcess.cpp)
target_include_directories(hostile_input PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(hostile_input PRIVATE ompl_pushr::io ompl_pushr::multirobot Boost::program_options)
target_compile_definitions(hostile_input PRIVATE
    OMPL_PUSHR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    OMPL_PUSHR_PUSHR_EXECUTABLE="$<TARGET_FILE:pushr>")
# The catalogue leaves trailing members of its cases (ChildOptions) at their defaults.
target_compile_options(hostile_input PRIVATE -Wall -Wextra -Wno-missing-field-initializers)
add_dependencies(hostile_input pushr)
