// Checks the decoded frames of one link in arrival order: counts rejected
// frames by reason and sequence gaps, keeps the latest stream config and
// says which window reports can be used (those after a config). Shared by
// `vlp decode` (ReplayCsvWriter) and `vlp live`.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <ostream>
#include <string>

#include "vlp/protocol/frame.h"

namespace vlp::decode {

struct DecodeStats {
  size_t configs = 0;
  size_t windows = 0;
  size_t rejected = 0;          // frames dropped for a reason below
  size_t missing_frames = 0;    // gaps in the sequence numbers
  size_t before_config = 0;     // window reports before any stream config
  std::array<size_t, 16> by_status{};
};

class FrameTracker {
 public:
  // tool prefixes the warnings ("vlp decode"), source names the link.
  FrameTracker(std::string tool, std::string source, std::ostream& warn);

  // where: position for warnings ("byte 123", "line 45"). True for a window
  // report that can be used; config() is then the stream config it belongs to.
  bool Take(const protocol::DecodedFrame& frame, const std::string& where);
  const protocol::StreamConfig& config() const { return config_; }
  const DecodeStats& stats() const { return stats_; }
  const std::string& source() const { return source_; }

 private:
  void CheckSequence(uint16_t sequence);

  std::string tool_;
  std::string source_;
  std::ostream& warn_;
  DecodeStats stats_;
  bool have_config_ = false;
  bool have_sequence_ = false;
  uint16_t last_sequence_ = 0;
  protocol::StreamConfig config_{};
};

}  // namespace vlp::decode
