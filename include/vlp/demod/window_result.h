// What a demodulator bank hands over at the end of each window.
#pragma once

#include <stdint.h>

#include "vlp/demod/bank_config.h"
#include "vlp/ring/adc_frame.h"

namespace vlp::demod {

// Per emitter and channel: the complex sum Z = sum x[n] e^{-j w t_n} over
// the window (t_n absolute sample index, x weighted by the window taper), in
// units of LSB * scale, where scale is WindowResult::reference_scale. A tone
// A cos(w t + p) gives |Z| = A * W * scale / 2, W the sum of the weights
// (N_eff for a rectangular window).
struct ChannelIq {
  int64_t i = 0;
  int64_t q = 0;
};

struct EmitterIq {
  uint16_t id = 0;
  ChannelIq channel[kChannels];
  // Per-channel amplitude (peak, LSB) in Q8: round(2 |Z| 256 / (W scale)).
  uint32_t amplitude_q8[kChannels] = {};
};

// Per-channel raw statistics over the window, for the SNR estimate.
struct ChannelStats {
  int64_t sum = 0;        // |.| <= 2^15 * 2^20 = 2^35
  uint64_t sum_sq = 0;    // <= 2^30 * 2^20 = 2^50
};

struct WindowResult {
  uint32_t window_index = 0;       // first_sample / N
  uint64_t first_sample = 0;       // absolute index of the window's first sample
  uint32_t window_samples = 0;     // N (nominal)
  uint32_t missing_samples = 0;    // lost to overrun inside this window
  uint32_t clipped_samples = 0;    // channel-samples at a rail
  uint32_t reference_scale = 0;    // see ChannelIq
  uint64_t weight_sum_q15 = 0;     // sum of the window weights of the present samples, Q15
  uint64_t weight_sq_sum_q30 = 0;  // sum of their squares, Q30 (<= 2^50): the noise's gain
  uint8_t num_emitters = 0;
  EmitterIq emitter[kMaxEmitters];
  ChannelStats stats[kChannels];

  uint32_t effective_samples() const { return window_samples - missing_samples; }
  double weight_sum() const { return static_cast<double>(weight_sum_q15) / 32768.0; }
};

}  // namespace vlp::demod
