#include "vlp/cdma/bpsk.h"

#include <cmath>

namespace vlp::cdma {

double BpskValue(const Chips& chips, double frequency_hz, double t_s) {
  const double cycles = frequency_hz * t_s;
  const double whole = std::floor(cycles);
  const long length = static_cast<long>(chips.size());
  long index = static_cast<long>(std::fmod(whole, static_cast<double>(length)));
  if (index < 0) index += length;
  // sin(2 pi f t) = sin(2 pi * fractional cycles): exact at chip edges.
  return chips[static_cast<size_t>(index)] * std::sin(2.0 * M_PI * (cycles - whole));
}

std::vector<double> BpskWaveform(const Chips& chips, double frequency_hz, double sample_rate_hz,
                                 size_t count, double delay_s) {
  std::vector<double> out(count);
  for (size_t i = 0; i < count; ++i) {
    out[i] = BpskValue(chips, frequency_hz, static_cast<double>(i) / sample_rate_hz - delay_s);
  }
  return out;
}

}  // namespace vlp::cdma
