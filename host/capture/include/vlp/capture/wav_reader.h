// Streaming WAV reader: RIFF/WAVE with format tag PCM (1, 16/24/32-bit),
// IEEE float (3, 32-bit) or WAVE_FORMAT_EXTENSIBLE with one of those
// subformats; exactly 4 channels. Chunks other than fmt/data are skipped.
#pragma once

#include <istream>
#include <memory>
#include <string>
#include <vector>

#include "vlp/capture/capture_reader.h"

namespace vlp::capture {

class WavReader : public CaptureReader {
 public:
  // Parses the header; name is used in error messages (the path). Throws
  // vlp::Error(name, problem) for anything but a well-formed 4-channel file.
  WavReader(std::unique_ptr<std::istream> in, std::string name);
  static std::unique_ptr<WavReader> Open(const std::string& path);

  size_t Read(AdcFrame* out, size_t max) override;

  int bits_per_sample() const { return bits_; }
  bool is_float() const { return float_; }

 private:
  void ParseHeader();

  std::unique_ptr<std::istream> in_;
  int bits_ = 0;
  bool float_ = false;
  uint32_t block_align_ = 0;
  std::vector<unsigned char> buffer_;
};

}  // namespace vlp::capture
