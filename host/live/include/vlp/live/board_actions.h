// What `vlp board` does with its lines: pulse the MCU reset, and collect the
// firmware's per-window epoch pulses and measure their period.
#pragma once

#include <atomic>
#include <chrono>
#include <cstddef>
#include <functional>
#include <vector>

#include "vlp/live/gpio_lines.h"

namespace vlp::live {

// Asserts the line, holds it for `pulse`, releases it.
void PulseReset(OutputLine& line, std::chrono::milliseconds pulse);

struct EpochCollection {
  std::vector<std::chrono::nanoseconds> timestamps;
  bool timed_out = false;    // no edge within the timeout
  bool interrupted = false;  // stop was set
};

// Collects up to `count` rising edges (0: until timeout or stop); on_pulse
// is called with each as it arrives.
EpochCollection CollectEpochs(RisingEdgeInput& input, size_t count, std::chrono::milliseconds timeout,
                              const std::atomic<bool>* stop,
                              const std::function<void(size_t, std::chrono::nanoseconds)>& on_pulse);

struct EpochPeriod {
  size_t intervals = 0;
  double mean_s = 0, min_s = 0, max_s = 0, std_s = 0;  // std: sample standard deviation
};

// Intervals between consecutive timestamps (needs >= 2).
EpochPeriod MeasurePeriod(const std::vector<std::chrono::nanoseconds>& timestamps);

}  // namespace vlp::live
