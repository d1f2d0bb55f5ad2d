# `cmake --install` gives a `vlp` that runs from its prefix alone, relocated,
# with neither the build tree's nor the source tree's data to fall back on.
if(TARGET vlp)
  add_test(NAME install_relocated_vlp_reproduces
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_COMMAND} ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  set_tests_properties(install_relocated_vlp_reproduces PROPERTIES TIMEOUT 300)
endif()
