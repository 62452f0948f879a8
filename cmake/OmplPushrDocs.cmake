# The `docs` target: API documentation with Doxygen (Debian's doxygen) into build/docs/html.
find_package(Doxygen QUIET)
if(NOT DOXYGEN_FOUND)
    message(STATUS "ompl_pushr: doxygen not found; no `docs` target (apt-get install doxygen)")
    return()
endif()
set(OMPL_PUSHR_DOCS_OUTPUT ${PROJECT_BINARY_DIR}/docs)
set(_include_roots
    ${PROJECT_SOURCE_DIR}/state_spaces/include
    ${PROJECT_SOURCE_DIR}/validity/include
    ${PROJECT_SOURCE_DIR}/ompl_pushr/include)
string(REPLACE ";" " " OMPL_PUSHR_DOCS_INCLUDE_ROOTS "${_include_roots}")
string(REPLACE ";" " " OMPL_PUSHR_DOCS_INPUT "${_include_roots};${PROJECT_SOURCE_DIR}/docs/api")
set(OMPL_PUSHR_DOCS_TAGFILES "")
if(EXISTS /usr/share/doc/ompl-doc/html/ompl.tag)
    set(OMPL_PUSHR_DOCS_TAGFILES "/usr/share/doc/ompl-doc/html/ompl.tag=https://ompl.kavrakilab.org")
endif()
configure_file(${PROJECT_SOURCE_DIR}/docs/api/Doxyfile.in ${OMPL_PUSHR_DOCS_OUTPUT}/Doxyfile @ONLY)
add_custom_target(docs
    COMMAND ${DOXYGEN_EXECUTABLE} ${OMPL_PUSHR_DOCS_OUTPUT}/Doxyfile
    WORKING_DIRECTORY ${OMPL_PUSHR_DOCS_OUTPUT}
    COMMENT "Doxygen: API documentation into ${OMPL_PUSHR_DOCS_OUTPUT}/html (warnings in warnings.log)"
    VERBATIM)
