vlp_add_gtest(core_ring_tests SOURCES sample_ring_test.cpp LIBS vlp_core)
