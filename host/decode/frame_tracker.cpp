#include "vlp/decode/frame_tracker.h"

namespace vlp::decode {

FrameTracker::FrameTracker(std::string tool, std::string source, std::ostream& warn)
    : tool_(std::move(tool)), source_(std::move(source)), warn_(warn) {}

void FrameTracker::CheckSequence(uint16_t sequence) {
  if (have_sequence_) {
    const uint16_t gap = static_cast<uint16_t>(sequence - last_sequence_ - 1);
    stats_.missing_frames += gap;
  }
  have_sequence_ = true;
  last_sequence_ = sequence;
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
    ++stats_.configs;
    CheckSequence(d.config.sequence);
    config_ = d.config;
    have_config_ = true;
    return false;
  }
  CheckSequence(d.window.sequence);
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
