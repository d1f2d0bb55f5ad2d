vlp_add_gtest(locate_tests SOURCES locate_test.cpp locate_file_test.cpp accuracy_test.cpp LIBS vlp_locate)
