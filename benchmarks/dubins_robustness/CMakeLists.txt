add_executable(dubins_robustness main.cpp)
target_link_libraries(dubins_robustness PRIVATE ompl_pushr::state_spaces)
