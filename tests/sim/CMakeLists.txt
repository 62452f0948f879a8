ompl_pushr_add_test(test_block_contact
    SOURCES BlockContactTest.cpp
    DEPENDS ompl_pushr::sim)
ompl_pushr_add_test(test_trial_runner
    SOURCES TrialRunnerTest.cpp
    DEPENDS ompl_pushr::sim)
ompl_pushr_add_test(test_solid_world
    SOURCES SolidWorldTest.cpp
    DEPENDS ompl_pushr::sim)
