// Numerically controlled oscillator: 32-bit phase accumulator, sine table
// with linear interpolation.
//
//   phase      : uint32, one turn = 2^32 (wraps exactly, no drift ever)
//   freq. word : round(f / fs * 2^32); resolution fs / 2^32 (0.23 mHz at 1 MS/s)
//   table      : 2^10 entries Q30; nearest entry plus a second-order Taylor
//                step over the remaining 22 phase bits: error <= 4.8e-9
//                (-166 dBc), a few Q30 LSB. The Q15 reference tables' rounding
//                then dominates (spurs measured in tests/core/nco).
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

// cos and sin of a phase, Q30 (amplitude kSineAmplitude): the nearest table
// entry (s0, c0) and a second-order Taylor step over the residual angle d
// (|d| <= pi/1024): sin = s0 + d c0 - d^2/2 s0, cos = c0 - d s0 - d^2/2 c0.
// Truncation error <= d^3/6 = 4.8e-9 (-166 dBc); integer arithmetic only.
constexpr CosSin CosSinQ30(uint32_t phase) {
  constexpr int kIndexShift = 32 - kSineTableBits;
  const uint32_t index = (phase + (uint32_t{1} << (kIndexShift - 1))) >> kIndexShift;  // nearest
  const int32_t residual = static_cast<int32_t>(phase - (index << kIndexShift));  // |.| <= 2^21
  const uint32_t i = index & (kSineTableSize - 1);
  const int64_t s0 = kSineTable.value[i];
  const int64_t c0 = kSineTable.value[(i + kSineTableSize / 4) & (kSineTableSize - 1)];
  // d in Q31 radians: residual turns 2^-32 * 2 pi * 2^31 = residual * pi.
  constexpr int64_t kPiQ29 = 1686629713;  // round(pi * 2^29)
  const int64_t d = (residual * kPiQ29 + (int64_t{1} << 28)) >> 29;      // |d| < 2^23
  const int64_t half_d2 = (d * d + (int64_t{1} << 31)) >> 32;              // d^2/2, Q31
  const int64_t sin = s0 + ((d * c0 + (int64_t{1} << 30)) >> 31) - ((half_d2 * s0 + (int64_t{1} << 30)) >> 31);
  const int64_t cos = c0 - ((d * s0 + (int64_t{1} << 30)) >> 31) - ((half_d2 * c0 + (int64_t{1} << 30)) >> 31);
  return {static_cast<int32_t>(cos), static_cast<int32_t>(sin)};
}

// Q30 (peak 2^30 - 1) -> int16 with peak exactly 32767, rounded: the IQ
// bank's reference tables, whose scale is then 32767 and |x * r| < 2^30
// for every int16 sample x.
constexpr int16_t RoundQ30ToQ15(int32_t v) {
  return static_cast<int16_t>((static_cast<int64_t>(v) * 32767 + (int64_t{1} << 29)) >> 30);
}

// cos/sin of a phase to double precision, rounded to Q30 (error <= 2^-31).
// For constants computed once (Goertzel coefficients), where the table's
// interpolation error would shift the resonator's frequency. Uses only
// + - * /, so it is bit-identical on every target.
constexpr int32_t PreciseSinQ30(uint32_t phase) {
  return detail::RoundToInt32(kSineAmplitude * detail::SinOfPhase(phase));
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
