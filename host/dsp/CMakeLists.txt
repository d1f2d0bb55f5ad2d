# Host-only discrimination methods in double precision (paper Sections
# 3.1.1-3.1.2): FFT bins (FFTW) and band-pass filters + RMS.
add_library(vlp_dsp STATIC fft_bank.cpp bandpass_bank.cpp host_window.cpp)
target_include_directories(vlp_dsp PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vlp_dsp PUBLIC vlp_core vlp_common PkgConfig::FFTW3 PRIVATE vlp_reference)
