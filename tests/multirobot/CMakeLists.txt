ompl_pushr_add_test(clcbs_search_test
    SOURCES clcbs_search_test.cpp
    DEPENDS ompl_pushr::multirobot ompl_pushr::plan yaml-cpp)
ompl_pushr_add_test(multirobot_ompl_test
    SOURCES multirobot_ompl_test.cpp
    DEPENDS ompl_pushr::multirobot ompl_pushr::plan yaml-cpp)
ompl_pushr_add_test(swept_footprint_test
    SOURCES swept_footprint_test.cpp
    DEPENDS ompl_pushr::multirobot)
# The swept kernels are private headers of the multirobot library.
target_include_directories(swept_footprint_test PRIVATE ${PROJECT_SOURCE_DIR}/ompl_pushr/src/multirobot)
ompl_pushr_add_test(stock_planners_test
    SOURCES stock_planners_test.cpp
    DEPENDS ompl_pushr::multirobot ompl_pushr::plan yaml-cpp
    TIMEOUT 120)
ompl_pushr_add_test(priority_tree_search_test
    SOURCES priority_tree_search_test.cpp
    DEPENDS ompl_pushr::multirobot ompl_pushr::plan yaml-cpp)
# The priority-based search is a private part of the multirobot library.
target_include_directories(priority_tree_search_test PRIVATE ${PROJECT_SOURCE_DIR}/ompl_pushr/src/multirobot)
ompl_pushr_add_test(shortcut_test
    SOURCES shortcut_test.cpp
    DEPENDS ompl_pushr::multirobot ompl_pushr::plan yaml-cpp)
