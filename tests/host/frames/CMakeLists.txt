vlp_add_gtest(frames_tests SOURCES enu_ned_test.cpp output_frame_test.cpp frames_file_test.cpp LIBS vlp_frames)
# docs/frames.md's key table against the reader.
target_compile_definitions(frames_tests PRIVATE VLP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
