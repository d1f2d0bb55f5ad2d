// log10 built from + - * / only, so the soft-float MCU and the host give the
// same bits (libm's log10 differs between newlib and glibc in the last ulp).
// Accuracy ~1e-12 relative: far below the centi-dB resolution it feeds.
#pragma once

namespace vlp::fixed {

// log10(x) for x > 0; returns -400 for x <= 0 (a floor below any real SNR).
constexpr double DeterministicLog10(double x) {
  if (!(x > 0.0)) return -400.0;
  // x = m * 2^e with m in [1, 2): exact scaling by powers of two.
  int e = 0;
  while (x >= 2.0) {
    x *= 0.5;
    ++e;
  }
  while (x < 1.0) {
    x *= 2.0;
    --e;
  }
  // ln(m) = 2 atanh(t), t = (m-1)/(m+1) in [0, 1/3): series converges fast.
  const double t = (x - 1.0) / (x + 1.0);
  const double t2 = t * t;
  double term = t;
  double sum = 0.0;
  for (int k = 1; k < 60; k += 2) {
    sum += term / k;
    term *= t2;
  }
  constexpr double kLn2 = 0.69314718055994530942;
  constexpr double kLn10 = 2.30258509299404568402;
  return (2.0 * sum + e * kLn2) / kLn10;
}

}  // namespace vlp::fixed
