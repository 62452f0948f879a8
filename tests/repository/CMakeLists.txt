# Checks of the repository itself: a clone is complete, and the README's code is the examples' code.
add_test(NAME repository.self_contained
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckSelfContained.cmake)
add_test(NAME repository.readme_snippets
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckReadmeSnippets.cmake)
set_tests_properties(repository.self_contained repository.readme_snippets PROPERTIES TIMEOUT 120 LABELS repository)
