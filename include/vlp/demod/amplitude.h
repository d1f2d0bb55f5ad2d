// |Z| of a channel's complex sum, and the amplitude it stands for, in
// integers only (bit-exact on MCU and host).
#pragma once

#include <stdint.h>

#include "vlp/demod/window_result.h"
#include "vlp/fixed/fixed_math.h"

namespace vlp::demod {

// |Z|^2 with both parts shifted below 2^31 so that their squares add in 64
// bits; the shift is returned in *shift (|Z|^2 ~ result << 2 shift).
inline uint64_t SquaredMagnitudeShifted(const ChannelIq& z, int* shift) {
  const uint64_t ai = fixed::Abs64(z.i), aq = fixed::Abs64(z.q);
  const int s = fixed::NormalizingShift(ai > aq ? ai : aq, 31);
  const uint64_t i = ai >> s, q = aq >> s;
  *shift = s;
  return i * i + q * q;
}

// floor(|Z|) to 2^-31 relative (|Z| ~ result << *shift).
inline uint32_t MagnitudeShifted(const ChannelIq& z, int* shift) {
  return fixed::Isqrt64(SquaredMagnitudeShifted(z, shift));
}

// The factor from |Z| to the peak amplitude in LSB, Q8: 2 * 256 / (W scale),
// W the window's weight sum (weight_sum_q15 / 2^15); 0 for an empty window.
// Once per window: a division is ~600 instructions of soft double on an MCU.
inline double AmplitudeQ8Factor(uint64_t weight_sum_q15, uint32_t scale) {
  if (weight_sum_q15 == 0 || scale == 0) return 0;
  return 512.0 * 32768.0 / (static_cast<double>(weight_sum_q15) * static_cast<double>(scale));
}

// round(|Z| factor). Window-rate IEEE double with + * only: m << s is exact
// in double, so every target rounds the same.
inline uint32_t AmplitudeQ8(const ChannelIq& z, double factor) {
  if (!(factor > 0)) return 0;
  int s = 0;
  const uint32_t magnitude = MagnitudeShifted(z, &s);  // sets s: a statement of its own
  const double m = static_cast<double>(magnitude) * static_cast<double>(uint64_t{1} << s);
  const double q8 = m * factor + 0.5;
  return q8 >= 4294967295.0 ? 0xFFFFFFFFu : static_cast<uint32_t>(q8);
}

}  // namespace vlp::demod
