#include "vlp/sim/adc.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "vlp/common/error.h"

namespace vlp::sim {

Adc::Adc(int bits, double full_scale) : bits_(bits), full_scale_(full_scale) {
  if (bits < 1 || bits > 16) throw vlp::Error("adc", "bits must be 1..16, got " + std::to_string(bits));
  if (!(full_scale > 0.0)) throw vlp::Error("adc", "full scale must be > 0");
}

int16_t Adc::Convert(double value) {
  const long top = (1L << bits_) - 1;
  long code = std::isfinite(value) ? std::lround(std::clamp(value / full_scale_, -1.0, 2.0) *
                                                  static_cast<double>(1L << bits_))
                                    : 0;
  code = std::clamp(code, 0L, top);
  if (code == 0 || code == top) ++clipped_;  // at a rail, as the receiver counts it
  return static_cast<int16_t>((code - (1L << (bits_ - 1))) * (1L << (16 - bits_)));
}

double Adc::ToInput(int16_t sample) const {
  const long code = sample / (1L << (16 - bits_)) + (1L << (bits_ - 1));
  return static_cast<double>(code) * lsb();
}

}  // namespace vlp::sim
