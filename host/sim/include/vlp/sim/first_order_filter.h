// First-order low-pass response of the PSD + transimpedance stage (a 9x9 mm
// pin-cushion PSD has about 200 kHz of bandwidth). Discretised by matching the
// pole: y[n] = y[n-1] + a (x[n] - y[n-1]), a = 1 - exp(-2 pi fc / fs), whose
// steady-state gain at frequency f is close to 1/sqrt(1 + (f/fc)^2) for f << fs.
#pragma once

#include <cmath>

namespace vlp::sim {

class FirstOrderLowPass {
 public:
  FirstOrderLowPass(double cutoff_hz, double sample_rate_hz)
      : a_(cutoff_hz <= 0.0 ? 1.0 : 1.0 - std::exp(-2.0 * M_PI * cutoff_hz / sample_rate_hz)) {}
  void Reset(double y) { y_ = y; }
  double Step(double x) {
    y_ += a_ * (x - y_);
    return y_;
  }
  double coefficient() const { return a_; }

 private:
  double a_;
  double y_ = 0.0;
};

}  // namespace vlp::sim
