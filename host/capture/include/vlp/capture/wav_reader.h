// Streaming WAV reader: RIFF/WAVE or RF64/BW64 (ds64 sizes, for captures
// over 4 GiB) with format tag PCM (1, 16/24/32-bit), IEEE float (3, 32/64-bit)
// or WAVE_FORMAT_EXTENSIBLE with one of those subformats (PCM with fewer
// valid bits than its container too); exactly 4 channels. Chunks other than
// fmt/data are skipped. A streaming writer's placeholder data size (0,
// 0xFFFFFFFF, 0x7FFFF000) is read to the end of the input, with a note().
// The input may be a pipe (no seeking; the length is then unknown).
#pragma once

#include <istream>
#include <memory>
#include <optional>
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
  // Reads n bytes; false if the input ends first.
  bool ReadBytes(unsigned char* p, size_t n);
  // Skips n bytes of a chunk at *pos (seeks, or reads through a pipe).
  void SkipBytes(uint64_t n, uint64_t* pos, const std::optional<uint64_t>& length);

  std::unique_ptr<std::istream> in_;
  int bits_ = 0;
  bool float_ = false;
  uint32_t block_align_ = 0;
  bool at_end_ = false;  // a capture read to its end has reached it
  std::vector<unsigned char> buffer_;
};

}  // namespace vlp::capture
