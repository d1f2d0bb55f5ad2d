// One window's result for all emitters: what the firmware sends in a frame
// and what `vlp replay` prints. Integers only, so both are bit-identical.
#pragma once

#include <stdint.h>

#include "vlp/demod/bank_config.h"
#include "vlp/ring/adc_frame.h"

namespace vlp {

// Per-emitter and per-window flags (a bit set = do not trust the fix).
enum MeasurementFlag : uint16_t {
  kFlagClipped = 1u << 0,    // an ADC sample of the window sat at a rail
  kFlagLowSignal = 1u << 1,  // amplitude or SNR below the configured minimum
  kFlagOverrun = 1u << 2,    // samples of the window were lost to a DMA overrun
  kFlagInvalid = 1u << 3,    // no impact point (currents sum to <= 0)
  kFlagOffPsd = 1u << 4,     // impact point outside the active area: |x| > Lx/2 or |y| > Ly/2
  kFlagNotDetected = 1u << 5,  // amplitude below the window's detection threshold (P_fa, impact/detection.h)
  kFlagInterference = 1u << 6,  // another tone in the emitter's band: the window's halves disagree (impact/interference.h)
};

struct EmitterMeasurement {
  uint16_t id = 0;
  int32_t x_nm = 0;                 // impact point, eqs. (1)-(2), nm
  int32_t y_nm = 0;
  uint32_t amplitude_q8 = 0;        // |sum of the four channel tones|, LSB peak, Q8
  uint32_t channel_amplitude_q8[kChannels] = {};
  int16_t snr_cb = 0;               // centi-dB, broadband (impact/snr_estimate.h)
  uint16_t flags = 0;
};

struct Measurement {
  uint32_t window_index = 0;
  uint64_t first_sample = 0;
  uint32_t window_samples = 0;
  uint32_t missing_samples = 0;     // lost to overrun in this window
  uint32_t clipped_samples = 0;     // channel-samples at a rail in this window
  uint32_t overruns_total = 0;      // ring blocks lost since start
  uint8_t num_emitters = 0;
  EmitterMeasurement emitter[demod::kMaxEmitters];
};

}  // namespace vlp
