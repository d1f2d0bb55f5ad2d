// Writes 16-bit PCM WAV files (RIFF/WAVE, format tag 1), streaming: the
// header is written first with placeholder sizes and patched by Close().
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <ostream>
#include <string>

#include "vlp/common/output_file.h"

namespace vlp::capture {

class WavWriter {
 public:
  // sample_rate_hz must be a positive integer (the WAV header stores one);
  // channels in 1..65535. Throws vlp::Error(path, ...) if the file cannot be
  // created.
  // The file is replaced atomically by Close() (vlp/common/output_file.h).
  WavWriter(const std::string& path, double sample_rate_hz, int channels = 4);
  // Writes to `out` (which must be seekable; an OutputFile's stream is),
  // named `name` in errors; the caller commits or closes it after Close().
  WavWriter(std::ostream& out, const std::string& name, double sample_rate_hz, int channels = 4);
  ~WavWriter();  // Close(), errors swallowed
  WavWriter(const WavWriter&) = delete;
  WavWriter& operator=(const WavWriter&) = delete;

  // frames * channels interleaved samples.
  void Write(const int16_t* interleaved, size_t frames);
  // Patches the RIFF and data sizes and closes the file; idempotent.
  void Close();

  uint64_t frames_written() const { return frames_; }

 private:
  std::string path_;
  std::unique_ptr<OutputFile> file_;  // owned when opened by path
  std::ostream* out_ = nullptr;
  int channels_;
  uint32_t sample_rate_ = 0;
  uint64_t frames_ = 0;
  bool open_ = false;
};

}  // namespace vlp::capture
