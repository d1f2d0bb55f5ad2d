// The impact row: one window and emitter as every tool sees it (`vlp replay`,
// `vlp decode`, `vlp live`, `vlp locate`, `vlp calibrate --from-replay`).
// Integers only, in the units the fixed-point receiver and the frames carry
// (include/vlp/receiver/measurement.h, include/vlp/protocol/messages.h), so a
// row from a capture and a row from the firmware's frames are equal values,
// and printing then reading a row gives it back unchanged.
// The columns, their text and their units are in impact_row_codec.h and
// docs/impact-rows.md.
#pragma once

#include <cstddef>
#include <cstdint>

namespace vlp::rows {

inline constexpr size_t kChannels = 4;  // X1, X2, Y1, Y2

struct ImpactRow {
  uint32_t window = 0;            // window number since the capture's start
  uint64_t first_sample = 0;      // the window's first sample, window * window_samples
  uint64_t t_ns = 0;              // window start, first_sample / sample rate, ns (rounded)
  uint16_t emitter = 0;           // emitter id (receiver.toml [[emitter]] id)
  uint32_t frequency_mhz = 0;     // the emitter's configured frequency, mHz
  int32_t x_nm = 0;               // impact point, eqs. (1)-(2), origin at the PSD centre, nm
  int32_t y_nm = 0;
  uint32_t amplitude_q8 = 0;      // |sum of the four channel tones|, LSB peak, Q8 (1/256 LSB)
  int16_t snr_cb = 0;             // broadband SNR, centi-dB
  uint16_t flags = 0;             // vlp::MeasurementFlag bits; != 0: do not trust the impact point
  uint32_t clipped_samples = 0;   // channel-samples of the window at an ADC rail
  uint32_t missing_samples = 0;   // samples of the window lost to a DMA overrun
  uint32_t overruns_total = 0;    // ring blocks lost since the start
  // Only a capture's replay knows these (frames do not carry them):
  uint32_t channel_amplitude_q8[kChannels] = {};  // each anode's tone, LSB peak, Q8
  // Only a link knows this (frames the firmware could not send, since the start):
  uint32_t dropped_frames = 0;
};

// The window start in ns, first_sample / sample_rate_hz rounded to nearest
// (exact integer arithmetic for an integral rate, as the firmware's is).
uint64_t WindowStartNs(uint64_t first_sample, double sample_rate_hz);

}  // namespace vlp::rows
