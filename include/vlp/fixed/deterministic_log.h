// log10 built from + - * / and exact bit manipulation only, so the MCU and
// the host give the same bits (libm's log10 differs between newlib and glibc
// in the last ulp). Two precisions:
//   DeterministicLog10   double, ~1e-15 relative, about 25 double operations
//                        (soft-float on the Cortex-M4F: ~2000 instructions);
//   DeterministicLog10f  single, ~1e-7 absolute, on the FPU (Cortex-M4F and
//                        SSE are both IEEE single): ~40 instructions, what
//                        the per-window SNR in centi-dB needs.
#pragma once

#include <stdint.h>
#include <string.h>

namespace vlp::fixed {

// log10(x) for x > 0; returns -400 for x <= 0 or NaN (a floor below any real SNR).
inline double DeterministicLog10(double x) {
  if (!(x > 0.0) || x > 1.7e308) return x > 1.7e308 ? 308.0 : -400.0;
  // x = m * 2^e with m in [sqrt(1/2), sqrt(2)): exponent from the bits.
  uint64_t bits = 0;
  memcpy(&bits, &x, sizeof bits);
  int e = static_cast<int>((bits >> 52) & 0x7FF);
  if (e == 0) {  // subnormal: scale up exactly first
    x *= 18014398509481984.0;  // 2^54
    memcpy(&bits, &x, sizeof bits);
    e = static_cast<int>((bits >> 52) & 0x7FF) - 54;
  }
  e -= 1023;
  bits = (bits & 0x000FFFFFFFFFFFFFull) | 0x3FF0000000000000ull;  // m in [1, 2)
  double m = 0;
  memcpy(&m, &bits, sizeof m);
  if (m > 1.4142135623730950488) {
    m *= 0.5;
    ++e;
  }
  // ln(m) = 2 atanh(t), t = (m-1)/(m+1), |t| < 0.1716: t^2 < 0.0295, so nine
  // odd terms reach 0.0295^9 / 19 ~ 1e-15.
  const double t = (m - 1.0) / (m + 1.0);
  const double t2 = t * t;
  double p = 1.0 / 19;
  p = p * t2 + 1.0 / 17;
  p = p * t2 + 1.0 / 15;
  p = p * t2 + 1.0 / 13;
  p = p * t2 + 1.0 / 11;
  p = p * t2 + 1.0 / 9;
  p = p * t2 + 1.0 / 7;
  p = p * t2 + 1.0 / 5;
  p = p * t2 + 1.0 / 3;
  p = p * t2 + 1.0;
  constexpr double kLog10E = 0.43429448190325182765;   // 1 / ln 10
  constexpr double kLog10Of2 = 0.30102999566398119521;
  return 2.0 * t * p * kLog10E + e * kLog10Of2;
}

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
