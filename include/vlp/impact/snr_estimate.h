// Broadband SNR of each emitter in a window, in centi-dB, with the paper's
// convention "SNR in dB over BW = fs/2" (Appendix A): the emitter's signal
// power summed over the four channels over the residual noise power (window
// variance of each channel minus every emitter's tone power, summed over the
// channels). Unmodelled interferers (ambient flicker) count as noise.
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

struct WindowNoise {
  double noise = 0;                          // LSB^2, summed over channels
  double residual = 0;                       // the variance minus the tones, before any floor
  double tones = 0;                          // the tones' power, summed over the emitters
  double inv_noise = 0;                      // 1 / noise
  double tone[demod::kMaxEmitters] = {};     // each emitter's tone power
  bool valid = false;                        // fewer than 2 samples: no estimate
};

inline WindowNoise EstimateWindowNoise(const demod::WindowResult& r) {
  WindowNoise w;
  const uint32_t n = r.effective_samples();
  if (n < 2 || r.weight_sum_q15 == 0) return w;
  const double inv_n = 1.0 / n;
  double variance = 0;
  for (size_t c = 0; c < kChannels; ++c) {
    const double mean = static_cast<double>(r.stats[c].sum) * inv_n;
    variance += static_cast<double>(r.stats[c].sum_sq) * inv_n - mean * mean;
  }
  const double inv_norm = 1.0 / (r.weight_sum() * r.reference_scale);
  double tones = 0;
  for (size_t k = 0; k < r.num_emitters; ++k) {
    w.tone[k] = TonePower(r.emitter[k], inv_norm);
    tones += w.tone[k];
  }
  // The noise left after the tones are removed; floor at the ADC's own
  // quantisation noise (1/12 LSB^2 per channel) so that a clean simulated
  // tone gives a finite number.
  w.residual = variance - tones;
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
