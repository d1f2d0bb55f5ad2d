vlp_add_gtest(replay_tests SOURCES golden_test.cpp bad_input_test.cpp LIBS vlp_replay)
target_compile_definitions(replay_tests PRIVATE VLP_REPLAY_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data/replay")
vlp_add_gtest(replay_accuracy_tests SOURCES accuracy_test.cpp LIBS vlp_replay vlp_dsp vlp_reference Eigen3::Eigen)

# Issue 11's absent emitter through the `vlp` executable: simulate -> replay
# -> calibrate -> locate, its rows not_detected and the fixes right.
if(TARGET vlp AND TARGET vlp_simulate_command AND TARGET vlp_replay_command AND TARGET vlp_calibrate_command
   AND TARGET vlp_locate_command)
  vlp_add_gtest(replay_absent_emitter_tests SOURCES absent_emitter_test.cpp LIBS vlp_common vlp_core)
  target_compile_definitions(replay_absent_emitter_tests PRIVATE VLP_EXE="$<TARGET_FILE:vlp>"
                             VLP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(replay_absent_emitter_tests vlp)
endif()
