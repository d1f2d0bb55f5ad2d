// What the receiver tells the outside world (docs/protocol.md): a stream
// description (sample rate, window, emitter frequencies), sent at start and
// periodically, and one window report per window. Transport-independent.
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "vlp/demod/bank_config.h"
#include "vlp/receiver/measurement.h"

namespace vlp::protocol {

inline constexpr uint8_t kProtocolVersion = 1;
inline constexpr size_t kMaxEmitters = demod::kMaxEmitters;

enum class MessageType : uint8_t { kStreamConfig = 1, kWindowReport = 2 };
enum class Method : uint8_t { kIq = 0, kGoertzel = 1 };

struct EmitterChannel {
  uint16_t id = 0;
  uint32_t frequency_mhz = 0;  // configured frequency, millihertz
};

struct StreamConfig {
  uint16_t sequence = 0;       // link frame counter (shared with window reports)
  uint32_t sample_rate_hz = 0;
  uint32_t window_samples = 0;
  Method method = Method::kIq;
  uint8_t num_emitters = 0;
  EmitterChannel emitter[kMaxEmitters];
};

struct EmitterReport {
  uint16_t id = 0;
  int32_t x_nm = 0;            // impact point, nm (resolution 0.001 um)
  int32_t y_nm = 0;
  uint32_t amplitude_q8 = 0;   // LSB peak, Q8
  int16_t snr_cb = 0;          // centi-dB
  uint16_t flags = 0;          // vlp::MeasurementFlag bits
};

struct WindowReport {
  uint16_t sequence = 0;
  uint32_t window_index = 0;   // first sample = window_index * window_samples
  uint32_t overruns_total = 0; // ring blocks lost since start
  uint32_t clipped_samples = 0;   // channel-samples at a rail, this window
  uint32_t missing_samples = 0;   // samples lost to overrun, this window
  uint32_t dropped_frames = 0;    // frames the link could not send, since start
  uint8_t num_emitters = 0;
  EmitterReport emitter[kMaxEmitters];
};

constexpr WindowReport MakeWindowReport(const Measurement& m, uint16_t sequence,
                                        uint32_t dropped_frames) {
  WindowReport r;
  r.sequence = sequence;
  r.window_index = m.window_index;
  r.overruns_total = m.overruns_total;
  r.clipped_samples = m.clipped_samples;
  r.missing_samples = m.missing_samples;
  r.dropped_frames = dropped_frames;
  r.num_emitters = m.num_emitters > kMaxEmitters ? kMaxEmitters : m.num_emitters;
  for (size_t k = 0; k < r.num_emitters; ++k) {
    const EmitterMeasurement& e = m.emitter[k];
    r.emitter[k] = {e.id, e.x_nm, e.y_nm, e.amplitude_q8, e.snr_cb, e.flags};
  }
  return r;
}

}  // namespace vlp::protocol
