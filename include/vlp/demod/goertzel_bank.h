// FDMA Goertzel bank: K emitters x 4 channels. Same interface and
// WindowResult as the IQ bank.
//
// The resonator runs over chunks of kChunkFrames samples (aligned to the
// window start, the last one shorter) and restarts for each, so its state
// stays in 32 bits — one 32x32->64 multiply per step, what an MCU does in
// one instruction (SMMULR-class) and a host vectorises. Each chunk's result
// Z' = s[L-1] - e^{-jw} s[L-2] = e^{jw(L-1)} sum_u x[t0+u] e^{-jwu} is
// rotated by the exact NCO phase e^{-jw(t0+L-1)} and added to the window.
//
// Formats (docs/fixed-point.md):
//   input    x << F, F = 21 - bits(max |rail|): 5 for 16-bit input, 9 for a
//            12-bit ADC; Z's scale is 2^F (WindowResult::reference_scale).
//            The feedback's rounding acts as input noise of 0.29 * 2^-F LSB.
//   2cos(w)  Q30 int32 (rounded from double precision); within a 32-sample
//            chunk its error moves the phase by < 32 * 2^-30 / sin(w) rad
//   state    int32: |s[t]| <= |x|max 2^F sum_{u<=t}(u+1) <= 2^(F+bits) 528 < 2^31
//   chunk Z' int64, window Z int64 (|Z| <= 2^(15+F) N < 2^40)
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "vlp/demod/bank_config.h"
#include "vlp/demod/channel_stats.h"
#include "vlp/demod/chunked_window_bank.h"
#include "vlp/fixed/fixed_math.h"
#include "vlp/nco/nco.h"
#include "vlp/ring/adc_frame.h"

