// Where `vlp live` reads the firmware's output from: CAN frames (SocketCAN,
// a candump log) or UART bytes (a serial port, a capture file). One small
// interface so the live pipeline runs the same on hardware and on files.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <string>

#include "vlp/protocol/can_mapping.h"

namespace vlp::live {

enum class SourceEvent {
  kCanFrame,   // data.frame holds one CAN frame (classic or FD)
  kBytes,      // data.bytes/size hold UART bytes
  kMalformed,  // input that is not a frame at all (e.g. a bad candump line)
  kTimeout,    // nothing arrived within the timeout (or a signal interrupted the wait)
  kEnd,        // no more input (end of file, device closed)
};

struct SourceData {
  protocol::CanFrame frame;
  const uint8_t* bytes = nullptr;  // valid until the next Next()
  size_t size = 0;
  std::string where;               // position for warnings: "line 12", "frame 40"
  int64_t arrival_ns = 0;          // when it reached the host, CLOCK_REALTIME ns (0: unknown)
};

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  // The link's name for messages: interface, device or file path.
  virtual const std::string& name() const = 0;
  // True for a link that is joined mid-stream (the first UART packet is cut).
  virtual bool joins_mid_stream() const { return false; }
  // Waits at most `timeout` for input. Failures throw vlp::Error(name(), ...).
  virtual SourceEvent Next(std::chrono::milliseconds timeout, SourceData& data) = 0;
  // Frames the host lost before reading them (a full socket receive queue),
  // since the source was opened; 0 where the link cannot tell.
  virtual uint64_t lost_frames() { return 0; }
};

}  // namespace vlp::live
