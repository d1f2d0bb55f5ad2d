// Tukey (tapered-cosine) weights for the integrate-and-dump windows.
//
// A rectangular window leaks a neighbour's tone into an emitter's sum as
// soon as the emitters' clocks are a few ppm off their bins (-72..-80 dB
// for 10 000-sample windows, a 0.3 um impact-point floor). Tapering the
// first and last T samples with a raised cosine makes the far sidelobes fall
// as 1/k^3 while costing only ~(5/8) alpha / (1 - alpha/2)^2 - 1 in noise
// bandwidth (2 % at alpha = 0.1). alpha = 0 is the paper's rectangular
// integrate-and-dump.
//
// Weights are Q15 (<= 32767), computed on the fly from the NCO's cosine with
// integer arithmetic only: w(p) = (1 - cos(pi (p + 1/2) / T)) / 2.
#pragma once

#include <stdint.h>

#include "vlp/nco/nco.h"

namespace vlp::demod {

class WindowTaper {
 public:
  static constexpr int32_t kUnitWeightQ15 = 32768;  // samples outside the tapers

  constexpr WindowTaper() = default;
  // taper_permille: the tapered fraction of the window (both ends together).
  constexpr WindowTaper(uint32_t window_samples, uint16_t taper_permille)
      : n_(window_samples),
        t_(static_cast<uint32_t>((uint64_t{window_samples} * taper_permille + 1000) / 2000)),
        step_(t_ == 0 ? 0 : (uint64_t{1} << 62) / t_) {
    if (2 * t_ > n_) t_ = n_ / 2;
  }

  constexpr uint32_t taper_samples() const { return t_; }
  constexpr bool tapered(uint32_t position) const { return position < t_ || position >= n_ - t_; }

  // Next position (> position) where tapered() may change; n when none.
  constexpr uint32_t next_boundary(uint32_t position) const {
    if (t_ == 0) return n_;
    if (position < t_) return t_;
    if (position < n_ - t_) return n_ - t_;
    return n_;
  }

  // Weight of window position p, Q15 in [0, 32767]; kUnitWeightQ15 outside
  // the tapers.
  constexpr int32_t WeightQ15(uint32_t position) const {
    if (!tapered(position)) return kUnitWeightQ15;
    const uint32_t p = position < t_ ? position : n_ - 1 - position;
    // Phase (p + 1/2) / T of a half turn: ((2p + 1) * 2^62 / T) >> 32.
    const uint32_t phase = static_cast<uint32_t>(((2 * uint64_t{p} + 1) * step_) >> 32);
    const int64_t one_minus_cos = int64_t{nco::kSineAmplitude} - nco::CosSinQ30(phase).cos;  // [0, 2^31)
    return static_cast<int32_t>((one_minus_cos * 32767 + (int64_t{1} << 30)) >> 31);
  }

 private:
  uint32_t n_ = 1;
  uint32_t t_ = 0;
  uint64_t step_ = 0;
};

}  // namespace vlp::demod
