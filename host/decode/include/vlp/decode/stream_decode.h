// Decodes a firmware output stream (UART bytes or a candump log) into replay
// CSV rows. Broken frames are skipped, counted by reason and reported on the
// warning stream; good frames around them are kept.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <istream>
#include <ostream>
#include <string>

#include "vlp/protocol/can_mapping.h"
#include "vlp/protocol/frame.h"

namespace vlp::decode {

struct DecodeOptions {
  bool counters = false;   // append first_sample,clipped_samples,overruns_total,missing_samples,dropped_frames
  uint32_t can_base = protocol::kDefaultCanBase;
};

struct DecodeStats {
  size_t configs = 0;
  size_t windows = 0;
  size_t rejected = 0;          // frames dropped for a reason below
  size_t missing_frames = 0;    // gaps in the sequence numbers
  size_t before_config = 0;     // window reports before any stream config
  std::array<size_t, 16> by_status{};
};

// Receives decoded frames (from either transport) and writes CSV rows.
class ReplayCsvWriter {
 public:
  ReplayCsvWriter(std::string source, std::ostream& out, std::ostream& warn, DecodeOptions options);

  void Header();
  // where: position for warnings ("byte 123", "line 45").
  void Take(const protocol::DecodedFrame& frame, const std::string& where);
  const DecodeStats& stats() const { return stats_; }

 private:
  void CheckSequence(uint16_t sequence);

  std::string source_;
  std::ostream& out_;
  std::ostream& warn_;
  DecodeOptions options_;
  DecodeStats stats_;
  bool have_config_ = false;
  bool have_sequence_ = false;
  uint16_t last_sequence_ = 0;
  protocol::StreamConfig config_{};
};

DecodeStats DecodeUartStream(std::istream& in, const std::string& source, std::ostream& out,
                             std::ostream& warn, const DecodeOptions& options = {});
DecodeStats DecodeCandumpLog(std::istream& in, const std::string& source, std::ostream& out,
                             std::ostream& warn, const DecodeOptions& options = {});

}  // namespace vlp::decode
