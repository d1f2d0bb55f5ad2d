// The Goertzel bank's resonator kernel (vlp/demod/goertzel_bank.h) with
// AVX2: eight lanes per register; the feedback's integer part with
// _mm256_mullo_epi32, its Q32 fraction's 32x32->64 products with
// _mm256_mul_epi32 on the even and odd lanes. Same bits as the portable
// kernel (tests/host/kernels). Call it only where CpuHasAvx2() is true.
#pragma once

#include <cstddef>
#include <cstdint>

#include "vlp/ring/adc_frame.h"

namespace vlp::kernels {

struct Avx2ResonatorKernel {
  // Same contract as demod::PortableResonatorKernel::Run: lanes are run in
  // groups of eight (the arrays are padded: coefficient to 16 entries per
  // group, the states to 8), lane l reads input[t][l % 4].
  static void Run(const int32_t (*input)[kChannels], uint32_t len, const int32_t* coefficient,
                  int32_t* s1_state, int32_t* s2_state, size_t lanes);
};

}  // namespace vlp::kernels
