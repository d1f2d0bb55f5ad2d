// The IQ bank's mix kernel for Cortex-M4 (DSP extension). SMLALD multiplies
// two packed 16-bit pairs and adds both products to a 64-bit accumulator
// exactly, so the sums are PortableMixKernel's integers in another order:
// the same bits (the fw-qemu tests compare with the host replay).
//
// Word-aligned runs go through a hand-scheduled loop (smlald_mix_kernel.cpp):
// per 4 samples, three LDMs of two words (x, cos, sin) and four SMLALDs,
// 9 instructions with the loop branch. Anything else (an odd chunk position)
// takes unaligned 32-bit loads, legal on ARMv7-M, or the portable tail.
#pragma once

#include <arm_acle.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include "vlp/demod/mix_kernel.h"

extern "C" void vlp_smlald_mix_aligned(const int16_t* x, const int16_t* ref_cos, const int16_t* ref_sin,
                                       uint32_t quads, int64_t sums[2]);

namespace vlp::firmware {

struct SmlaldMixKernel {
  static int16x2_t LoadPair(const int16_t* p) {
    int16x2_t v;
    memcpy(&v, p, sizeof(v));
    return v;
  }

  static demod::DotPair Mix(const int16_t* x, const int16_t* ref_cos, const int16_t* ref_sin, size_t n) {
    int64_t c = 0, s = 0;
    size_t t = 0;
    const uintptr_t misaligned = (reinterpret_cast<uintptr_t>(x) | reinterpret_cast<uintptr_t>(ref_cos) |
                                  reinterpret_cast<uintptr_t>(ref_sin)) & 3u;
    if (misaligned == 0 && n >= 4) {
      int64_t sums[2];
      vlp_smlald_mix_aligned(x, ref_cos, ref_sin, static_cast<uint32_t>(n / 4), sums);
      c = sums[0];
      s = sums[1];
      t = n & ~size_t{3};
    } else {
      for (; t + 2 <= n; t += 2) {
        const int16x2_t xx = LoadPair(x + t);
        c = __smlald(xx, LoadPair(ref_cos + t), c);
        s = __smlald(xx, LoadPair(ref_sin + t), s);
      }
    }
    for (; t < n; ++t) {
      c += static_cast<int32_t>(x[t]) * ref_cos[t];
      s += static_cast<int32_t>(x[t]) * ref_sin[t];
    }
    return {c, s};
  }
};

}  // namespace vlp::firmware
