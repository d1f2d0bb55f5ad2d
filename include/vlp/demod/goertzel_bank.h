// FDMA Goertzel bank: K emitters x 4 channels, one resonator per pair,
// restarted every window. Same interface and WindowResult as the IQ bank.
//
// Recursion  s[t] = (x[t] << 8) + 2 cos(w) s[t-1] - s[t-2]
//   input    int16 shifted to Q8 (8 fraction bits keep the rounding noise of
//            the recursion 48 dB below one input LSB)
//   2cos(w)  written as +-(2 - e), e = 4 sin^2(w/2) (or 4 cos^2(w/2) above
//            fs/4), e held as a 31-bit mantissa with its own shift (up to
//            2^-62): a plain Q30 coefficient moves the resonance by
//            2^-31/sin(w) rad/sample, 0.08 rad over 2^20 samples at 1 kHz;
//            this keeps the relative frequency error below 2^-31.
//   state    int64. |s[t]| <= 2^23 * sum|U_t(cos w)| <= 2^23 * t * min(t, 1/sin w);
//            for N <= 2^20 and f >= fs * 2^-20 that stays below 2^62.
// At the window end Z' = s[N-1] - e^{-jw} s[N-2] = e^{jw(N-1)} Z, rotated back
// by the exact NCO phase so that I/Q are phase-comparable with the IQ bank.
// Z's scale is 256 (Q8), see WindowResult::reference_scale.
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "vlp/demod/amplitude.h"
#include "vlp/demod/bank_config.h"
#include "vlp/demod/channel_stats.h"
#include "vlp/demod/window_clock.h"
#include "vlp/demod/window_result.h"
#include "vlp/fixed/fixed_math.h"
#include "vlp/nco/nco.h"
#include "vlp/ring/adc_frame.h"

namespace vlp::demod {

class GoertzelBank {
 public:
  static constexpr uint32_t kReferenceScale = 256;  // Q8 input
  static constexpr int kInputShift = 8;

  GoertzelBank() = default;
  explicit GoertzelBank(const BankConfig& config) { Configure(config); }

  void Configure(const BankConfig& config) {
    config_ = config;
    clock_ = WindowClock(config.window_samples);
    for (size_t k = 0; k < config_.num_emitters; ++k) {
      const uint32_t word = config_.emitter[k].frequency_word;
      const nco::CosSin cs = nco::PreciseCosSinQ30(word);
      cos_q30_[k] = cs.cos;
      sin_q30_[k] = cs.sin;
      coefficient_[k] = MakeCoefficient(word);
    }
    ClearWindow();
  }

  const BankConfig& config() const { return config_; }
  const WindowClock& clock() const { return clock_; }

  template <class Sink>
  void Process(const AdcFrame* frames, size_t n, Sink&& sink) {
    while (n > 0) {
      const uint32_t len = static_cast<uint32_t>(n < clock_.remaining() ? n : clock_.remaining());
      for (size_t k = 0; k < config_.num_emitters; ++k) Resonate(k, frames, len);
      clipped_ += AccumulateChannelStats(frames, len, config_.clip_low, config_.clip_high, stats_);
      clock_.Advance(len, true);
      frames += len;
      n -= len;
      if (clock_.window_complete()) EmitWindow(sink);
    }
  }

  // Lost frames: the resonators see zeros (time, and so phase, moves on).
  template <class Sink>
  void Skip(uint64_t n, Sink&& sink) {
    while (n > 0) {
      const uint32_t len = static_cast<uint32_t>(n < clock_.remaining() ? n : clock_.remaining());
      for (size_t k = 0; k < config_.num_emitters; ++k) {
        for (uint32_t t = 0; t < len; ++t) {
          for (size_t c = 0; c < kChannels; ++c) Step(k, c, 0);
        }
      }
      clock_.Advance(len, false);
      n -= len;
      if (clock_.window_complete()) EmitWindow(sink);
    }
  }

 private:
  // 2 cos(w) = sign (2 - mantissa / 2^shift).
  struct Coefficient {
    int32_t sign = 1;
    int32_t mantissa = 0;
    int shift = 0;
  };

