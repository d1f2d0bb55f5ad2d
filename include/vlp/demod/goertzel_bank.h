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

#include "vlp/demod/amplitude.h"
#include "vlp/demod/bank_config.h"
#include "vlp/demod/channel_stats.h"
#include "vlp/demod/window_clock.h"
#include "vlp/demod/window_result.h"
#include "vlp/demod/window_taper.h"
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

template <class ResonatorKernel>
class BasicGoertzelBank {
 public:
  static constexpr uint32_t kChunkFrames = 32;
  static constexpr size_t kLanes = kMaxEmitters * kChannels;

  BasicGoertzelBank() = default;
  explicit BasicGoertzelBank(const BankConfig& config) { Configure(config); }

  void Configure(const BankConfig& config) {
    config_ = config;
    clock_ = WindowClock(config.window_samples);
    taper_ = WindowTaper(config.window_samples, config.taper_permille);
    const uint32_t low = static_cast<uint32_t>(-static_cast<int32_t>(config.clip_low));
    const uint32_t high = static_cast<uint32_t>(config.clip_high < 0 ? 0 : config.clip_high);
    // Samples beyond the rails are possible (they count as clipped), so the
    // format follows int16's full range unless the rails are narrower.
    const uint32_t max_abs = low > high ? low : high;
    input_shift_ = 21 - fixed::BitLength(max_abs > 32768u ? 32768u : max_abs);
    if (input_shift_ > 14) input_shift_ = 14;
    for (size_t k = 0; k < config_.num_emitters; ++k) {
      const uint32_t word = config_.emitter[k].frequency_word;
      const nco::CosSin cs = nco::PreciseCosSinQ30(word);
      cos_q30_[k] = cs.cos;
      sin_q30_[k] = cs.sin;
      const int64_t two_cos = int64_t{2} * cs.cos;  // Q30, |.| <= 2^31 - 2
      for (size_t c = 0; c < kChannels; ++c) two_cos_q30_[k * kChannels + c] = static_cast<int32_t>(two_cos);
    }
    ClearWindow();
  }

  const BankConfig& config() const { return config_; }
  const WindowClock& clock() const { return clock_; }
  uint32_t reference_scale() const { return uint32_t{1} << input_shift_; }

  template <class Sink>
  void Process(const AdcFrame* frames, size_t n, Sink&& sink) {
    while (n > 0) {
      const uint32_t position = clock_.position();
      const uint32_t len = static_cast<uint32_t>(
          Min3(n < clock_.remaining() ? n : clock_.remaining(), kChunkFrames - chunk_position_,
               taper_.next_boundary(position) - position));
      if (chunk_position_ == 0) chunk_start_ = static_cast<uint32_t>(clock_.now());
      PrepareInput(frames, len, position);
      Resonate(len);
      chunk_position_ += len;
      clipped_ += AccumulateChannelStats(frames, len, config_.clip_low, config_.clip_high, stats_);
      clock_.Advance(len, true);
      frames += len;
      n -= len;
      if (chunk_position_ == kChunkFrames || clock_.window_complete()) CloseChunk();
      if (clock_.window_complete()) EmitWindow(sink);
    }
  }

  // Lost frames (overrun): the open chunk is closed as it is, time moves on.
  template <class Sink>
  void Skip(uint64_t n, Sink&& sink) {
    if (chunk_position_ > 0) CloseChunk();
    while (n > 0) {
      const uint32_t len = static_cast<uint32_t>(n < clock_.remaining() ? n : clock_.remaining());
      clock_.Advance(len, false);
      n -= len;
      if (clock_.window_complete()) EmitWindow(sink);
    }
  }

 private:
  static constexpr size_t Min3(size_t a, size_t b, size_t c) {
    const size_t m = a < b ? a : b;
    return m < c ? m : c;
  }

  // The resonators' input for len frames (all tapered or none): held at
  // the rails, weighted by the taper, in Q(F).
  void PrepareInput(const AdcFrame* frames, uint32_t len, uint32_t position) {
    const int shift = input_shift_;
    const bool tapered = taper_.tapered(position);
    for (uint32_t t = 0; t < len; ++t) {
      const int32_t w = tapered ? taper_.WeightQ15(position + t) : WindowTaper::kUnitWeightQ15;
      weight_sum_q15_ += static_cast<uint32_t>(w);
      for (size_t c = 0; c < kChannels; ++c) {
        int32_t v = frames[t].ch[c];
        v = v < config_.clip_low ? config_.clip_low : (v > config_.clip_high ? config_.clip_high : v);
        input_[t][c] = tapered ? static_cast<int32_t>((int64_t{v} * w * (int64_t{1} << shift) + (1 << 14)) >> 15)
                               : v * (1 << shift);
      }
    }
  }

