# The CL-CBS benchmark suite: runs `pushr clcbs` per instance in a child process.
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
add_executable(clcbs_suite clcbs_suite.cpp)
target_link_libraries(clcbs_suite PRIVATE ompl_pushr::io nlohmann_json::nlohmann_json ompl_pushr_strict_options)
target_compile_definitions(clcbs_suite PRIVATE
    OMPL_PUSHR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    OMPL_PUSHR_PUSHR_EXECUTABLE="$<TARGET_FILE:pushr>")
target_compile_options(clcbs_suite PRIVATE -Wall -Wextra)
add_dependencies(clcbs_suite pushr)
