// Conversion of wider capture samples to the ADC's int16 (private header).
// Rule (docs/capture-format.md): round to nearest, ties away from zero;
// clamp to [-32768, 32767]; count every clamped sample.
#pragma once

#include <cmath>
#include <cstdint>

namespace vlp::capture::detail {

inline int16_t ClampToInt16(int64_t v, uint64_t* clamped) {
  if (v > 32767) {
    ++*clamped;
    return 32767;
  }
  if (v < -32768) {
    ++*clamped;
    return -32768;
  }
  return static_cast<int16_t>(v);
}

// 24/32-bit PCM: v / 2^shift rounded (ties away from zero).
inline int16_t ShiftToInt16(int32_t v, int shift, uint64_t* clamped) {
  const int64_t half = int64_t{1} << (shift - 1);
  const int64_t x = v;
  const int64_t r = x >= 0 ? (x + half) >> shift : -((-x + half) >> shift);
  return ClampToInt16(r, clamped);
}

// Float (32- or 64-bit; a float converts to double exactly) full scale is
// +-1.0 = +-32768 LSB (so int16 / 32768 round-trips).
inline int16_t FloatToInt16(double f, uint64_t* clamped) {
  const double d = std::round(f * 32768.0);
  // Clamp in double first: a cast of a huge value to int64 is undefined.
  return ClampToInt16(static_cast<int64_t>(d > 65536.0 ? 65536.0 : (d < -65536.0 ? -65536.0 : d)),
                      clamped);
}

}  // namespace vlp::capture::detail
