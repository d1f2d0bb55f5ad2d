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
  bool valid = false;  // false if the four currents sum to <= 0
};

// Eqs. (1)-(2) on four non-normalised currents (any common scale), each
// |w_c| < 2^61 and the sum positive.
inline ImpactPoint ImpactFromCurrents(const int64_t w[kChannels], int32_t half_length_x_nm,
                                      int32_t half_length_y_nm) {
  ImpactPoint p;
  int64_t sum = w[kX1] + w[kX2] + w[kY1] + w[kY2];
  if (sum <= 0) return p;
  int64_t nx = (w[kX2] + w[kY1]) - (w[kX1] + w[kY2]);
  int64_t ny = (w[kX2] + w[kY2]) - (w[kX1] + w[kY1]);
  // Bring the sum below 2^31 so that n * L/2 fits in 64 bits; 31 bits of the
  // ratio are kept (2e-3 nm on a 9 mm PSD).
  const int s = fixed::NormalizingShift(static_cast<uint64_t>(sum), 31);
  sum >>= s;
  nx >>= s;
  ny >>= s;
  if (sum <= 0) return p;
  p.x_nm = static_cast<int32_t>(fixed::RoundDiv(nx * half_length_x_nm, sum));
  p.y_nm = static_cast<int32_t>(fixed::RoundDiv(ny * half_length_y_nm, sum));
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
