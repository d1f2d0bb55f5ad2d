vlp_add_gtest(dsp_tests SOURCES fft_detection_test.cpp LIBS vlp_dsp)
