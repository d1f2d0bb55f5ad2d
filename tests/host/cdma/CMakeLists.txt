vlp_add_gtest(cdma_tests SOURCES kasami_test.cpp correlator_test.cpp pic_test.cpp cdma_bank_test.cpp LIBS vlp_cdma vlp_reference)
