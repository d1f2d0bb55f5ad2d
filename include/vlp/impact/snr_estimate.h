// Broadband SNR of each emitter in a window, in centi-dB, with the paper's
// convention "SNR in dB over BW = fs/2" (Appendix A): the emitter's signal
// power summed over the four channels over the residual noise power, summed
// over the channels. The residual is each channel's variance weighted by the
// window's taper (as the tone sums are: the noise that one tone estimate
// picks up then cancels in the difference instead of adding a term that
// grows with the tone) minus every emitter's tone power, minus the step
// between the weighted means of the window's halves once the tones are out
// of them (SlowDriftPower: ambient flicker, ~fs/N and below, which never
// reaches a tone's bin but would overstate its noise). Other unmodelled
// interferers count as noise.
// Window-rate IEEE arithmetic with + - * / only (double for the powers,
// single for the log): bit-exact on MCU and host; the divisions are once
// per window (double is soft-float on the MCU).
// The noise is computed once per window (WindowNoise), then each emitter's
// SNR from it: O(K) per window.
#pragma once

#include <stdint.h>

#include "vlp/demod/amplitude.h"
#include "vlp/demod/window_result.h"
#include "vlp/fixed/deterministic_log.h"
#include "vlp/nco/nco.h"
#include "vlp/ring/adc_frame.h"

