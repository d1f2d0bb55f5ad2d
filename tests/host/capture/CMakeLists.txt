vlp_add_gtest(capture_tests SOURCES wav_round_trip_test.cpp wav_bad_input_test.cpp raw_reader_test.cpp
              LIBS vlp_capture)