  void Resonate(uint32_t len) {
    ResonatorKernel::Run(input_, len, two_cos_q30_, s1_, s2_, size_t{config_.num_emitters} * kChannels);
  }

  // Z += (s1 - e^{-jw} s2) e^{-jw(t0 + L - 1)} for every lane; restart.
  void CloseChunk() {
    for (size_t k = 0; k < config_.num_emitters; ++k) {
      const uint32_t word = config_.emitter[k].frequency_word;
      const nco::CosSin rot = nco::CosSinQ30(word * (chunk_start_ + chunk_position_ - 1));
      for (size_t c = 0; c < kChannels; ++c) {
        const size_t l = k * kChannels + c;
        const int64_t s1 = s1_[l], s2 = s2_[l];
        const int64_t re = s1 - ((cos_q30_[k] * s2 + (int64_t{1} << 29)) >> 30);
        const int64_t im = (sin_q30_[k] * s2 + (int64_t{1} << 29)) >> 30;
        // (re + j im)(cos - j sin) = (re cos + im sin) + j (im cos - re sin)
        ChannelIq& z = acc_[k][c];
        z.i += fixed::MulQ30Round(re, rot.cos) + fixed::MulQ30Round(im, rot.sin);
        z.q += fixed::MulQ30Round(im, rot.cos) - fixed::MulQ30Round(re, rot.sin);
        s1_[l] = 0;
        s2_[l] = 0;
      }
    }
    chunk_position_ = 0;
  }

  template <class Sink>
  void EmitWindow(Sink& sink) {
    WindowResult r;
    r.window_samples = clock_.window_samples();
    r.first_sample = clock_.window_start();
    r.window_index = static_cast<uint32_t>(r.first_sample / r.window_samples);
    r.missing_samples = clock_.missing();
    r.clipped_samples = clipped_;
    r.reference_scale = reference_scale();
    r.weight_sum_q15 = weight_sum_q15_;
    r.num_emitters = config_.num_emitters;
    for (size_t k = 0; k < config_.num_emitters; ++k) {
      r.emitter[k].id = config_.emitter[k].id;
      for (size_t c = 0; c < kChannels; ++c) {
        r.emitter[k].channel[c] = acc_[k][c];
        r.emitter[k].amplitude_q8[c] = AmplitudeQ8(acc_[k][c], r.weight_sum_q15, r.reference_scale);
      }
    }
    for (size_t c = 0; c < kChannels; ++c) r.stats[c] = stats_[c];
    sink(static_cast<const WindowResult&>(r));
    clock_.StartNextWindow();
    ClearWindow();
  }

  void ClearWindow() {
    for (auto& v : s1_) v = 0;
    for (auto& v : s2_) v = 0;
    for (auto& e : acc_)
      for (auto& z : e) z = ChannelIq{};
    for (auto& s : stats_) s = ChannelStats{};
    clipped_ = 0;
    chunk_position_ = 0;
    weight_sum_q15_ = 0;
  }

  BankConfig config_{};
  WindowClock clock_{};
  WindowTaper taper_{};
  uint64_t weight_sum_q15_ = 0;
  int32_t input_[kChunkFrames][kChannels] = {};
  int input_shift_ = 5;
  int32_t cos_q30_[kMaxEmitters] = {};
  int32_t sin_q30_[kMaxEmitters] = {};
  int32_t two_cos_q30_[kLanes] = {};  // per lane, so the inner loop is uniform
  int32_t s1_[kLanes] = {};
  int32_t s2_[kLanes] = {};
  uint32_t chunk_position_ = 0;
  uint32_t chunk_start_ = 0;
  ChannelIq acc_[kMaxEmitters][kChannels] = {};
  ChannelStats stats_[kChannels] = {};
  uint32_t clipped_ = 0;
};

// The bank with the portable kernel (what the firmware and, unless it picks
// a SIMD kernel, the host replay run).
using GoertzelBank = BasicGoertzelBank<PortableResonatorKernel>;

}  // namespace vlp::demod
