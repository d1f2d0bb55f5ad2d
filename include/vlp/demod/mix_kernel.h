// The hot loop of the IQ bank: dot products of one chunk of a channel with
// an emitter's reference cosine and sine. Integer sums are exact in any
// order, so an optimised version (SIMD on the host, SMLALD on the MCU) must
// and can give the same bits as this one.
//
// Formats: x is the ADC sample (int16, |x| <= 2^15), r the reference in Q15
// with peak 32767, so |x r| < 2^30 and a chunk of up to 2^16 samples sums to
// below 2^46 in int64.
#pragma once

#include <stddef.h>
#include <stdint.h>

namespace vlp::demod {

struct DotPair {
  int64_t with_cos = 0;
  int64_t with_sin = 0;
};

// The kernel interface the IQ bank is templated on (BasicIqDemodulatorBank):
// a type with a static Mix(x, ref_cos, ref_sin, n) returning the DotPair.
// Pointers may be at any int16 alignment. A board or the host may bring a
// faster one; tests/core/demod compares every kernel with this one.
struct PortableMixKernel {
  static DotPair Mix(const int16_t* x, const int16_t* ref_cos, const int16_t* ref_sin, size_t n);
};

inline DotPair MixChunk(const int16_t* x, const int16_t* ref_cos, const int16_t* ref_sin,
                        size_t n) {
  int64_t c = 0, s = 0;
  for (size_t t = 0; t < n; ++t) {
    c += static_cast<int32_t>(x[t]) * ref_cos[t];
    s += static_cast<int32_t>(x[t]) * ref_sin[t];
  }
  return {c, s};
}

inline DotPair PortableMixKernel::Mix(const int16_t* x, const int16_t* ref_cos,
                                      const int16_t* ref_sin, size_t n) {
  return MixChunk(x, ref_cos, ref_sin, n);
}

}  // namespace vlp::demod
