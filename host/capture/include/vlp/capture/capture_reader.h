// A capture opened for streaming (a file, a FIFO or stdin): frames of the
// PSD's four anodes (X1, X2, Y1, Y2), converted to int16, read in blocks of
// any size with memory independent of the capture's length.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "vlp/ring/adc_frame.h"

namespace vlp::capture {

class CaptureReader {
 public:
  virtual ~CaptureReader() = default;

  // Reads up to max frames; returns how many (0 at the end). Throws
  // vlp::Error(name, ...) on bad content (e.g. a NaN float sample).
  virtual size_t Read(AdcFrame* out, size_t max) = 0;

  const std::string& name() const { return name_; }
  double sample_rate_hz() const { return sample_rate_hz_; }
  // The frame count the header or file length gives; nullopt for a capture
  // read to its end (a pipe without a length, a WAV with a streaming
  // writer's placeholder size).
  std::optional<uint64_t> total_frames() const { return total_frames_; }
  uint64_t frames_read() const { return frames_read_; }
  // Samples beyond int16 after conversion from 24/32-bit or float, clamped
  // to -32768 / 32767.
  uint64_t clamped_samples() const { return clamped_samples_; }
  // "PCM 16-bit", "float 32-bit", "raw int16", ...
  const std::string& sample_format() const { return sample_format_; }
  // Something the user should know about how the capture was read (e.g. a
  // placeholder data size read to the end of the file); "" if nothing.
  const std::string& note() const { return note_; }

 protected:
  std::string name_;
  double sample_rate_hz_ = 0;
  std::optional<uint64_t> total_frames_;
  uint64_t frames_read_ = 0;
  uint64_t clamped_samples_ = 0;
  std::string sample_format_;
  std::string note_;
};

}  // namespace vlp::capture
