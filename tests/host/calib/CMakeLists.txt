vlp_add_gtest(calib_tests SOURCES weak_calibration_test.cpp files_test.cpp docs_test.cpp LIBS vlp_calib)
target_compile_definitions(calib_tests PRIVATE VLP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
