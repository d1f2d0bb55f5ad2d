// Rows of `vlp replay` output: one per window and emitter, as CSV (header
// row first) or JSON lines.
#pragma once

#include <cstdint>
#include <memory>
#include <ostream>
#include <string>

namespace vlp::replay {

struct ReplayRow {
  uint64_t window = 0;
  uint64_t first_sample = 0;
  double t_s = 0;               // window start, first_sample / fs
  uint16_t emitter = 0;
  double frequency_hz = 0;      // as configured
  double x_mm = 0;              // eqs. (1)-(2), origin at the PSD centre
  double y_mm = 0;
  double amplitude = 0;         // LSB peak of the four channels' summed tone
  double channel_amplitude[4] = {};  // X1, X2, Y1, Y2, LSB peak
  double snr_db = 0;
  uint16_t flags = 0;           // receiver/measurement.h bits
  uint32_t clipped_samples = 0;
};

enum class Format { kCsv, kJsonl };

class RowWriter {
 public:
  virtual ~RowWriter() = default;
  virtual void Write(const ReplayRow& row) = 0;
  static std::unique_ptr<RowWriter> Create(Format format, std::ostream& out);
};

}  // namespace vlp::replay
