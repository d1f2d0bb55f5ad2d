// What `vlp replay` needs of receiver.toml: the file read into
// ReceiverParams (vlp/config/receiver_toml.h: the schema, the one reader), plus
// the host methods' view of it in doubles, derived from the params (never
// parsed on its own: frequency_hz = mHz / 1000 and length = nm / 1e6, the
// doubles nearest the file's decimals).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "vlp/config/receiver_toml.h"
#include "vlp/impact/impact_point.h"
#include "vlp/receiver/receiver.h"

namespace vlp::config {

struct EmitterEntry {
  uint16_t id = 0;
  double frequency_hz = 0;
};

struct ReceiverFile {
  std::string path;  // for error messages
  ReceiverParams params;
  std::optional<double> sample_rate_hz;
  uint32_t window_samples = 0;
  Method method = Method::kIq;
  impact::Estimator estimator = impact::Estimator::kCoherent;
  double length_x_mm = 0;
  double length_y_mm = 0;
  std::vector<EmitterEntry> emitters;
};

// Reads receiver.toml text; name is the path used in errors.
ReceiverFile ParseReceiverConfig(const std::string& text, const std::string& name);
ReceiverFile LoadReceiverConfig(const std::string& path);
ReceiverFile MakeReceiverFile(const ReceiverToml& toml);

// The core's configuration at sample rate fs (config::ToReceiverConfig).
// Throws vlp::Error(file.path, ...) if fs disagrees with sample_rate_hz, is
// not a whole number of Hz, or Validate() refuses the params at fs.
ReceiverConfig BuildReceiverConfig(const ReceiverFile& file, double sample_rate_hz);

}  // namespace vlp::config
