// Band-pass discrimination (paper Section 3.1.1): per emitter and channel a
// band-pass filter, running continuously across windows as an analogue bank
// would; per window the RMS of each output (and, for the coherent
// estimator, its projection on the four channels' summed output).
//
// Filter: two cascaded RBJ band-pass biquads (0 dB at the centre), each of
// bandwidth B = clamp(4 fs/N, ..., spacing/4, f/4), where spacing is the
// distance to the nearest other emitter: narrow enough to reject the
// neighbours (>= 2 fs/N away after Validate) and the ambient flicker near
// DC, no narrower than the window needs. The state starts as if the first
// sample had been applied forever, so the ambient DC causes no start-up ring.
#pragma once

#include <cstddef>
#include <vector>

#include "vlp/dsp/host_window.h"

namespace vlp::dsp {

struct Biquad {
  double b0 = 0, b1 = 0, b2 = 0, a1 = 0, a2 = 0;
};

// RBJ cookbook band-pass, constant 0 dB peak gain, centre f, -3 dB width B.
Biquad DesignBandPass(double f_hz, double bandwidth_hz, double fs_hz);

class BandPassBank {
 public:
  explicit BandPassBank(const HostBankConfig& config);

  void Process(const AdcFrame* frames, size_t n, const HostWindowSink& sink);

  double bandwidth_hz(size_t k) const { return bandwidth_[k]; }

 private:
  struct State {
    double s1 = 0, s2 = 0;
  };
  void EmitWindow(const HostWindowSink& sink);

  HostBankConfig config_;
  std::vector<Biquad> filter_;
  std::vector<double> bandwidth_;
  // [emitter][channel][section]
  std::vector<State> state_;
  // Per window: sum y_c^2, sum y_c y_tot, sum y_tot^2 per emitter.
  std::vector<double> sum_sq_, sum_cross_, sum_total_sq_;
  bool started_ = false;
  uint32_t position_ = 0;
  uint64_t next_window_ = 0;
  WindowStatistics stats_;
};

}  // namespace vlp::dsp
