ompl_pushr_add_test(scenario_tests
    SOURCES
        ScenarioFilesTest.cpp
        ScenarioErrorsTest.cpp
        ScenarioFuzzTest.cpp
    DEPENDS
        ompl_pushr::io ompl::ompl
    LABELS scenario)
