vlp_add_gtest(frames_tests SOURCES enu_ned_test.cpp output_frame_test.cpp frames_file_test.cpp LIBS vlp_frames)
# docs/frames.md's key table against the reader.
target_compile_definitions(frames_tests PRIVATE VLP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# `vlp locate --frames` end to end.
if(TARGET vlp_locate_command AND TARGET vlp)
  vlp_add_gtest(frames_cli_tests SOURCES cli_test.cpp LIBS vlp_locate)
  target_compile_definitions(frames_cli_tests PRIVATE VLP_EXE="$<TARGET_FILE:vlp>")
  add_dependencies(frames_cli_tests vlp)
endif()

# `vlp live`'s pipeline with an output frame (the live tests' recorded streams).
if(TARGET vlp_live)
  vlp_add_gtest(frames_live_tests SOURCES live_frames_test.cpp ${PROJECT_SOURCE_DIR}/tests/host/live/live_test_data.cpp
                LIBS vlp_live util)
  target_include_directories(frames_live_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/host/live)
endif()
