vlp_add_gtest(config_tests SOURCES receiver_config_test.cpp LIBS vlp_config)
