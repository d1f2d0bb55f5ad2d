#include "vlp/rows/receiver_rows.h"

namespace vlp::rows {
namespace {

// Measurement/EmitterMeasurement and WindowReport/EmitterReport name their
// shared fields alike: one copy for both.
template <class Window, class Emitter>
ImpactRow SharedFields(const Window& w, const Emitter& e, uint64_t first_sample, double sample_rate_hz,
                       uint32_t frequency_mhz) {
  ImpactRow r;
  r.window = w.window_index;
  r.first_sample = first_sample;
  r.t_ns = WindowStartNs(first_sample, sample_rate_hz);
  r.emitter = e.id;
  r.frequency_mhz = frequency_mhz;
  r.x_nm = e.x_nm;
  r.y_nm = e.y_nm;
  r.amplitude_q8 = e.amplitude_q8;
  r.snr_cb = e.snr_cb;
  r.flags = e.flags;
  r.clipped_samples = w.clipped_samples;
  r.missing_samples = w.missing_samples;
  r.overruns_total = w.overruns_total;
  return r;
}

}  // namespace

ImpactRow RowOfMeasurement(const Measurement& m, size_t k, uint32_t frequency_mhz, double sample_rate_hz) {
  ImpactRow r = SharedFields(m, m.emitter[k], m.first_sample, sample_rate_hz, frequency_mhz);
  for (size_t c = 0; c < kChannels; ++c) r.channel_amplitude_q8[c] = m.emitter[k].channel_amplitude_q8[c];
  return r;
}

ImpactRow RowOfReport(const protocol::StreamConfig& config, const protocol::WindowReport& report, size_t k,
                      uint32_t frequency_mhz) {
  ImpactRow r = SharedFields(report, report.emitter[k], uint64_t{report.window_index} * config.window_samples,
                             config.sample_rate_hz, frequency_mhz);
  r.dropped_frames = report.dropped_frames;
  return r;
}

}  // namespace vlp::rows
