vlp_add_gtest(core_receiver_tests SOURCES receiver_test.cpp LIBS vlp_core)
