// receiver.toml: what `vlp replay` needs to know about the receiver.
//
//   sample_rate_hz = 1000000   # optional; must match the capture if given
//   window_samples = 10000
//   method = "iq"              # iq | goertzel | fft | bpf
//   window_taper = 0.1         # optional: Tukey taper of iq/goertzel windows (0 = rectangular)
//   impact_estimator = "coherent"   # optional: coherent | magnitude
//   min_snr_db = 10            # optional: below -> flag low_signal
//   min_amplitude_lsb = 2.0    # optional: below -> flag low_signal
//   [adc]                      # optional
//   bits = 12                  # clip rails -2^(bits-1) .. 2^(bits-1)-1
//   [psd]
//   length_x_mm = 9.0
//   length_y_mm = 9.0
//   [[emitter]]                # 1..8 of them
//   id = 1
//   frequency_hz = 50000
//
// Unknown and missing keys are errors naming the key and the file.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "vlp/impact/impact_point.h"
#include "vlp/receiver/receiver.h"

namespace vlp::config {

enum class Method { kIq, kGoertzel, kFft, kBpf };
const char* MethodName(Method m);

struct EmitterEntry {
  uint16_t id = 0;
  double frequency_hz = 0;
};

struct ReceiverFile {
  std::string path;                        // for error messages
  std::optional<double> sample_rate_hz;
  uint32_t window_samples = 0;
  Method method = Method::kIq;
  double window_taper = 0.1;  // iq and goertzel only; fft and bpf stay rectangular
  impact::Estimator estimator = impact::Estimator::kCoherent;
  double length_x_mm = 0;
  double length_y_mm = 0;
  std::vector<EmitterEntry> emitters;
  std::optional<int> adc_bits;
  std::optional<double> min_snr_db;
  std::optional<double> min_amplitude_lsb;
};

// Parses receiver.toml text; name is the path used in errors.
ReceiverFile ParseReceiverConfig(const std::string& text, const std::string& name);
ReceiverFile LoadReceiverConfig(const std::string& path);

// The core's configuration at sample rate fs. Throws vlp::Error(file.path,
// ...) if fs disagrees with sample_rate_hz or the bank would refuse it
// (emitter at or above fs/2, emitters closer than 2 fs / N, ...).
ReceiverConfig BuildReceiverConfig(const ReceiverFile& file, double sample_rate_hz);

}  // namespace vlp::config
