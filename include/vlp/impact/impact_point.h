// Impact point of one emitter's light on the PSD, eqs. (1)-(2) of the
// multiple-access paper:
//   x = Lx/2 ((I_X2 + I_Y1) - (I_X1 + I_Y2)) / sum,
//   y = Ly/2 ((I_X2 + I_Y2) - (I_X1 + I_Y1)) / sum,
// origin at the PSD centre, in integer nanometres (0.001 um resolution).
//
// Two estimators of the four currents from the channels' complex sums Z_c:
//   kCoherent  — projection of each Z_c on the emitter's common phase
//                (Z_tot = sum Z_c): I_c ~ Re(Z_c conj(Z_tot)). The four anodes
//                carry one signal, so this is the least-squares amplitude with
//                a shared phase; unbiased at low SNR. Default.
//   kMagnitude — |Z_c|, as in the paper (RMS per channel); biased upwards by
//                noise at low SNR.
#pragma once

#include <stdint.h>

#include "vlp/demod/window_result.h"
#include "vlp/fixed/fixed_math.h"
#include "vlp/ring/adc_frame.h"

namespace vlp::impact {

enum class Estimator : uint8_t { kCoherent = 0, kMagnitude = 1 };

struct ImpactPoint {
  int32_t x_nm = 0;
  int32_t y_nm = 0;
  bool valid = false;    // false if the four currents sum to <= 0
  bool off_psd = false;  // |x| > Lx/2 or |y| > Ly/2 (exact ratio, before rounding)
};

// Round(n * half_length / sum) saturated to the int32 range, for sum in
// (0, 2^31), |n| < 2^63 and half_length in [1, 2^30). Inside the PSD
// (|n| <= sum) the product is < 2^61. Beyond, |n| can be up to 2^63 times the
// sum (a near-zero sum of noisy coherent currents): |n| above bound = (2^31 / h + 1) * sum
// (< 2^62) already means |x| > 2^31 nm and saturates; below it |n * h| <=
// (2^31 + h) * sum < 1.5 * 2^62, so the product never overflows.
inline int32_t SaturatingScaledRatio(int64_t n, int64_t sum, int32_t half_length) {
  const int64_t bound = (int64_t{INT32_MAX} / half_length + 1) * sum;
  if (n > bound) return INT32_MAX;
  if (n < -bound) return -INT32_MAX;
  const int64_t v = fixed::RoundDiv(n * half_length, sum);
  return v > INT32_MAX ? INT32_MAX : v < -INT32_MAX ? -INT32_MAX : static_cast<int32_t>(v);
}

// Eqs. (1)-(2) on four non-normalised currents (any common scale), each
// |w_c| < 2^61 (so |nx|, |ny|, sum < 2^63); half lengths in [1, 2^30) nm
// (config Validate: PSD lengths in (0, 1 m]). Not valid if the sum is <= 0;
// off_psd if the ratio |n| / sum exceeds 1, decided on the exact integers.
// x, y are then still the formula's value (saturated to +-(2^31 - 1) nm).
// Only kCoherent currents can be negative and so exceed the ratio 1;
// kMagnitude's |Z_c| fold a spot beyond the edge back inside, unflagged.
inline ImpactPoint ImpactFromCurrents(const int64_t w[kChannels], int32_t half_length_x_nm,
                                      int32_t half_length_y_nm) {
  ImpactPoint p;
  int64_t sum = w[kX1] + w[kX2] + w[kY1] + w[kY2];
  if (sum <= 0) return p;
  int64_t nx = (w[kX2] + w[kY1]) - (w[kX1] + w[kY2]);
  int64_t ny = (w[kX2] + w[kY2]) - (w[kX1] + w[kY1]);
  p.off_psd = fixed::Abs64(nx) > static_cast<uint64_t>(sum) || fixed::Abs64(ny) > static_cast<uint64_t>(sum);
  // Bring the sum below 2^31 so that n * L/2 fits in 64 bits; 31 bits of the
  // ratio are kept (2e-3 nm on a 9 mm PSD).
  const int s = fixed::NormalizingShift(static_cast<uint64_t>(sum), 31);
  sum >>= s;
  nx >>= s;
  ny >>= s;
  if (sum <= 0) return p;
  p.x_nm = SaturatingScaledRatio(nx, sum, half_length_x_nm);
  p.y_nm = SaturatingScaledRatio(ny, sum, half_length_y_nm);
  p.valid = true;
  return p;
}

// Currents estimated from the channels' complex sums (see Estimator).
// Also returns |Z_tot| scaled: *total_magnitude << *total_shift.
inline ImpactPoint ImpactFromIq(const demod::EmitterIq& e, Estimator estimator,
                                int32_t half_length_x_nm, int32_t half_length_y_nm) {
  // One shift for all channels (ratios must not change): every part < 2^28,
  // so Z_tot < 2^30 and the products below < 2^59 (sums of 4 < 2^61).
  uint64_t max_abs = 0;
  for (const auto& z : e.channel) {
    const uint64_t ai = fixed::Abs64(z.i), aq = fixed::Abs64(z.q);
    if (ai > max_abs) max_abs = ai;
    if (aq > max_abs) max_abs = aq;
  }
  const int s = fixed::NormalizingShift(max_abs, 28);
  int64_t i[kChannels], q[kChannels];
  int64_t ti = 0, tq = 0;
  for (size_t c = 0; c < kChannels; ++c) {
    i[c] = e.channel[c].i >> s;
    q[c] = e.channel[c].q >> s;
    ti += i[c];
    tq += q[c];
  }
  int64_t w[kChannels];
  for (size_t c = 0; c < kChannels; ++c) {
    if (estimator == Estimator::kCoherent) {
      w[c] = i[c] * ti + q[c] * tq;
    } else {
      w[c] = fixed::Isqrt64(static_cast<uint64_t>(i[c] * i[c] + q[c] * q[c]));
    }
  }
  return ImpactFromCurrents(w, half_length_x_nm, half_length_y_nm);
}

}  // namespace vlp::impact
