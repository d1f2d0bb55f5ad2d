// Where the stream is relative to the windows: absolute sample index, the
// current window's start and how many of its samples were seen or lost.
// Windows are aligned to absolute time (window k = samples [kN, (k+1)N)),
// also across overruns, so window indices always mean the same instant.
#pragma once

#include <stdint.h>

namespace vlp::demod {

class WindowClock {
 public:
  constexpr explicit WindowClock(uint32_t window_samples = 1) : n_(window_samples) {}

  constexpr uint32_t window_samples() const { return n_; }
  constexpr uint64_t now() const { return now_; }
  constexpr uint64_t window_start() const { return now_ - position_; }
  constexpr uint32_t position() const { return position_; }
  constexpr uint32_t remaining() const { return n_ - position_; }
  constexpr uint32_t missing() const { return missing_; }

  // Samples seen (present == true) or lost (false); never crosses a window end.
  constexpr void Advance(uint32_t samples, bool present) {
    now_ += samples;
    position_ += samples;
    if (!present) missing_ += samples;
  }
  constexpr bool window_complete() const { return position_ == n_; }
  constexpr void StartNextWindow() {
    position_ = 0;
    missing_ = 0;
  }
  constexpr void Reset() { *this = WindowClock(n_); }

 private:
  uint32_t n_;
  uint64_t now_ = 0;
  uint32_t position_ = 0;
  uint32_t missing_ = 0;
};

}  // namespace vlp::demod
