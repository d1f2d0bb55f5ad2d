# The conventions every `vlp` subcommand shares, through the executable: exit
# status 2 and one "vlp: error:" line for usage errors, --version, numeric flag
# checks, renamed flags' old spellings, progress on a terminal only, the
# warning cap, --format csv|json, no negative zero, calib.toml's integer ids.
vlp_add_gtest(cli_helpers_tests SOURCES number_format_test.cpp warning_cap_test.cpp LIBS vlp_common)

if(TARGET vlp AND TARGET vlp_simulate_command AND TARGET vlp_replay_command AND TARGET vlp_calibrate_command
   AND TARGET vlp_locate_command AND TARGET vlp_boundaries_command AND TARGET vlp_decode_command
   AND TARGET vlp_live_command AND TARGET vlp_reproduce_multiple_access_command
   AND TARGET vlp_reproduce_weak_calibration_command AND TARGET vlp_reproduce_optical_boundaries_command)
  find_program(VLP_SCRIPT_EXE script REQUIRED)  # util-linux: runs a command on a pseudo-terminal
  vlp_add_gtest(cli_tests SOURCES cli_test.cpp LIBS vlp_common)
  target_compile_definitions(cli_tests PRIVATE VLP_EXE="$<TARGET_FILE:vlp>" VLP_SCRIPT_EXE="${VLP_SCRIPT_EXE}"
                             VLP_SOURCE_DIR="${PROJECT_SOURCE_DIR}" VLP_PROJECT_VERSION="${PROJECT_VERSION}")
  add_dependencies(cli_tests vlp)
endif()
