# `cmake --install` gives a `vlp` that runs from its prefix alone, relocated,
# with neither the build tree's nor the source tree's data to fall back on.
if(TARGET vlp)
  add_test(NAME install_relocated_vlp_reproduces
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_COMMAND} ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  # The way of a machine without mount namespaces, which hides the data by
  # renaming them, on every machine.
  add_test(NAME install_relocated_vlp_reproduces_without_namespace
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_COMMAND} ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  # RUN_SERIAL: while the data are renamed, no other test may run.
  set_tests_properties(install_relocated_vlp_reproduces PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)
  set_tests_properties(install_relocated_vlp_reproduces_without_namespace PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE
                       ENVIRONMENT VLP_INSTALL_TEST_NO_NAMESPACE=1)
endif()
