// |Z| of a channel's complex sum, and the amplitude it stands for, in
// integers only (bit-exact on MCU and host).
#pragma once

#include <stdint.h>

#include "vlp/demod/window_result.h"
#include "vlp/fixed/fixed_math.h"

namespace vlp::demod {

// floor(|Z|) to 2^-31 relative: both parts are shifted below 2^31 so that
// their squares add in 64 bits; the shift is returned in *shift
// (|Z| ~ result << shift).
inline uint32_t MagnitudeShifted(const ChannelIq& z, int* shift) {
  const uint64_t ai = fixed::Abs64(z.i), aq = fixed::Abs64(z.q);
  const int s = fixed::NormalizingShift(ai > aq ? ai : aq, 31);
  const uint64_t i = ai >> s, q = aq >> s;
  *shift = s;
  return fixed::Isqrt64(i * i + q * q);
}

// Peak amplitude in LSB, Q8: round(2 |Z| 256 / (n scale)).
inline uint32_t AmplitudeQ8(const ChannelIq& z, uint32_t n, uint32_t scale) {
  if (n == 0 || scale == 0) return 0;
  int s = 0;
  const uint64_t m = MagnitudeShifted(z, &s);
  // m << s <= 2^51; times 512 still below 2^63.
  const uint64_t numerator = (m << s) * 512u;
  const uint64_t denominator = uint64_t{n} * scale;
  const uint64_t q8 = (numerator + denominator / 2) / denominator;
  return q8 > 0xFFFFFFFFu ? 0xFFFFFFFFu : static_cast<uint32_t>(q8);
}

}  // namespace vlp::demod
