vlp_add_gtest(calib_tests SOURCES weak_calibration_test.cpp files_test.cpp LIBS vlp_calib)