  static constexpr Coefficient MakeCoefficient(uint32_t word) {
    // w/2 (below fs/4) or pi/2 - w/2 (above), both in [0, pi/4].
    const bool low = word <= (uint32_t{1} << 30);
    const double half_angle = nco::detail::kPi * static_cast<double>(word) / 4294967296.0;
    const double arg = low ? half_angle : nco::detail::kPi / 2 - half_angle;
    const double sn = nco::detail::SinSeries(arg);
    double e = 4 * sn * sn;  // in [0, 2]
    Coefficient co;
    co.sign = low ? 1 : -1;
    int shift = 0;
    while (shift < 62 && e * 2 < 2147483648.0 && e > 0) {
      e *= 2;  // exact
      ++shift;
    }
    co.shift = shift;
    co.mantissa = static_cast<int32_t>(e + 0.5 < 2147483647.0 ? e + 0.5 : 2147483647.0);
    return co;
  }

  static int64_t TwoCosTimes(const Coefficient& co, int64_t s) {
    return co.sign * (2 * s - fixed::MulShift(s, co.mantissa, co.shift));
  }

  void Step(size_t k, size_t c, int64_t input_q8) {
    const int64_t s = input_q8 + TwoCosTimes(coefficient_[k], s1_[k][c]) - s2_[k][c];
    s2_[k][c] = s1_[k][c];
    s1_[k][c] = s;
  }

  void Resonate(size_t k, const AdcFrame* frames, uint32_t len) {
    const Coefficient co = coefficient_[k];
    for (size_t c = 0; c < kChannels; ++c) {
      int64_t s1 = s1_[k][c], s2 = s2_[k][c];
      for (uint32_t t = 0; t < len; ++t) {
        const int64_t s = (int64_t{frames[t].ch[c]} * (1 << kInputShift)) + TwoCosTimes(co, s1) - s2;
        s2 = s1;
        s1 = s;
      }
      s1_[k][c] = s1;
      s2_[k][c] = s2;
    }
  }

  template <class Sink>
  void EmitWindow(Sink& sink) {
    WindowResult r;
    r.window_samples = clock_.window_samples();
    r.first_sample = clock_.window_start();
    r.window_index = static_cast<uint32_t>(r.first_sample / r.window_samples);
    r.missing_samples = clock_.missing();
    r.clipped_samples = clipped_;
    r.reference_scale = kReferenceScale;
    r.num_emitters = config_.num_emitters;
    const uint32_t n_eff = r.effective_samples();
    const uint32_t n = r.window_samples;
    for (size_t k = 0; k < config_.num_emitters; ++k) {
      r.emitter[k].id = config_.emitter[k].id;
      const uint32_t word = config_.emitter[k].frequency_word;
      // Z' = s1 - (cos w - j sin w) s2 ; Z = Z' e^{-jw(N-1)}, then e^{-j w t0}
      // for the window's absolute start, as the IQ bank does.
      const uint32_t back = word * (n - 1) + word * static_cast<uint32_t>(r.first_sample);
      const nco::CosSin rot = nco::CosSinQ30(back);
      for (size_t c = 0; c < kChannels; ++c) {
        const int64_t re = s1_[k][c] - fixed::MulQ30Round(s2_[k][c], cos_q30_[k]);
        const int64_t im = fixed::MulQ30Round(s2_[k][c], sin_q30_[k]);
        // (re + j im)(cos - j sin) = (re cos + im sin) + j (im cos - re sin)
        ChannelIq z;
        z.i = fixed::MulQ30Round(re, rot.cos) + fixed::MulQ30Round(im, rot.sin);
        z.q = fixed::MulQ30Round(im, rot.cos) - fixed::MulQ30Round(re, rot.sin);
        r.emitter[k].channel[c] = z;
        r.emitter[k].amplitude_q8[c] = AmplitudeQ8(z, n_eff, kReferenceScale);
      }
    }
    for (size_t c = 0; c < kChannels; ++c) r.stats[c] = stats_[c];
    sink(static_cast<const WindowResult&>(r));
    clock_.StartNextWindow();
    ClearWindow();
  }

  void ClearWindow() {
    for (auto& e : s1_)
      for (auto& v : e) v = 0;
    for (auto& e : s2_)
      for (auto& v : e) v = 0;
    for (auto& s : stats_) s = ChannelStats{};
    clipped_ = 0;
  }

  BankConfig config_{};
  WindowClock clock_{};
  int32_t cos_q30_[kMaxEmitters] = {};
  int32_t sin_q30_[kMaxEmitters] = {};
  Coefficient coefficient_[kMaxEmitters] = {};
  int64_t s1_[kMaxEmitters][kChannels] = {};
  int64_t s2_[kMaxEmitters][kChannels] = {};
  ChannelStats stats_[kChannels] = {};
  uint32_t clipped_ = 0;
};

}  // namespace vlp::demod
