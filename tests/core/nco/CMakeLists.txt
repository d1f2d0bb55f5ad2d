vlp_add_gtest(core_nco_tests SOURCES nco_test.cpp LIBS vlp_core PkgConfig::FFTW3)
