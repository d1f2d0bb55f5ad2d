#include "vlp/sim/adc.h"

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
  long code = std::lround(value / full_scale_ * static_cast<double>(1L << bits_));
  if (!std::isfinite(value) || code < 0) {
    code = 0;
    ++clipped_;
  } else if (code > top) {
    code = top;
    ++clipped_;
  }
  return static_cast<int16_t>((code - (1L << (bits_ - 1))) * (1L << (16 - bits_)));
}

double Adc::ToInput(int16_t sample) const {
  const long code = sample / (1L << (16 - bits_)) + (1L << (bits_ - 1));
  return static_cast<double>(code) * lsb();
}

}  // namespace vlp::sim
