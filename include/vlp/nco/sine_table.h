// Full-period sine table for the NCO, built at compile time.
// kSineTable[i] = round(kSineAmplitude * sin(2*pi*i / kSineTableSize)), Q30,
// with one guard entry so that interpolation never wraps.
// The series below uses only + - * /, which GCC folds in IEEE double on every
// target: the MCU and host images hold the same table.
#pragma once

#include <stddef.h>
#include <stdint.h>

namespace vlp::nco {

inline constexpr int kSineTableBits = 10;
inline constexpr size_t kSineTableSize = size_t{1} << kSineTableBits;
inline constexpr int32_t kSineAmplitude = (int32_t{1} << 30) - 1;  // Q30, never 1.0 exactly

namespace detail {

constexpr double kPi = 3.14159265358979323846;

// Taylor series, |x| <= pi/4: 13 terms reach double precision.
constexpr double SinSeries(double x) {
  double term = x, sum = x;
  for (int k = 1; k < 13; ++k) {
    term *= -x * x / ((2 * k) * (2 * k + 1));
    sum += term;
  }
  return sum;
}
constexpr double CosSeries(double x) {
  double term = 1.0, sum = 1.0;
  for (int k = 1; k < 13; ++k) {
    term *= -x * x / ((2 * k - 1) * (2 * k));
    sum += term;
  }
  return sum;
}

// sin(2 pi phase / 2^32) in double, by octant symmetry: the one series
// evaluation behind the sine table, nco::PreciseSinQ30 and the Goertzel
// coefficients (so all three agree to the bit on every target).
constexpr double SinOfPhase(uint32_t phase) {
  const uint32_t octant = phase >> 29;
  const uint32_t rest = phase & ((uint32_t{1} << 29) - 1);
  const double r = 2.0 * kPi * static_cast<double>(rest) / 4294967296.0;  // [0, pi/4)
  const double q = kPi / 4 - r;  // for the odd octants, measured from the next octant
  switch (octant) {
    case 0: return SinSeries(r);
    case 1: return CosSeries(q);
    case 2: return CosSeries(r);
    case 3: return SinSeries(q);
    case 4: return -SinSeries(r);
    case 5: return -CosSeries(q);
    case 6: return -CosSeries(r);
    default: return -SinSeries(q);
  }
}

constexpr int32_t RoundToInt32(double v) {
  return v >= 0 ? static_cast<int32_t>(v + 0.5) : -static_cast<int32_t>(-v + 0.5);
}

struct SineTable {
  int32_t value[kSineTableSize + 1];
};

constexpr SineTable MakeSineTable() {
  SineTable t{};
  for (size_t i = 0; i < kSineTableSize; ++i) {
    // Entry i is the phase i 2^(32 - bits): the same double as 2 pi i / size.
    t.value[i] = RoundToInt32(kSineAmplitude * SinOfPhase(static_cast<uint32_t>(i) << (32 - kSineTableBits)));
  }
  t.value[kSineTableSize] = t.value[0];
  return t;
}

}  // namespace detail

inline constexpr detail::SineTable kSineTable = detail::MakeSineTable();

}  // namespace vlp::nco
