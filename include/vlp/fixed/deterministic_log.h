// log10 built from + - * / and exact bit manipulation only, so the MCU and
// the host give the same bits (libm's log10 differs between newlib and glibc
// in the last ulp). Single precision, ~1e-7 absolute, on the FPU (Cortex-M4F
// and SSE are both IEEE single): ~40 instructions, what the per-window SNR
// in centi-dB needs. (A double version would be soft-float on the M4F,
// ~2000 instructions, and nothing needs its precision.)
#pragma once

#include <stdint.h>
#include <string.h>

namespace vlp::fixed {

// log10(x) for x > 0 in single precision; -400 for x <= 0 or NaN, 38.6 for
// x beyond the float range.
inline float DeterministicLog10f(float x) {
  if (!(x > 0.0f)) return -400.0f;
  if (x > 3.4e38f) return 38.6f;
  uint32_t bits = 0;
  memcpy(&bits, &x, sizeof bits);
  int e = static_cast<int>((bits >> 23) & 0xFF);
  if (e == 0) {  // subnormal: scale up exactly first
    x *= 16777216.0f;  // 2^24
    memcpy(&bits, &x, sizeof bits);
    e = static_cast<int>((bits >> 23) & 0xFF) - 24;
  }
  e -= 127;
  bits = (bits & 0x007FFFFFu) | 0x3F800000u;  // m in [1, 2)
  float m = 0;
  memcpy(&m, &bits, sizeof m);
  if (m > 1.41421356f) {
    m *= 0.5f;
    ++e;
  }
  // ln(m) = 2 atanh(t), |t| < 0.1716: four odd terms leave t^8 / 9 < 1e-7.
  const float t = (m - 1.0f) / (m + 1.0f);
  const float t2 = t * t;
  float p = 1.0f / 7;
  p = p * t2 + 1.0f / 5;
  p = p * t2 + 1.0f / 3;
  p = p * t2 + 1.0f;
  constexpr float kLog10E = 0.434294482f;
  constexpr float kLog10Of2 = 0.301029996f;
  return 2.0f * t * p * kLog10E + static_cast<float>(e) * kLog10Of2;
}

}  // namespace vlp::fixed
