// ADC model: a unipolar converter of `bits` bits spanning [0, full_scale) of
// the input (photocurrent, uA), stored as signed 16-bit PCM with mid-scale at
// 0 and the code left-aligned (code - 2^(bits-1)) << (16 - bits). Inputs
// outside the range are clipped; samples at a rail (code 0 or the top code,
// clipped or not: the receiver cannot tell them apart) are counted. With 16
// bits the rails are int16's, which `vlp replay` counts by default; with fewer
// the top code (32752 for 12 bits) is not replay's rail (32767).
#pragma once

#include <cstdint>

namespace vlp::sim {

class Adc {
 public:
  Adc(int bits, double full_scale);  // throws vlp::Error for bits outside 1..16 or full_scale <= 0
  int16_t Convert(double value);
  // Input value represented by a stored sample (inverse of Convert up to rounding).
  double ToInput(int16_t sample) const;
  uint64_t clipped() const { return clipped_; }  // samples at a rail so far
  int bits() const { return bits_; }
  double lsb() const { return full_scale_ / static_cast<double>(1L << bits_); }

 private:
  int bits_;
  double full_scale_;
  uint64_t clipped_ = 0;
};

}  // namespace vlp::sim
