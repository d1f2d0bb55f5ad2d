vlp_add_gtest(core_demod_tests SOURCES bank_accuracy_test.cpp front_end_test.cpp iq_lowpass_test.cpp window_taper_test.cpp
              reference_table_test.cpp goertzel_bank_test.cpp kernel_policies_test.cpp tone_sums_test.cpp
              LIBS vlp_core vlp_reference)
