if(TARGET ompl_pushr::pipeline)
    add_executable(pushr_planning main.cpp)
    target_link_libraries(pushr_planning PRIVATE ompl_pushr::pipeline ompl_pushr::io)
    target_compile_options(pushr_planning PRIVATE -Wall -Wextra)
    target_compile_definitions(pushr_planning PRIVATE
        OMPL_PUSHR_SHARED_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/../shared/scenarios/pushr")
endif()
