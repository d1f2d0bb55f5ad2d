// LED emitter: placement, Lambertian beam and the modulating waveform.
// Emitted optical power P(t) = P0 (1 + depth w(t')), with the emitter's own
// clock t' = t (1 + ppm 1e-6) + delay + jitter, and
//   FDMA:  w = sin(theta) + sum_h a_h sin(h theta),  theta = 2 pi (f t' + d t'^2 / 2)
//          (d: the drift in Hz/s, a fault: the tone leaves its band)
//   CDMA:  w = c[floor(f t') mod L] sin(2 pi f t')  (Kasami BPSK, chip rate f).
// A dark emitter (a fault: configured, no light) emits nothing.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "vlp/cdma/kasami.h"
#include "vlp/sim/gaussian_noise.h"

namespace vlp::sim {

enum class Modulation { kSine, kKasami };

struct Harmonic {
  int order = 2;
  double relative_amplitude = 0.0;
};

struct Emitter {
  int id = 1;
  std::array<double, 3> position_mm{0, 0, 3000};
  std::array<double, 3> normal{0, 0, -1};  // beam axis (need not be unit)
  double half_power_angle_deg = 60.0;
  double power_w = 1.0;  // mean optical power P0
  double modulation_depth = 1.0;
  Modulation modulation = Modulation::kSine;
  double frequency_hz = 50e3;
  int kasami_bits = 10;
  int kasami_index = 1;
  double clock_ppm = 0.0;
  double jitter_rms_s = 0.0;
  double delay_s = 0.0;
  std::vector<Harmonic> harmonics;
  bool dark = false;            // configured in receiver.toml, but no light
  double drift_hz_per_s = 0.0;  // sine only: f(t') = frequency_hz + drift t'
};

class EmitterWaveform {
 public:
  EmitterWaveform(const Emitter& e, uint64_t seed);
  // w at receiver time t (s) of sample `index` (the index keys the jitter).
  double Value(double t_s, uint64_t index) const;
  // The tone's (or chip rate's) frequency at receiver time t (s), as the
  // receiver sees it: (f + d t') (1 + ppm 1e-6), jitter left out.
  double FrequencyHz(double t_s) const;
  const cdma::Chips& chips() const { return chips_; }

 private:
  Emitter e_;
  cdma::Chips chips_;
  CounterGaussian jitter_;
};


}  // namespace vlp::sim
