# Installs the libraries, headers and a CMake package so that downstream projects can write
#   find_package(ompl_pushr REQUIRED)
#   target_link_libraries(app ompl_pushr::ompl_pushr)
include(CMakePackageConfigHelpers)

get_property(_libraries GLOBAL PROPERTY OMPL_PUSHR_LIBRARIES)
add_library(ompl_pushr INTERFACE)
add_library(ompl_pushr::ompl_pushr ALIAS ompl_pushr)
target_link_libraries(ompl_pushr INTERFACE ${_libraries})

# Installed libraries find each other, and the installed pushr finds them, without LD_LIBRARY_PATH:
# an executable's RUNPATH does not serve the dependencies of its libraries.
file(RELATIVE_PATH _libdir_from_bindir ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR})
set_target_properties(${_libraries} PROPERTIES INSTALL_RPATH "$ORIGIN")
if(TARGET pushr)
    set_target_properties(pushr PROPERTIES INSTALL_RPATH "$ORIGIN/${_libdir_from_bindir}")
endif()

install(TARGETS ${_libraries} ompl_pushr EXPORT ompl_pushrTargets
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
    INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
foreach(_module state_spaces validity ompl_pushr)
    install(DIRECTORY ${PROJECT_SOURCE_DIR}/${_module}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endforeach()

set(_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/ompl_pushr)
install(EXPORT ompl_pushrTargets NAMESPACE ompl_pushr:: DESTINATION ${_cmake_dir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/ompl_pushrConfig.cmake.in
    ${PROJECT_BINARY_DIR}/ompl_pushrConfig.cmake INSTALL_DESTINATION ${_cmake_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/ompl_pushrConfigVersion.cmake
    COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/ompl_pushrConfig.cmake ${PROJECT_BINARY_DIR}/ompl_pushrConfigVersion.cmake
    DESTINATION ${_cmake_dir})
