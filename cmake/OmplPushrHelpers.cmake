# ompl_pushr_add_library(NAME SOURCES ... DEPENDS ...)
#   A shared library ompl_pushr_NAME with the module's include/ folder (or INCLUDE_DIR) as its public include directory,
#   exported as ompl_pushr::NAME and bundled into ompl_pushr::ompl_pushr.
function(ompl_pushr_add_library name)
    cmake_parse_arguments(ARG "" "INCLUDE_DIR" "SOURCES;DEPENDS" ${ARGN})
    if(NOT ARG_INCLUDE_DIR)
        set(ARG_INCLUDE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/include)
    endif()
    set(target ompl_pushr_${name})
    add_library(${target} SHARED ${ARG_SOURCES})
    add_library(ompl_pushr::${name} ALIAS ${target})
    set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
    target_include_directories(${target} PUBLIC
        $<BUILD_INTERFACE:${ARG_INCLUDE_DIR}>
        $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
    target_link_libraries(${target} PUBLIC ${ARG_DEPENDS})
    target_compile_options(${target} PRIVATE -Wall -Wextra)
    set_property(GLOBAL APPEND PROPERTY OMPL_PUSHR_LIBRARIES ${target})
endfunction()

# ompl_pushr_add_test(NAME SOURCES ... DEPENDS ... [LABELS ...])
#   A GoogleTest executable registered test by test with CTest. Tests find the repository's data through
#   OMPL_PUSHR_SOURCE_DIR (tests/support/TestData.h), never through the working directory, which is the
#   build folder so that a relative path into the source tree fails loudly.
function(ompl_pushr_add_test name)
    cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;DEPENDS;LABELS" ${ARGN})
    add_executable(${name} ${ARG_SOURCES})
    target_link_libraries(${name} PRIVATE ${ARG_DEPENDS} GTest::gtest GTest::gtest_main)
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
    target_compile_definitions(${name} PRIVATE
        OMPL_PUSHR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
        OMPL_PUSHR_BINARY_DIR="${PROJECT_BINARY_DIR}")
    if(NOT ARG_TIMEOUT)
        set(ARG_TIMEOUT 300)
    endif()
    gtest_discover_tests(${name}
        WORKING_DIRECTORY ${PROJECT_BINARY_DIR}
        PROPERTIES TIMEOUT ${ARG_TIMEOUT} LABELS "${ARG_LABELS}"
        DISCOVERY_TIMEOUT 60)
endfunction()