namespace vlp::impact {

inline constexpr int16_t kSnrFloorCb = -9999;
inline constexpr int16_t kSnrCeilingCb = 20000;

// |Z|^2 of a channel's sum in double: one conversion of the shifted
// squares, the shift put back exactly (2^-30 relative, far below the
// estimator's own error).
inline double SquaredMagnitude(const demod::ChannelIq& z) {
  int s = 0;
  const uint64_t p = demod::SquaredMagnitudeShifted(z, &s);  // sets s: a statement of its own
  const double scale = static_cast<double>(uint64_t{1} << s);
  return static_cast<double>(p) * scale * scale;
}

// Tone power (LSB^2) of an emitter over the four channels: sum A_c^2 / 2
// with A_c = 2 |Z_c| / (W scale), from the full-precision sums (Q8
// amplitudes would be too coarse for a residual at 60 dB). inv_norm =
// 1 / (W scale), once per window.
inline double TonePower(const demod::EmitterIq& e, double inv_norm) {
  double p = 0;
  for (size_t c = 0; c < kChannels; ++c) p += SquaredMagnitude(e.channel[c]);
  return 2 * p * inv_norm * inv_norm;
}

// The halves' step exists when no sample is missing (the tone sums assume
// every weight present) and both halves have samples. White noise loses
// sigma^2 G per channel to it on average (G = sum w^2 / (sum w)^2), as it
// does to the weighted mean.
inline bool HasHalves(const demod::WindowResult& r) {
  return r.missing_samples == 0 && r.first_half_weight_q15 > 0 && r.first_half_weight_q15 < r.weight_sum_q15;
}

// int64 -> float from three 22-bit pieces, each converted exactly, then two
// float additions: within 2^-23 of v, the same bits on every target. No
// conversion rounds: an inexact VCVT under the virtual STM32 board (unicorn)
// gave other bits than the host's and QEMU's, and the library's correctly
// rounded conversion costs ~60 instructions on the M4.
inline float Int64ToFloat(int64_t v) {
  const int32_t high = static_cast<int32_t>(v >> 44);                    // |.| < 2^20
  const int32_t mid = static_cast<int32_t>((v >> 22) & 0x3fffff);        // [0, 2^22)
  const int32_t low = static_cast<int32_t>(v & 0x3fffff);
  return (static_cast<float>(high) * 17592186044416.0f + static_cast<float>(mid) * 4194304.0f) +
         static_cast<float>(low);
}

// The weighted means of each channel over the window's halves, each first
// rid of every emitter's tone x_t = Re(a e^{j w t}), a = 2 Z inv_norm, with
// their weights W1, W2. Single precision (the M4F's FPU, not soft double:
// K x 4 tones per window): each half's sum rounds to ~6e-8 of itself, ~1e-3
// LSB in a mean of a DC near full scale, far below any step that matters
// next to the noise (its own scatter is sigma / sqrt(N / 4)).
struct HalfMeans {
  float first[kChannels] = {};
  float second[kChannels] = {};
  float w1 = 0, w2 = 0;
};
inline HalfMeans ToneFreeHalfMeans(const demod::WindowResult& r, double inv_norm) {
  HalfMeans h;
  constexpr float kQ15 = 1.0f / 32768.0f;
  h.w1 = Int64ToFloat(static_cast<int64_t>(r.first_half_weight_q15)) * kQ15;
  h.w2 = Int64ToFloat(static_cast<int64_t>(r.weight_sum_q15)) * kQ15 - h.w1;
  float first[kChannels], whole[kChannels];
  for (size_t c = 0; c < kChannels; ++c) {
    first[c] = Int64ToFloat(r.first_half_sum_q15[c]) * kQ15;
    whole[c] = Int64ToFloat(r.weighted[c].sum_q15) * kQ15;
  }
  // 2 inv_norm and the NCO's Q30: one scale for the phasor below.
  const float phasor_scale = static_cast<float>(2.0 * inv_norm) * (1.0f / 1073741824.0f);
  for (size_t k = 0; k < r.num_emitters; ++k) {
    const demod::EmitterIq& e = r.emitter[k];
    // The tone sums are from the window's start: rotated to absolute time
    // and scaled, Re(a h) = Z.i H.re - Z.q H.im with H = 2 inv_norm e^{j w n0} h.
    const nco::CosSin start = nco::CosSinQ30(e.frequency_word * static_cast<uint32_t>(r.first_sample));
    const float sr = static_cast<float>(start.cos) * phasor_scale, si = static_cast<float>(start.sin) * phasor_scale;
    const float hr = static_cast<float>(e.tone_sums.first_half.re), hi = static_cast<float>(e.tone_sums.first_half.im);
    const float ar = static_cast<float>(e.tone_sums.whole.re), ai = static_cast<float>(e.tone_sums.whole.im);
    const float h_re = sr * hr - si * hi, h_im = sr * hi + si * hr;
    const float a_re = sr * ar - si * ai, a_im = sr * ai + si * ar;
    for (size_t c = 0; c < kChannels; ++c) {
      const float zi = Int64ToFloat(e.channel[c].i), zq = Int64ToFloat(e.channel[c].q);
      first[c] -= zi * h_re - zq * h_im;
      whole[c] -= zi * a_re - zq * a_im;
    }
  }
  const float inv_w1 = 1.0f / h.w1, inv_w2 = 1.0f / h.w2;
  for (size_t c = 0; c < kChannels; ++c) {
    h.first[c] = first[c] * inv_w1;
    h.second[c] = (whole[c] - first[c]) * inv_w2;
  }
  return h;
}

// Power (LSB^2, summed over the channels) of the step between the halves'
// tone-free means: W1 W2 / W^2 (m1 - m2)^2, the part of the weighted
// variance a two-level step explains.
inline double SlowDriftPower(const HalfMeans& h) {
  const float w = h.w1 + h.w2;
  const float scale = h.w1 * h.w2 / (w * w);
  float power = 0;
  for (size_t c = 0; c < kChannels; ++c) {
    const float step = h.first[c] - h.second[c];
    power += scale * step * step;
  }
  return power;
}

struct WindowNoise {
  double noise = 0;                          // LSB^2, summed over channels
  double residual = 0;                       // the variance minus the tones and the drift, before any floor
  double tones = 0;                          // the tones' power, summed over the emitters
  double drift = 0;                          // SlowDriftPower
  HalfMeans means{};                         // ToneFreeHalfMeans; all 0 without HasHalves
  double inv_noise = 0;                      // 1 / noise
  double tone[demod::kMaxEmitters] = {};     // each emitter's tone power
  bool valid = false;                        // fewer than 2 samples: no estimate
};

inline WindowNoise EstimateWindowNoise(const demod::WindowResult& r) {
  WindowNoise w;
  const uint32_t n = r.effective_samples();
  if (n < 2 || r.weight_sum_q15 == 0) return w;
  // Weighted: sum w x^2 / W - (sum w x / W)^2, W = sum w (present samples).
  const double weight = r.weight_sum();
  const double inv_w = 1.0 / weight;
  double variance = 0;
  for (size_t c = 0; c < kChannels; ++c) {
    const double mean = static_cast<double>(r.weighted[c].sum_q15) * (1.0 / 32768.0) * inv_w;
    variance += static_cast<double>(r.weighted[c].sum_sq) * inv_w - mean * mean;
  }
  const double inv_norm = 1.0 / (r.weight_sum() * r.reference_scale);
  double tones = 0;
  for (size_t k = 0; k < r.num_emitters; ++k) {
    w.tone[k] = TonePower(r.emitter[k], inv_norm);
    tones += w.tone[k];
  }
  // The noise left after the tones and the drift are removed; floor at the
  // ADC's own quantisation noise (1/12 LSB^2 per channel) so that a clean
  // simulated tone gives a finite number.
  if (HasHalves(r)) {
    w.means = ToneFreeHalfMeans(r, inv_norm);
    w.drift = SlowDriftPower(w.means);
  }
  w.residual = variance - tones - w.drift;
  w.tones = tones;
  w.noise = w.residual;
  const double quantisation = kChannels / 12.0;
  if (w.noise < quantisation) w.noise = quantisation;
  w.inv_noise = 1.0 / w.noise;
  w.valid = true;
  return w;
}

inline int16_t SnrCentiDb(const WindowNoise& w, size_t k) {
  const double signal = w.tone[k];
  if (!w.valid || !(signal > 0)) return kSnrFloorCb;
  // Single precision from here (the FPU's): 1e-7 of a log is far below a
  // centi-dB; ratios beyond 1e+-30 are clamped anyway.
  const double ratio = signal * w.inv_noise;
  const float r = ratio > 1e30 ? 1e30f : (ratio < 1e-30 ? 1e-30f : static_cast<float>(ratio));
  const float cb = 1000.0f * fixed::DeterministicLog10f(r);
  if (cb >= kSnrCeilingCb) return kSnrCeilingCb;
  if (cb <= kSnrFloorCb) return kSnrFloorCb;
  return static_cast<int16_t>(cb >= 0 ? cb + 0.5f : cb - 0.5f);
}

// One emitter's SNR (computes the window's noise; prefer EstimateWindowNoise
// once per window when all emitters are wanted).
inline int16_t SnrCentiDb(const demod::WindowResult& r, size_t k) {
  return SnrCentiDb(EstimateWindowNoise(r), k);
}

}  // namespace vlp::impact
