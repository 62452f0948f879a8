ompl_pushr_add_test(clcbs_search_test
    SOURCES clcbs_search_test.cpp
    DEPENDS ompl_pushr::multirobot ompl_pushr::plan yaml-cpp)
ompl_pushr_add_test(multirobot_ompl_test
    SOURCES multirobot_ompl_test.cpp
    DEPENDS ompl_pushr::multirobot ompl_pushr::plan yaml-cpp)
ompl_pushr_add_test(stock_planners_test
    SOURCES stock_planners_test.cpp
    DEPENDS ompl_pushr::multirobot ompl_pushr::plan yaml-cpp
    TIMEOUT 120)
