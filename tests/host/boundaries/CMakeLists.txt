vlp_add_gtest(boundaries_tests SOURCES packet_link_test.cpp threshold_angle_test.cpp LIBS vlp_boundaries)

# `vlp boundaries` end to end (the command's table and its errors).
if(TARGET vlp_boundaries_command AND TARGET vlp)
  vlp_add_gtest(boundaries_cli_tests SOURCES cli_test.cpp LIBS vlp_common)
  target_compile_definitions(boundaries_cli_tests PRIVATE VLP_EXE="$<TARGET_FILE:vlp>")
  add_dependencies(boundaries_cli_tests vlp)
endif()
