ompl_pushr_add_test(test_ablation
    SOURCES AblationTest.cpp
    DEPENDS ompl_pushr::ablation ompl_pushr::io)
