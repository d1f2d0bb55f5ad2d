// Live CAN frames from a SocketCAN interface (PF_CAN / SOCK_RAW / CAN_RAW,
// CAN_RAW_FD_FRAMES on, so classic and FD frames both arrive). Frames the
// kernel drops because the socket's receive queue is full are counted
// (SO_RXQ_OVFL on every frame read, SO_MEMINFO when idle), so a burst that
// overflows the queue is reported even when nothing follows it.
#pragma once

#include <string>

#include "vlp/live/frame_source.h"

namespace vlp::live {

class SocketCanSource : public FrameSource {
 public:
  // Throws vlp::Error(interface, ...): "no such CAN interface", "not a CAN
  // interface", "interface is down (...)", permission or SocketCAN missing.
  explicit SocketCanSource(const std::string& interface);
  ~SocketCanSource() override;
  SocketCanSource(const SocketCanSource&) = delete;
  SocketCanSource& operator=(const SocketCanSource&) = delete;

  const std::string& name() const override { return interface_; }
  SourceEvent Next(std::chrono::milliseconds timeout, SourceData& data) override;
  uint64_t lost_frames() override;

 private:
  std::string interface_;
  int fd_ = -1;
  size_t frames_ = 0;
  uint32_t drops_ = 0;  // the socket's drop counter (sk_drops), latest seen
};

}  // namespace vlp::live
