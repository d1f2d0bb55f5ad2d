# CDMA: Kasami small sets, BPSK spreading, FFT correlation (paper eq. 14) and
# parallel interference cancellation (eqs. 15-16). Double precision, host only.
# cdma_bank: replay's CDMA method, windows out as dsp::HostWindow.
add_library(vlp_cdma kasami.cpp bpsk.cpp correlator.cpp pic.cpp cdma_bank.cpp)
target_include_directories(vlp_cdma PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(vlp_cdma PUBLIC cxx_std_17)
target_link_libraries(vlp_cdma PUBLIC vlp_dsp vlp_common PRIVATE PkgConfig::FFTW3)
