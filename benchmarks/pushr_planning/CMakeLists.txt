find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
add_executable(pushr_planning main.cpp)
target_link_libraries(pushr_planning PRIVATE ompl_pushr::pipeline ompl_pushr::io ompl_pushr_strict_options)
target_compile_options(pushr_planning PRIVATE -Wall -Wextra)
target_compile_definitions(pushr_planning PRIVATE
    OMPL_PUSHR_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/data/scenarios")

add_executable(pushr_trials_table trials_table.cpp)
target_link_libraries(pushr_trials_table PRIVATE ompl_pushr::pipeline ompl_pushr::io ompl_pushr_strict_options)
target_compile_options(pushr_trials_table PRIVATE -Wall -Wextra)
target_compile_definitions(pushr_trials_table PRIVATE
    OMPL_PUSHR_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/data/scenarios"
    OMPL_PUSHR_PAPER_TABLES="${PROJECT_SOURCE_DIR}/data/paper/paper-tables.csv")

add_executable(pushr_friction_curve friction_curve.cpp)
target_link_libraries(pushr_friction_curve PRIVATE ompl_pushr::pipeline ompl_pushr::io ompl_pushr_strict_options)
target_compile_options(pushr_friction_curve PRIVATE -Wall -Wextra)
target_compile_definitions(pushr_friction_curve PRIVATE OMPL_PUSHR_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/data/scenarios")
