// The Goertzel bank's hot loop (BasicGoertzelBank, goertzel_bank.h): the
// resonators over a run of samples, then each run's result rotated to
// absolute time and added to the window sums, the states back to rest. Its
// reference arithmetic (ResonatorStep, ChunkPhasorQ30, RotateQ30) and the
// portable kernel every faster one (host SIMD, MCU assembly) must equal to
// the bit (tests/host/kernels, and the fw-qemu runs against the host replay).
// Formats: goertzel_bank.h and docs/fixed-point.md.
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "vlp/demod/window_result.h"
#include "vlp/nco/nco.h"
#include "vlp/nco/sine_table.h"
#include "vlp/ring/adc_frame.h"

namespace vlp::demod {

// nco::CosSinQ30(phase), the same integers, written with 32x32->64
// products only (each operand below is within int32: |residual| <= 2^21,
// |d| < 2^23, table entries <= 2^30), which a Cortex-M4 does in one SMULL.
constexpr nco::CosSin ChunkPhasorQ30(uint32_t phase) {
  constexpr int kIndexShift = 32 - nco::kSineTableBits;
  const uint32_t index = (phase + (uint32_t{1} << (kIndexShift - 1))) >> kIndexShift;
  const int32_t residual = static_cast<int32_t>(phase - (index << kIndexShift));
  const uint32_t i = index & (nco::kSineTableSize - 1);
  const int32_t s0 = nco::kSineTable.value[i];
  const int32_t c0 = nco::kSineTable.value[(i + nco::kSineTableSize / 4) & (nco::kSineTableSize - 1)];
  constexpr int32_t kPiQ29 = 1686629713;  // as in CosSinQ30
  const int32_t d = static_cast<int32_t>((int64_t{residual} * kPiQ29 + (int64_t{1} << 28)) >> 29);
  const int32_t half_d2 = static_cast<int32_t>((int64_t{d} * d + (int64_t{1} << 31)) >> 32);
  const int64_t sin = s0 + ((int64_t{d} * c0 + (int64_t{1} << 30)) >> 31) -
                      ((int64_t{half_d2} * s0 + (int64_t{1} << 30)) >> 31);
  const int64_t cos = c0 - ((int64_t{d} * s0 + (int64_t{1} << 30)) >> 31) -
                      ((int64_t{half_d2} * c0 + (int64_t{1} << 30)) >> 31);
  return {static_cast<int32_t>(cos), static_cast<int32_t>(sin)};
}

// p e^{j step} in Q30, rounded (each part < 2^31 * 2^30 before the shift):
// the phasor one sample on, 2^-31 from CosSinQ30's own (plus its 4.8e-9).
constexpr nco::CosSin RotateQ30(nco::CosSin p, nco::CosSin step) {
  const int32_t minus_sin = -p.sin;
  return {static_cast<int32_t>((int64_t{p.cos} * step.cos + int64_t{minus_sin} * step.sin + (int64_t{1} << 29)) >> 30),
          static_cast<int32_t>((int64_t{p.sin} * step.cos + int64_t{p.cos} * step.sin + (int64_t{1} << 29)) >> 30)};
}

// One resonator step, the reference arithmetic every kernel reproduces.
constexpr int32_t ResonatorStep(int32_t x, int32_t s1, int32_t s2, int32_t integer, int32_t fraction_q32) {
  const int64_t feedback = int64_t{integer} * s1 + ((int64_t{fraction_q32} * s1 + (int64_t{1} << 31)) >> 32);
  // Within int32 by the headroom above; outside it, every kernel wraps alike.
  return static_cast<int32_t>(static_cast<uint32_t>(static_cast<uint64_t>(int64_t{x} - s2 + feedback)));
}

// The resonators of lanes 0..lanes-1 (lane = emitter * 4 + channel) over len
// samples from the states given: lane l reads input[t][l % 4] and has
// coefficient (coefficient[2l], coefficient[2l+1]) = (integer, Q32 fraction),
// s1_state = s[t-1], s2_state = s[t-2]. The interface BasicGoertzelBank is
// templated on; a faster kernel (host SIMD, MCU assembly) must give the same
// bits (tests/host/kernels, and the fw-qemu runs against the host replay).
struct PortableResonateRotateKernel {
  static void Run(const int32_t (*input)[kChannels], uint32_t len, const int32_t* coefficient,
                  int32_t* s1_state, int32_t* s2_state, size_t lanes) {
    for (size_t l = 0; l < lanes; ++l) {
      const int32_t integer = coefficient[2 * l], fraction = coefficient[2 * l + 1];
      int32_t s1 = s1_state[l], s2 = s2_state[l];
      for (uint32_t t = 0; t < len; ++t) {
        const int32_t s = ResonatorStep(input[t][l % kChannels], s1, s2, integer, fraction);
        s2 = s1;
        s1 = s;
      }
      s1_state[l] = s1;
      s2_state[l] = s2;
    }
  }

  // The same over int16 rows, x = row[c * stride + t] * 2^shift (the
  // statistics split's rows, held at the rails): what Run gives on that
  // int32 input. A kernel whose RunsRows(shift) is false gets the int32
  // input instead.
  static constexpr bool RunsRows(int /*shift*/) { return true; }
  static void RunRows(const int16_t* channel0, size_t stride, int shift, uint32_t len, const int32_t* coefficient,
                      int32_t* s1_state, int32_t* s2_state, size_t lanes) {
    const int32_t scale = int32_t{1} << shift;
    for (size_t l = 0; l < lanes; ++l) {
      const int16_t* row = channel0 + (l % kChannels) * stride;
      const int32_t integer = coefficient[2 * l], fraction = coefficient[2 * l + 1];
      int32_t s1 = s1_state[l], s2 = s2_state[l];
      for (uint32_t t = 0; t < len; ++t) {
        const int32_t s = ResonatorStep(row[t] * scale, s1, s2, integer, fraction);
        s2 = s1;
        s1 = s;
      }
      s1_state[l] = s1;
      s2_state[l] = s2;
    }
  }

  // Each run's result into the window: for emitters k < count, P0 =
  // ChunkPhasorQ30(word[k] last) (last: the run's last sample) and P1 =
  // RotateQ30(P0, step[k]), then for its lanes l = 4k + c
  //   sums[k][c] += s1[l] conj(P0) - s2[l] conj(P1)
  // (32x32 products, sums below 2^62, rounded to 2^F units) and the
  // states back to rest.
  static void AddRuns(uint32_t last, const uint32_t* word, const nco::CosSin* step, int32_t* s1, int32_t* s2,
                      ChannelIq (*sums)[kChannels], size_t count) {
    for (size_t k = 0; k < count; ++k) {
      const nco::CosSin p0 = ChunkPhasorQ30(word[k] * last);
      const nco::CosSin p1 = RotateQ30(p0, step[k]);
      const int32_t minus_cos1 = -p1.cos, minus_sin0 = -p0.sin;  // |.| <= 2^30
      for (size_t c = 0; c < kChannels; ++c) {
        const size_t l = k * kChannels + c;
        const int32_t a = s1[l], b = s2[l];
        sums[k][c].i += (int64_t{a} * p0.cos + int64_t{b} * minus_cos1 + (int64_t{1} << 29)) >> 30;
        sums[k][c].q += (int64_t{a} * minus_sin0 + int64_t{b} * p1.sin + (int64_t{1} << 29)) >> 30;
        s1[l] = 0;
        s2[l] = 0;
      }
    }
  }
};

}  // namespace vlp::demod
