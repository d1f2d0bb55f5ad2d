vlp_add_gtest(replay_tests SOURCES golden_test.cpp bad_input_test.cpp LIBS vlp_replay)
target_compile_definitions(replay_tests PRIVATE VLP_REPLAY_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data/replay")
vlp_add_gtest(replay_accuracy_tests SOURCES accuracy_test.cpp LIBS vlp_replay vlp_dsp vlp_reference Eigen3::Eigen)
