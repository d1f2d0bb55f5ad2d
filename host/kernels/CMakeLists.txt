# Host SIMD kernels for the core's fixed-point banks (same bits as the
# portable kernels, by test), chosen at run time: the AVX2 functions carry
# __attribute__((target("avx2"))), so the library builds for any x86-64 and
# runs the portable path on CPUs without AVX2. Other architectures compile
# the no-AVX2 file instead (CpuHasAvx2() is false there).
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  set(_vlp_kernels_arch_sources avx2_mix_kernel.cpp avx2_resonate_rotate_kernel.cpp avx2_front_end.cpp
                                 cpu_features_x86.cpp)
else()
  set(_vlp_kernels_arch_sources avx2_unavailable.cpp)
endif()
add_library(vlp_kernels STATIC kernel_selection.cpp ${_vlp_kernels_arch_sources})
target_include_directories(vlp_kernels PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vlp_kernels PUBLIC vlp_core vlp_common)
