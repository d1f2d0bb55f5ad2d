// Double-precision demodulators for the seed000 reproduction: the paper's
// methods as the paper configures them, on simulated double signals. They
// differ from host/dsp's banks on purpose: a fixed band-pass bandwidth per
// experiment (host/dsp derives it from the window and the emitter spacing),
// the IQ path's Butterworth low-pass, and filter states that start at rest
// (zero) in every trial. The band-pass coefficients are the same RBJ design
// as dsp::DesignBandPass.
#pragma once

#include <cmath>
#include <vector>

namespace vlp::reproduce::multiple_access {

// Full-window IQ (eqs. 5-12 with the low-pass = mean over the window):
// amplitude of the tone whose sin/cos tables are given.
inline double PrivateIqAmplitude(const double* x, const std::vector<double>& sin_t,
                                 const std::vector<double>& cos_t, size_t n) {
  double i_sum = 0.0, q_sum = 0.0;
  for (size_t k = 0; k < n; ++k) {
    i_sum += x[k] * sin_t[k];
    q_sum += x[k] * cos_t[k];
  }
  return 2.0 * std::hypot(i_sum, q_sum) / static_cast<double>(n);
}

// Direct-form-I biquad (RBJ cookbook coefficients).
struct PrivateBiquad {
  double b0 = 1, b1 = 0, b2 = 0, a1 = 0, a2 = 0;
  double x1 = 0, x2 = 0, y1 = 0, y2 = 0;
  static PrivateBiquad BandPass(double f0, double bandwidth_hz, double fs) {  // 0 dB peak gain
    const double w = 2 * M_PI * f0 / fs, q = f0 / bandwidth_hz, alpha = std::sin(w) / (2 * q);
    const double a0 = 1 + alpha;
    PrivateBiquad b;
    b.b0 = alpha / a0; b.b1 = 0; b.b2 = -alpha / a0;
    b.a1 = -2 * std::cos(w) / a0; b.a2 = (1 - alpha) / a0;
    return b;
  }
  static PrivateBiquad LowPass(double fc, double fs) {  // Butterworth (Q = 1/sqrt2)
    const double w = 2 * M_PI * fc / fs, alpha = std::sin(w) / (2 * M_SQRT1_2), c = std::cos(w);
    const double a0 = 1 + alpha;
    PrivateBiquad b;
    b.b0 = (1 - c) / 2 / a0; b.b1 = (1 - c) / a0; b.b2 = (1 - c) / 2 / a0;
    b.a1 = -2 * c / a0; b.a2 = (1 - alpha) / a0;
    return b;
  }
  double Step(double x) {
    const double y = b0 * x + b1 * x1 + b2 * x2 - a1 * y1 - a2 * y2;
    x2 = x1; x1 = x; y2 = y1; y1 = y;
    return y;
  }
};

}  // namespace vlp::reproduce::multiple_access
