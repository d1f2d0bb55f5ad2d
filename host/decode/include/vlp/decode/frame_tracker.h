// Checks the decoded frames of one link in arrival order: counts rejected
// frames by reason and sequence gaps, keeps the latest stream config and
// says which window reports can be used (those after a config). Shared by
// `vlp decode` (DecodedRowWriter) and `vlp live`.
//
// Sequence accounting: every frame on the link takes one number of a u16
// counter. A classic-CAN stream config carries none (DecodedFrame::numbered
// false), so it stands for one number of the next gap. A frame with the
// number of the one before is a duplicate: counted, warned, not used. A
// step back of 2^15 or more is a restart (firmware reset, reordering):
// warned, not counted as missing.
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
  size_t duplicates = 0;        // frames repeating the previous sequence number (skipped)
  size_t restarts = 0;          // sequence numbers that stepped back (counter restarted)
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
  // False for a duplicate (the frame is then not used).
  bool CheckSequence(const protocol::DecodedFrame& frame, uint16_t sequence, const std::string& where);

  std::string tool_;
  std::string source_;
  std::ostream& warn_;
  DecodeStats stats_;
  bool have_config_ = false;
  bool have_sequence_ = false;
  uint16_t last_sequence_ = 0;
  bool unnumbered_since_last_ = false;  // a classic stream config came after last_sequence_
  protocol::StreamConfig config_{};
};

}  // namespace vlp::decode
