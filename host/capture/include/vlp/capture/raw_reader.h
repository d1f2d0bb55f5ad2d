// Raw captures: interleaved little-endian int16, 4 channels (X1, X2, Y1,
// Y2), no header. The sample rate comes from a sidecar TOML file
// (sample_rate_hz, channels) or from the caller (--sample-rate).
#pragma once

#include <istream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "vlp/capture/capture_reader.h"

namespace vlp {
class TomlDocument;
}

namespace vlp::capture {

struct RawSidecar {
  double sample_rate_hz = 0;
  int channels = 4;
};

// Parses a sidecar's text; name for errors. Keys: docs/capture-format.md.
RawSidecar ParseRawSidecar(const std::string& text, const std::string& name);
RawSidecar ParseRawSidecar(const TomlDocument& doc);

// The sidecar path of a capture if one exists: "<capture>.toml" (e.g.
// run.raw.toml), else the capture's name with its extension replaced
// (run.toml). Empty if neither exists.
std::string FindRawSidecar(const std::string& capture_path);

// A raw capture's sample rate: sample_rate_hz (--sample-rate) if given,
// else the sidecar's (looked up beside path if look_for_sidecar); an error
// if neither, or if both are given and disagree.
double RawSampleRate(const std::string& path, std::optional<double> sample_rate_hz, bool look_for_sidecar);

class RawReader : public CaptureReader {
 public:
  // A seekable in's length gives the frame count; a pipe is read to its end.
  RawReader(std::unique_ptr<std::istream> in, std::string name, double sample_rate_hz);
  // sample rate: override if given, else the sidecar; error if neither, or
  // if both are given and disagree.
  static std::unique_ptr<RawReader> Open(const std::string& path,
                                         std::optional<double> sample_rate_hz);

  size_t Read(AdcFrame* out, size_t max) override;

 private:
  std::unique_ptr<std::istream> in_;
  bool at_end_ = false;  // a pipe has reached its end
  std::vector<unsigned char> buffer_;
};

}  // namespace vlp::capture