namespace vlp::demod {

// One Goertzel step for every lane (lane = emitter * 4 + channel), over len
// samples: s = input[t][lane % 4] + round(coefficient * s1 / 2^30) - s2.
// The interface BasicGoertzelBank is templated on; a faster kernel (host
// SIMD, MCU assembly) must give the same bits (tests/core/demod).
struct PortableResonatorKernel {
  static void Run(const int32_t (*input)[kChannels], uint32_t len, const int32_t* coefficient,
                  int32_t* s1_state, int32_t* s2_state, size_t lanes) {
    // Eight lanes (two emitters x four channels) advance together, their
    // state in locals: independent chains, and a fixed-width inner loop that
    // compilers vectorise (callers pad the lane arrays to a multiple of 8).
    constexpr size_t kGroup = 2 * kChannels;
    for (size_t g = 0; g < lanes; g += kGroup) {
      int32_t s1[kGroup], s2[kGroup], c[kGroup];
      for (size_t l = 0; l < kGroup; ++l) {
        s1[l] = s1_state[g + l];
        s2[l] = s2_state[g + l];
        c[l] = coefficient[g + l];
      }
      for (uint32_t t = 0; t < len; ++t) {
        for (size_t l = 0; l < kGroup; ++l) {
          const int32_t feedback =
              static_cast<int32_t>((static_cast<int64_t>(c[l]) * s1[l] + (int64_t{1} << 29)) >> 30);
          const int32_t s = input[t][l % kChannels] + feedback - s2[l];
          s2[l] = s1[l];
          s1[l] = s;
        }
      }
      for (size_t l = 0; l < kGroup; ++l) {
        s1_state[g + l] = s1[l];
        s2_state[g + l] = s2[l];
      }
    }
  }
};

template <class ResonatorKernel, class StatsKernel = PortableChannelStats>
class BasicGoertzelBank
    : public ChunkedWindowBank<BasicGoertzelBank<ResonatorKernel, StatsKernel>, 32, StatsKernel> {
  using Base = ChunkedWindowBank<BasicGoertzelBank<ResonatorKernel, StatsKernel>, 32, StatsKernel>;
  friend Base;

 public:
  using Base::kChunkFrames;
  static constexpr size_t kLanes = kMaxEmitters * kChannels;

  BasicGoertzelBank() = default;
  explicit BasicGoertzelBank(const BankConfig& config) { Configure(config); }

  void Configure(const BankConfig& config) {
    Base::ConfigureWindows(config);
    num_emitters_ = config.num_emitters;
    clip_low_ = config.clip_low;
    clip_high_ = config.clip_high;
    const uint32_t low = static_cast<uint32_t>(-static_cast<int32_t>(config.clip_low));
    const uint32_t high = static_cast<uint32_t>(config.clip_high < 0 ? 0 : config.clip_high);
    // Samples beyond the rails are held at the rail (and counted as
    // clipped), so the format follows the rails.
    const uint32_t max_abs = low > high ? low : high;
    input_shift_ = 21 - fixed::BitLength(max_abs > 32768u ? 32768u : max_abs);
    if (input_shift_ > 14) input_shift_ = 14;
    for (size_t k = 0; k < num_emitters_; ++k) {
      word_[k] = config.emitter[k].frequency_word;
      const nco::CosSin cs = nco::PreciseCosSinQ30(word_[k]);
      cos_q30_[k] = cs.cos;
      sin_q30_[k] = cs.sin;
      const int64_t two_cos = int64_t{2} * cs.cos;  // Q30, |.| <= 2^31 - 2
      for (size_t c = 0; c < kChannels; ++c) two_cos_q30_[k * kChannels + c] = static_cast<int32_t>(two_cos);
    }
    for (auto& v : s1_) v = 0;
    for (auto& v : s2_) v = 0;
  }

  uint32_t reference_scale() const { return uint32_t{1} << input_shift_; }

 private:
  // The resonators' input (held at the rails, weighted, in Q(F)), then the
  // resonators over it.
  uint32_t MixSegment(const AdcFrame* frames, uint32_t len, const int32_t* weights,
                      uint32_t /*chunk_position*/) {
    const int shift = input_shift_;
    if (weights != nullptr) {
      for (uint32_t t = 0; t < len; ++t) {
        for (size_t c = 0; c < kChannels; ++c) {
          const int64_t v = Clamp(frames[t].ch[c]);
          input_[t][c] = static_cast<int32_t>((v * weights[t] * (int64_t{1} << shift) + (1 << 14)) >> 15);
        }
      }
    } else {
      for (uint32_t t = 0; t < len; ++t) {
        for (size_t c = 0; c < kChannels; ++c) input_[t][c] = Clamp(frames[t].ch[c]) * (1 << shift);
      }
    }
    ResonatorKernel::Run(input_, len, two_cos_q30_, s1_, s2_, num_emitters_ * kChannels);
    return Base::AccumulateStats(frames, len);
  }

  int32_t Clamp(int32_t v) const { return v < clip_low_ ? clip_low_ : (v > clip_high_ ? clip_high_ : v); }

  // Z += (s1 - e^{-jw} s2) e^{-jw(t0 + L - 1)} for every lane; restart.
  void CloseChunk(uint32_t chunk_start, uint32_t chunk_length) {
    auto& sums = Base::window_sums();
    for (size_t k = 0; k < num_emitters_; ++k) {
      const nco::CosSin rot = nco::CosSinQ30(word_[k] * (chunk_start + chunk_length - 1));
      for (size_t c = 0; c < kChannels; ++c) {
        const size_t l = k * kChannels + c;
        const int64_t s1 = s1_[l], s2 = s2_[l];
        const int64_t re = s1 - ((cos_q30_[k] * s2 + (int64_t{1} << 29)) >> 30);
        const int64_t im = (sin_q30_[k] * s2 + (int64_t{1} << 29)) >> 30;
        // (re + j im)(cos - j sin) = (re cos + im sin) + j (im cos - re sin)
        sums[k][c].i += fixed::MulQ30Round(re, rot.cos) + fixed::MulQ30Round(im, rot.sin);
        sums[k][c].q += fixed::MulQ30Round(im, rot.cos) - fixed::MulQ30Round(re, rot.sin);
        s1_[l] = 0;
        s2_[l] = 0;
      }
    }
  }

  size_t num_emitters_ = 0;
  int16_t clip_low_ = -32768;
  int16_t clip_high_ = 32767;
  int input_shift_ = 5;
  uint32_t word_[kMaxEmitters] = {};
  int32_t cos_q30_[kMaxEmitters] = {};
  int32_t sin_q30_[kMaxEmitters] = {};
  int32_t two_cos_q30_[kLanes] = {};  // per lane, so the kernel's loop is uniform
  int32_t s1_[kLanes] = {};
  int32_t s2_[kLanes] = {};
  int32_t input_[kChunkFrames][kChannels] = {};
};

// The bank with the portable kernel (what the firmware and, unless it picks
// a SIMD kernel, the host replay run).
using GoertzelBank = BasicGoertzelBank<PortableResonatorKernel>;

}  // namespace vlp::demod
