vlp_add_gtest(frames_tests SOURCES enu_ned_test.cpp LIBS vlp_frames)
