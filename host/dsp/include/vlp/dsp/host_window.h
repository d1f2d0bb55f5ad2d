// What the host methods (fft, bpf) hand over per window: double-precision
// counterparts of the core's WindowResult and Measurement, with the same
// meaning (eqs. (1)-(2) of the multiple-access paper, the SNR convention of
// impact/snr_estimate.h, the flags of receiver/measurement.h).
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "vlp/demod/bank_config.h"
#include "vlp/impact/impact_point.h"
#include "vlp/ring/adc_frame.h"

namespace vlp::dsp {

struct HostEmitter {
  uint16_t id = 0;
  double frequency_hz = 0;
};

struct HostBankConfig {
  double sample_rate_hz = 0;
  uint32_t window_samples = 0;
  std::vector<HostEmitter> emitters;  // 1..8
  impact::Estimator estimator = impact::Estimator::kCoherent;
  int16_t clip_low = -32768;
  int16_t clip_high = 32767;
};

struct HostEmitterWindow {
  uint16_t id = 0;
  // The four anode currents on a common arbitrary scale, from the chosen
  // estimator: coherent (projection on the shared phase/waveform) or
  // magnitude (per-channel modulus / RMS, as in the paper).
  double current[kChannels] = {};
  double channel_amplitude[kChannels] = {};  // peak, LSB
  double amplitude = 0;                      // peak of the four channels' sum, LSB
  // G = sum w^2 / (sum w)^2 of the estimate behind `amplitude` where, with no
  // emitter, it is Rayleigh with sigma_A^2 = 2 sigma^2 G (docs/fixed-point.md,
  // "Detection"); 0 where the method has no such model (no detection test).
  double detection_gain = 0;
};

struct HostWindow {
  uint64_t window_index = 0;
  uint64_t first_sample = 0;
  uint32_t window_samples = 0;
  uint32_t clipped_samples = 0;
  size_t num_emitters = 0;
  HostEmitterWindow emitter[demod::kMaxEmitters];
  double channel_variance[kChannels] = {};  // LSB^2 over the window
};

using HostWindowSink = std::function<void(const HostWindow&)>;

// A window's header (index, first sample, length, emitter ids) for a bank
// with this configuration; the bank fills in the currents.
HostWindow StartHostWindow(const HostBankConfig& config, uint64_t window_index);

// Per-emitter result in the units `vlp replay` prints.
struct HostMeasurement {
  bool valid = false;    // currents sum to > 0
  bool off_psd = false;  // |x| > Lx/2 or |y| > Ly/2, as impact::ImpactPoint::off_psd
  double x_mm = 0;
  double y_mm = 0;
  double snr_db = 0;
  // LSB: an amplitude below it is not detected; 0 when there is no test
  // (noise_multiple 0, or the method's detection_gain 0).
  double detection_threshold = 0;
};

// Eqs. (1)-(2) on four currents; SNR as impact::SnrCentiDb in double; the
// detection threshold as impact::DetectionThresholdQ8 in double, for
// noise_multiple = -2 ln P_fa (0: off).
HostMeasurement MeasureEmitter(const HostWindow& w, size_t k, double length_x_mm, double length_y_mm,
                               double noise_multiple = 0);

// Per-channel window sum, sum of squares and clip count (streamed).
class WindowStatistics {
 public:
  void Add(const AdcFrame& f, int16_t clip_low, int16_t clip_high);
  void Finish(uint32_t n, HostWindow* w);  // fills variance and clips, resets
 private:
  double sum_[kChannels] = {};
  double sum_sq_[kChannels] = {};
  uint32_t clipped_ = 0;
};

}  // namespace vlp::dsp
