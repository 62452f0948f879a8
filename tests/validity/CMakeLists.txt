ompl_pushr_add_test(test_validity_geometry
    SOURCES
        Collision2DTest.cpp
        BackendAgreementTest.cpp
    DEPENDS
        ompl_pushr::validity
    LABELS validity)

# Own executable: it replaces the global operator new to count allocations.
ompl_pushr_add_test(test_validity_allocation
    SOURCES
        AllocationTest.cpp
    DEPENDS
        ompl_pushr::validity
    LABELS validity)

ompl_pushr_add_test(test_validity_checkers
    SOURCES
        FootprintValidityCheckerTest.cpp
        CurveMotionValidatorTest.cpp
    DEPENDS
        ompl_pushr::validity
    LABELS validity)

# Own executable: it seeds OMPL's RNG before any is created.
ompl_pushr_add_test(test_validity_planning
    SOURCES
        CarSpaceSetupTest.cpp
    DEPENDS
        ompl_pushr::validity
    LABELS validity)
