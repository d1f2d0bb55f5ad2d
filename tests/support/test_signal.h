// Synthetic PSD signals for the core's tests: tones with per-channel
// amplitudes, DC, flicker, white noise; rounded and clamped to int16 the way
// an ADC does.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "vlp/ring/adc_frame.h"

namespace vlp::test_support {

struct Tone {
  double frequency_hz = 0;
  double amplitude[kChannels] = {0, 0, 0, 0};  // peak, LSB
  double phase_rad = 0;
};

struct SignalSpec {
  double sample_rate_hz = 1e6;
  std::vector<Tone> tones;
  double dc[kChannels] = {0, 0, 0, 0};
  double flicker_hz = 100;
  double flicker_amplitude[kChannels] = {0, 0, 0, 0};
  double noise_rms = 0;  // per channel
  std::uint64_t seed = 1;
};

inline std::vector<AdcFrame> MakeSignal(const SignalSpec& s, std::size_t n,
                                        std::uint64_t first_sample = 0,
                                        std::size_t* clamped = nullptr) {
  std::vector<AdcFrame> frames(n);
  std::mt19937_64 rng(s.seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::size_t clamp_count = 0;
  for (std::size_t t = 0; t < n; ++t) {
    const double time = static_cast<double>(first_sample + t) / s.sample_rate_hz;
    for (std::size_t c = 0; c < kChannels; ++c) {
      double v = s.dc[c] + s.flicker_amplitude[c] * std::sin(2 * M_PI * s.flicker_hz * time);
      for (const Tone& tone : s.tones)
        v += tone.amplitude[c] * std::cos(2 * M_PI * tone.frequency_hz * time + tone.phase_rad);
      if (s.noise_rms > 0) v += s.noise_rms * gauss(rng);
      double r = std::nearbyint(v);
      if (r > 32767) { r = 32767; ++clamp_count; }
      if (r < -32768) { r = -32768; ++clamp_count; }
      frames[t].ch[c] = static_cast<std::int16_t>(r);
    }
  }
  if (clamped) *clamped = clamp_count;
  return frames;
}

inline Tone UniformTone(double f, double amplitude, double phase = 0.3) {
  Tone t;
  t.frequency_hz = f;
  for (double& a : t.amplitude) a = amplitude;
  t.phase_rad = phase;
  return t;
}

}  // namespace vlp::test_support
