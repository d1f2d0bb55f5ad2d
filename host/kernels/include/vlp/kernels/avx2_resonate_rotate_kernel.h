// The Goertzel bank's resonate-rotate kernel (vlp/demod/resonate_rotate_kernel.h) with
// AVX2: eight lanes per register; the feedback's integer part with
// _mm256_mullo_epi32, its Q32 fraction's 32x32->64 products with
// _mm256_mul_epi32 on the even and odd lanes. Same bits as the portable
// kernel (tests/host/kernels). Call it only where CpuHasAvx2() is true.
#pragma once

#include <cstddef>
#include <cstdint>

#include "vlp/demod/resonate_rotate_kernel.h"
#include "vlp/nco/nco.h"
#include "vlp/ring/adc_frame.h"

namespace vlp::kernels {

struct Avx2ResonateRotateKernel {
  // Same contract as demod::PortableResonateRotateKernel::Run: lanes are run in
  // groups of eight (the arrays are padded: coefficient to 16 entries per
  // group, the states to 8), lane l reads input[t][l % 4].
  static void Run(const int32_t (*input)[kChannels], uint32_t len, const int32_t* coefficient,
                  int32_t* s1_state, int32_t* s2_state, size_t lanes);

  // Same contract as demod::PortableResonateRotateKernel::RunRows: the rows
  // widened to int32 frames (x 2^shift), then Run.
  static constexpr bool RunsRows(int /*shift*/) { return true; }
  static void RunRows(const int16_t* channel0, size_t stride, int shift, uint32_t len, const int32_t* coefficient,
                      int32_t* s1_state, int32_t* s2_state, size_t lanes) {
    constexpr uint32_t kBlock = 128;
    int32_t input[kBlock][kChannels];
    const int32_t scale = int32_t{1} << shift;
    for (uint32_t done = 0; done < len; done += kBlock) {
      const uint32_t here = len - done < kBlock ? len - done : kBlock;
      for (uint32_t t = 0; t < here; ++t) {
        for (size_t c = 0; c < kChannels; ++c) input[t][c] = channel0[c * stride + done + t] * scale;
      }
      Run(input, here, coefficient, s1_state, s2_state, lanes);
    }
  }

  // Per emitter, not per sample: the portable rotation.
  static void AddRuns(uint32_t last, const uint32_t* word, const nco::CosSin* step, int32_t* s1, int32_t* s2,
                      demod::ChannelIq (*sums)[kChannels], size_t count) {
    demod::PortableResonateRotateKernel::AddRuns(last, word, step, s1, s2, sums, count);
  }
};

}  // namespace vlp::kernels
