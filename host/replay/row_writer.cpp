#include "vlp/replay/row_writer.h"

#include <cinttypes>
#include <cstdio>

namespace vlp::replay {
namespace {

// Fixed decimals: 1 nm for positions; 8 for amplitudes, which print Q8
// values (multiples of 1/256) exactly.
class CsvRowWriter : public RowWriter {
 public:
  explicit CsvRowWriter(std::ostream& out) : out_(out) {
    out_ << "window,t_s,emitter,frequency_hz,x_mm,y_mm,amplitude,snr_db,flags,"
            "first_sample,amplitude_x1,amplitude_x2,amplitude_y1,amplitude_y2,clipped_samples\n";
  }
  void Write(const ReplayRow& r) override {
    char line[512];
    std::snprintf(line, sizeof line,
                  "%" PRIu64 ",%.9f,%u,%.6f,%.6f,%.6f,%.8f,%.2f,%u,%" PRIu64 ",%.8f,%.8f,%.8f,%.8f,%u\n",
                  r.window, r.t_s, r.emitter, r.frequency_hz, r.x_mm, r.y_mm, r.amplitude, r.snr_db,
                  r.flags, r.first_sample, r.channel_amplitude[0], r.channel_amplitude[1],
                  r.channel_amplitude[2], r.channel_amplitude[3], r.clipped_samples);
    out_ << line;
  }

 private:
  std::ostream& out_;
};

class JsonlRowWriter : public RowWriter {
 public:
  explicit JsonlRowWriter(std::ostream& out) : out_(out) {}
  void Write(const ReplayRow& r) override {
    char line[640];
    std::snprintf(line, sizeof line,
                  "{\"window\":%" PRIu64 ",\"t_s\":%.9f,\"emitter\":%u,\"frequency_hz\":%.6f,"
                  "\"x_mm\":%.6f,\"y_mm\":%.6f,\"amplitude\":%.8f,\"snr_db\":%.2f,\"flags\":%u,"
                  "\"first_sample\":%" PRIu64 ",\"channel_amplitude\":[%.8f,%.8f,%.8f,%.8f],"
                  "\"clipped_samples\":%u}\n",
                  r.window, r.t_s, r.emitter, r.frequency_hz, r.x_mm, r.y_mm, r.amplitude, r.snr_db,
                  r.flags, r.first_sample, r.channel_amplitude[0], r.channel_amplitude[1],
                  r.channel_amplitude[2], r.channel_amplitude[3], r.clipped_samples);
    out_ << line;
  }

 private:
  std::ostream& out_;
};

}  // namespace

std::unique_ptr<RowWriter> RowWriter::Create(Format format, std::ostream& out) {
  if (format == Format::kJsonl) return std::make_unique<JsonlRowWriter>(out);
  return std::make_unique<CsvRowWriter>(out);
}

}  // namespace vlp::replay
