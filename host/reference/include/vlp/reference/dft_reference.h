// The quantity both demodulator banks compute, in double precision:
// Z_c = sum_t x_c[t] e^{-j w t}, t the absolute sample index, for each channel.
#pragma once

#include <cmath>
#include <complex>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "vlp/ring/adc_frame.h"

namespace vlp::reference {

using ChannelDft = std::complex<double>[kChannels];

// w = 2 pi frequency_hz / sample_rate_hz; frames start at absolute index first_sample.
inline void DftAt(const AdcFrame* frames, std::size_t n, double frequency_hz,
                  double sample_rate_hz, std::uint64_t first_sample,
                  std::complex<double> out[kChannels]) {
  const double w = 2.0 * M_PI * frequency_hz / sample_rate_hz;
  for (std::size_t c = 0; c < kChannels; ++c) out[c] = 0;
  for (std::size_t t = 0; t < n; ++t) {
    // Reduce the phase exactly enough: (first_sample + t) * w can be large.
    const double phase = std::fmod(w * static_cast<double>(first_sample + t), 2.0 * M_PI);
    const std::complex<double> e(std::cos(phase), -std::sin(phase));
    for (std::size_t c = 0; c < kChannels; ++c) out[c] += static_cast<double>(frames[t].ch[c]) * e;
  }
}

// Peak amplitude (LSB) of a tone from its DFT over n samples.
inline double AmplitudeFromDft(std::complex<double> z, std::size_t n) {
  return 2.0 * std::abs(z) / static_cast<double>(n);
}

}  // namespace vlp::reference
