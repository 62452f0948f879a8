ompl_pushr_add_test(scenario_tests
    SOURCES
        ScenarioFilesTest.cpp
        ScenarioErrorsTest.cpp
        ScenarioFuzzTest.cpp
    DEPENDS
        ompl_pushr::io ompl::ompl
    LABELS scenario)
ompl_pushr_add_test(scenario_generator_tests
    SOURCES ScenarioGeneratorTest.cpp
    DEPENDS ompl_pushr::scenario ompl_pushr::io
    LABELS scenario)
