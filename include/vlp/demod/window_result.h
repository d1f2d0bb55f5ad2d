// What a demodulator bank hands over at the end of each window.
#pragma once

#include <stdint.h>

#include "vlp/demod/bank_config.h"
#include "vlp/demod/tone_sums.h"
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
  uint32_t frequency_word = 0;  // the bank's nco::FrequencyWord
  ChannelIq first_half[kChannels];  // Z over the window's first N / 2 positions only
  TaperedToneSums tone_sums;    // of a unit tone at that frequency, from the window's start
};

// Per-channel raw statistics over the window, for the SNR estimate.
struct ChannelStats {
  int64_t sum = 0;        // |.| <= 2^15 * 2^20 = 2^35
  uint64_t sum_sq = 0;    // <= 2^30 * 2^20 = 2^50
};

// The same weighted by the window's taper w (Q15), as the tone sums are, so
// that the noise estimate's variance and the tones' power share their noise
// terms (impact/snr_estimate.h). Untapered samples count x and x^2 exactly,
// tapered ones w x exactly (Q15) and w x^2 rounded to LSB^2 once per chunk
// of the bank (chunked_window_bank.h).
struct TaperedMoments {
  int64_t sum_q15 = 0;    // sum w x, Q15: |.| <= 2^30 * 2^20 = 2^50
  int64_t sum_sq = 0;     // sum w x^2, LSB^2: <= 2^30 * 2^20 = 2^50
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
  TaperedMoments weighted[kChannels];          // over the whole window
  int64_t first_half_sum_q15[kChannels] = {};  // sum w x over its first N / 2 positions
  uint64_t first_half_weight_q15 = 0;          // sum w over them (present samples)

  uint32_t effective_samples() const { return window_samples - missing_samples; }
  double weight_sum() const { return static_cast<double>(weight_sum_q15) / 32768.0; }
};

}  // namespace vlp::demod
