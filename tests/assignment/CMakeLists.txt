ompl_pushr_add_test(assignment_test
    SOURCES
        GridMapTest.cpp
        AssignmentEnumeratorTest.cpp
        ECBSTATest.cpp
        ScenarioAssignmentTest.cpp
        EcbsTaFormatTest.cpp
    DEPENDS
        ompl_pushr::assignment ompl_pushr::io)
