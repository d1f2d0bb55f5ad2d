vlp_add_gtest(core_fixed_tests SOURCES fixed_math_test.cpp LIBS vlp_core)
