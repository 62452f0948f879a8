ompl_pushr_add_test(pipeline_tests
    SOURCES
        pipeline_test.cpp
        generalisation_test.cpp
    DEPENDS
        ompl_pushr::pipeline ompl_pushr::io ompl_pushr::scenario
    LABELS pipeline)
