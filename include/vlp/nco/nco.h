// Numerically controlled oscillator: 32-bit phase accumulator, sine table
// with linear interpolation.
//
//   phase      : uint32, one turn = 2^32 (wraps exactly, no drift ever)
//   freq. word : round(f / fs * 2^32); resolution fs / 2^32 (0.23 mHz at 1 MS/s)
//   table      : 2^10 entries Q30; index = top 10 phase bits, the next 16 bits
//                interpolate. Interpolation error <= (2pi/1024)^2/8 = 4.7e-6
//                (-106 dBc); Q15 output rounding then dominates (spurs below
//                -90 dBc, measured in tests/core/nco).
#pragma once

#include <stdint.h>

#include "vlp/nco/sine_table.h"

namespace vlp::nco {

struct CosSin {
  int32_t cos;
  int32_t sin;
};

// Frequency word for f at sample rate fs; f in [0, fs/2). Double arithmetic
// once at configuration time (soft-float on the MCU, IEEE-exact on both).
constexpr uint32_t FrequencyWord(double frequency_hz, double sample_rate_hz) {
  const double turns = frequency_hz / sample_rate_hz;  // in [0, 0.5)
  const double word = turns * 4294967296.0 + 0.5;
  return word <= 0.0 ? 0u : (word >= 4294967295.0 ? 4294967295u : static_cast<uint32_t>(word));
}

// The frequency a word really produces.
constexpr double WordFrequency(uint32_t word, double sample_rate_hz) {
  return static_cast<double>(word) * sample_rate_hz / 4294967296.0;
}

// sin of a phase, Q30 (amplitude kSineAmplitude).
constexpr int32_t SinQ30(uint32_t phase) {
  const uint32_t index = phase >> (32 - kSineTableBits);
  const int32_t frac = static_cast<int32_t>((phase >> (16 - kSineTableBits)) & 0xFFFFu);
  const int32_t a = kSineTable.value[index];
  const int32_t b = kSineTable.value[index + 1];
  // |b - a| < 2^23, times 2^16: needs 64 bits.
  return a + static_cast<int32_t>((static_cast<int64_t>(b - a) * frac) >> 16);
}

constexpr CosSin CosSinQ30(uint32_t phase) {
  return {SinQ30(phase + (uint32_t{1} << 30)), SinQ30(phase)};
}

// Q30 -> Q15 with rounding (Q15 peak 32767: the int16 reference tables).
constexpr int16_t RoundQ30ToQ15(int32_t v) {
  return static_cast<int16_t>((v + (1 << 14)) >> 15);
}

// cos/sin of a phase to double precision, rounded to Q30 (error <= 2^-31).
// For constants computed once (Goertzel coefficients), where the table's
// interpolation error would shift the resonator's frequency. Uses only
// + - * /, so it is bit-identical on every target.
constexpr int32_t PreciseSinQ30(uint32_t phase) {
  const uint32_t octant = phase >> 29;
  const uint32_t rest = phase & ((uint32_t{1} << 29) - 1);
  const double r = 2.0 * detail::kPi * static_cast<double>(rest) / 4294967296.0;  // [0, pi/4)
  const double q = detail::kPi / 4 - r;
  double v = 0;
  switch (octant) {
    case 0: v = detail::SinSeries(r); break;
    case 1: v = detail::CosSeries(q); break;
    case 2: v = detail::CosSeries(r); break;
    case 3: v = detail::SinSeries(q); break;
    case 4: v = -detail::SinSeries(r); break;
    case 5: v = -detail::CosSeries(q); break;
    case 6: v = -detail::CosSeries(r); break;
    default: v = -detail::SinSeries(q); break;
  }
  return detail::RoundToInt32(kSineAmplitude * v);
}

constexpr CosSin PreciseCosSinQ30(uint32_t phase) {
  return {PreciseSinQ30(phase + (uint32_t{1} << 30)), PreciseSinQ30(phase)};
}

class Nco {
 public:
  constexpr Nco() = default;
  constexpr explicit Nco(uint32_t frequency_word, uint32_t phase = 0)
      : word_(frequency_word), phase_(phase) {}

  constexpr uint32_t frequency_word() const { return word_; }
  constexpr uint32_t phase() const { return phase_; }
  constexpr void set_phase(uint32_t phase) { phase_ = phase; }

  // Phase after n more samples (mod 2^32, exact).
  constexpr void Advance(uint32_t samples) { phase_ += word_ * samples; }

  // Current cos/sin (Q30), then one sample on.
  constexpr CosSin Next() {
    const CosSin v = CosSinQ30(phase_);
    phase_ += word_;
    return v;
  }

 private:
  uint32_t word_ = 0;
  uint32_t phase_ = 0;
};

}  // namespace vlp::nco
