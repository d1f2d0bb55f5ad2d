#include "vlp/decode/frame_tracker.h"

namespace vlp::decode {

FrameTracker::FrameTracker(std::string tool, std::string source, std::ostream& warn)
    : tool_(std::move(tool)), source_(std::move(source)), warn_(warn) {}

bool FrameTracker::CheckSequence(const protocol::DecodedFrame& d, uint16_t sequence,
                                 const std::string& where) {
  if (!d.numbered) {
    unnumbered_since_last_ = have_sequence_;
    return true;
  }
  if (have_sequence_) {
    if (sequence == last_sequence_) {
      ++stats_.duplicates;
      warn_ << tool_ << ": " << source_ << ": " << where << ": "
            << (d.type == protocol::MessageType::kStreamConfig ? "stream config" : "window report")
            << " with sequence " << sequence << " received twice, skipped\n";
      return false;
    }
    uint16_t gap = static_cast<uint16_t>(sequence - last_sequence_ - 1);
    if (gap >= 0x8000) {
      ++stats_.restarts;
      warn_ << tool_ << ": " << source_ << ": " << where << ": sequence went back from " << last_sequence_
            << " to " << sequence << " (firmware restarted or frames reordered)\n";
      gap = 0;
    } else if (unnumbered_since_last_ && gap > 0) {
      --gap;  // the classic config's own number
    }
    stats_.missing_frames += gap;
  }
  have_sequence_ = true;
  unnumbered_since_last_ = false;
  last_sequence_ = sequence;
  return true;
}

bool FrameTracker::Take(const protocol::DecodedFrame& d, const std::string& where) {
  if (d.status != protocol::DecodeStatus::kOk) {
    ++stats_.rejected;
    ++stats_.by_status[static_cast<size_t>(d.status)];
    warn_ << tool_ << ": " << source_ << ": " << where << ": frame rejected: "
          << protocol::DecodeStatusText(d.status) << '\n';
    return false;
  }
  if (d.type == protocol::MessageType::kStreamConfig) {
    if (!CheckSequence(d, d.config.sequence, where)) return false;
    ++stats_.configs;
    config_ = d.config;
    have_config_ = true;
    return false;
  }
  if (!CheckSequence(d, d.window.sequence, where)) return false;
  if (!have_config_) {
    ++stats_.before_config;
    warn_ << tool_ << ": " << source_ << ": " << where
          << ": window report before any stream config, skipped\n";
    return false;
  }
  ++stats_.windows;
  return true;
}

}  // namespace vlp::decode
