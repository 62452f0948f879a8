# ECBS-TA over the libMultiRobotPlanning-style instances (bundled in benchmarks/data/ecbs_ta/).
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
add_executable(ecbs_ta_suite ecbs_ta_suite.cpp)
target_link_libraries(ecbs_ta_suite PRIVATE ompl_pushr::assignment ompl_pushr::io ompl_pushr_strict_options Threads::Threads)
target_compile_definitions(ecbs_ta_suite PRIVATE OMPL_PUSHR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(ecbs_ta_suite PRIVATE -Wall -Wextra)
