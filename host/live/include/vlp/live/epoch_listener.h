// The epoch line's rising edges for the capture stamps. No thread: the
// kernel queues each edge with its timestamp, and the pipeline drains the
// queue right before it stamps a window, so an edge that happened before
// the window's frame arrived is always there (a reader thread could lag).
// Line events carry CLOCK_MONOTONIC (gpiolib cdev); each is moved to
// CLOCK_REALTIME, the fixes' clock, with the two clocks' offset.
#pragma once

#include <cstddef>
#include <memory>

#include "vlp/live/capture_stamp.h"
#include "vlp/live/gpio_lines.h"

namespace vlp::live {

class EpochListener {
 public:
  explicit EpochListener(std::unique_ptr<RisingEdgeInput> input) : input_(std::move(input)) {}

  // Reads every edge queued so far (never waits). Errors throw vlp::Error.
  void Drain();
  const EpochEdges& edges() const { return edges_; }
  size_t edges_seen() const { return seen_; }

 private:
  std::unique_ptr<RisingEdgeInput> input_;
  EpochEdges edges_;
  size_t seen_ = 0;
};

}  // namespace vlp::live
