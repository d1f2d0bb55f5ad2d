vlp_add_gtest(capture_tests SOURCES wav_round_trip_test.cpp wav_bad_input_test.cpp raw_reader_test.cpp
              wav_streaming_test.cpp LIBS vlp_capture vlp_fuzz_support)
target_compile_definitions(capture_tests PRIVATE VLP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Captures as sox, ffmpeg and scipy write them, through `vlp replay`.
if(TARGET vlp AND TARGET vlp_replay_command)
  vlp_add_gtest(capture_recorder_tests SOURCES recorder_formats_test.cpp LIBS vlp_capture)
  target_compile_definitions(capture_recorder_tests PRIVATE VLP_EXE="$<TARGET_FILE:vlp>")
  add_dependencies(capture_recorder_tests vlp)
endif()
