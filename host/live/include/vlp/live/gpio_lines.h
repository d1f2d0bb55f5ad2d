// The two GPIO jobs `vlp board` has, as a tiny interface so nothing else
// depends on libgpiod (gpiod_lines.h implements it; tests fake it).
#pragma once

#include <chrono>
#include <optional>

namespace vlp::live {

// An output line, e.g. the MCU's reset. Set(true) asserts it (drives it low
// for an active-low line).
class OutputLine {
 public:
  virtual ~OutputLine() = default;
  virtual void Set(bool asserted) = 0;
};

// An input line with rising-edge events, e.g. the firmware's epoch pulse.
class RisingEdgeInput {
 public:
  virtual ~RisingEdgeInput() = default;
  // Waits at most `timeout`; the edge's kernel timestamp, or nothing.
  virtual std::optional<std::chrono::nanoseconds> WaitRisingEdge(std::chrono::milliseconds timeout) = 0;
};

}  // namespace vlp::live
