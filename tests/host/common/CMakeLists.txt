# No lost data through the `vlp` executable, for every command that writes or
# reads the toolkit's files (needs every command in it).
if(TARGET vlp AND TARGET vlp_simulate_command AND TARGET vlp_replay_command AND TARGET vlp_calibrate_command
   AND TARGET vlp_locate_command AND TARGET vlp_decode_command AND TARGET vlp_boundaries_command
   AND TARGET vlp_config_command AND TARGET vlp_reproduce_multiple_access_command
   AND TARGET vlp_reproduce_weak_calibration_command AND TARGET vlp_reproduce_optical_boundaries_command)
  vlp_add_gtest(common_cli_output_tests SOURCES cli_output_test.cpp)
  target_compile_definitions(common_cli_output_tests PRIVATE VLP_EXE="$<TARGET_FILE:vlp>"
                             VLP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(common_cli_output_tests vlp)
endif()

vlp_add_gtest(common_toml_reader_tests SOURCES toml_reader_test.cpp)
target_link_libraries(common_toml_reader_tests PRIVATE vlp_common)
