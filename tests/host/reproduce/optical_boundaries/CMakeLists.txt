vlp_add_gtest(reproduce_optical_boundaries_tests SOURCES optical_boundaries_test.cpp LIBS vlp_optical_boundaries_reproduction)

# Through the `vlp` executable: its stdout and output files.
if(TARGET vlp)
  vlp_add_gtest(reproduce_optical_boundaries_cli_tests SOURCES cli_output_test.cpp)
  target_compile_definitions(reproduce_optical_boundaries_cli_tests PRIVATE VLP_EXE="$<TARGET_FILE:vlp>")
  add_dependencies(reproduce_optical_boundaries_cli_tests vlp)
endif()
