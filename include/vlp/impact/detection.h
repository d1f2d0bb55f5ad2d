// Detection of each emitter in a window at a stated false-alarm rate
// (docs/fixed-point.md, "Detection"): with no emitter and white noise of
// power sigma^2 (LSB^2, summed over the four anodes), the reported amplitude
// A = 2 |sum_c Z_c| / (W scale) is Rayleigh with
//   sigma_A^2 = 2 sigma^2 G,   G = sum w_t^2 / (sum w_t)^2   (w: the taper),
// so P(A >= T) = exp(-T^2 / (2 sigma_A^2)) and T = sigma_A sqrt(-2 ln P_fa).
// sigma^2 is the window's residual (its taper-weighted AC power minus the K
// tone estimates' power and the step between its halves: snr_estimate.h),
// divided by what that removes on average (1 - 2 G - 2 K G; 1 - G - 2 K G
// without the halves), and
// floored at 1e-3 of the tones' power and at the ADC's quantisation noise.
//
// Integers where they matter: P_fa in whole 1e-15 units; -2 ln P_fa once at
// configuration (double, + - * / only) as Q16; per window a few single
// precision operations (+ - * /, correctly rounded on the M4F's FPU and on
// SSE: the same bits) give one integer threshold in the amplitude's Q8, and
// each emitter is one integer comparison.
//
// Freestanding (no heap, no libm).
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "vlp/demod/window_result.h"
#include "vlp/fixed/fixed_math.h"
#include "vlp/impact/snr_estimate.h"
#include "vlp/ring/adc_frame.h"

namespace vlp::impact {

// P_fa in whole units of 1e-15: 1 (1e-15) .. 1e15 (1: the test off).
inline constexpr uint64_t kPfaUnitsPerOne = 1000000000000000ull;
inline constexpr uint64_t kDefaultPfaUnits = 1000000000ull;  // 1e-6 per emitter-window
// The noise is believed down to this fraction of the window's tones' power
// (-30 dB): a receiver's dynamic range within one window (docs/fixed-point.md).
inline constexpr float kNoiseFloorOfTones = 1e-3f;
// An amplitude whose square is below the noise's own mean square (2 sigma_A^2,
// "the anode sum below the noise") is never detected: the multiple's floor
// whenever the test is on (P_fa <= e^-1 makes it no stricter).
inline constexpr uint32_t kBelowNoiseMultipleQ16 = 2u << 16;

namespace detection_detail {

// ln(x) for x >= 1, + - * / on doubles only (the same bits on every target):
// x = m 2^e with m in [1/sqrt2, sqrt2] (exact halvings), ln m = 2 atanh(t),
// t = (m - 1) / (m + 1), |t| < 0.172: 15 odd terms leave < 1e-22.
constexpr double LnAtLeastOne(double x) {
  int e = 0;
  while (x >= 2.0) {
    x *= 0.5;
    ++e;
  }
  if (x > 1.4142135623730951) {
    x *= 0.5;
    ++e;
  }
  const double t = (x - 1.0) / (x + 1.0);
  const double t2 = t * t;
  double sum = 0, power = t;
  for (int k = 1; k <= 29; k += 2) {
    sum += power / k;
    power *= t2;
  }
  return 2.0 * sum + e * 0.69314718055994531;
}

}  // namespace detection_detail

// -2 ln P_fa in Q16, nearest (the squared threshold in units of sigma_A^2);
// 0 for P_fa >= 1 (the test off). At most 69.08 (P_fa = 1e-15): 4527365 < 2^23.
// Once at configuration (soft double on the MCU: ~50 operations).
constexpr uint32_t NoiseMultipleQ16(uint64_t pfa_units) {
  if (pfa_units >= kPfaUnitsPerOne) return 0;
  if (pfa_units == 0) pfa_units = 1;
  const double ln_inverse =
      detection_detail::LnAtLeastOne(static_cast<double>(kPfaUnitsPerOne) / static_cast<double>(pfa_units));
  return static_cast<uint32_t>(2.0 * ln_inverse * 65536.0 + 0.5);
}

// The noise power (LSB^2, summed over the channels) detection believes for a
// window: the residual over what the weighted mean, the halves' step and the
// K tones remove of white noise on average, floored (see above). Single
// precision.
//   G = sum w^2 / (sum w)^2 (Q30 / Q15^2, exact scales)
//   E[weighted variance] = sigma^2 (1 - G);  E[halves' step] = sigma^2 G;
//   E[tone k] = 2 sigma^2 G
// The divisor is kept >= 1/8 (windows the bank's spacing rule already keeps
// far from it: 2 K G <= ~0.5).
inline float DetectionNoise(const demod::WindowResult& r, const WindowNoise& w, float* gain) {
  const float sum_w = static_cast<float>(r.weight_sum_q15);
  const float g = static_cast<float>(r.weight_sq_sum_q30) / (sum_w * sum_w);
  *gain = g;
  const float means = HasHalves(r) ? 2.0f : 1.0f;
  float dof = 1.0f - (means + 2.0f * static_cast<float>(r.num_emitters)) * g;
  if (dof < 0.125f) dof = 0.125f;
  float noise = static_cast<float>(w.residual) / dof;
  const float tones_floor = kNoiseFloorOfTones * static_cast<float>(w.tones);
  const float quantisation = static_cast<float>(kChannels) / 12.0f;
  if (!(noise >= tones_floor)) noise = tones_floor;
  if (noise < quantisation) noise = quantisation;
  return noise;
}

// The window's amplitude threshold in Q8: an emitter whose amplitude_q8 is
// below it is not detected. ceil(sqrt(T_q8^2)) with
//   T_q8^2 = 2^16 sigma_A^2 (-2 ln P_fa) = 2 sigma^2 G multiple_q16
// (the Q8 square's 2^16 and the multiple's Q16 cancel), so amplitude_q8 >= T
// exactly when amplitude_q8^2 >= ceil(T_q8^2). 0 when the test is off
// (multiple 0); UINT32_MAX when the window has no noise estimate (fewer than
// 2 samples) or T_q8^2 >= 1.8e19 (beyond any amplitude).
// Headroom: sigma^2 <= 4 * 2^30 LSB^2, G <= 1, multiple < 2^23: T_q8^2 < 2^56
// in float (24-bit mantissa, relative 6e-8: 3e-8 in T); the uint64 holds it.
inline uint32_t DetectionThresholdQ8(const demod::WindowResult& r, const WindowNoise& w, uint32_t multiple_q16) {
  if (multiple_q16 == 0) return 0;
  if (!w.valid || r.weight_sum_q15 == 0) return UINT32_MAX;
  const uint32_t multiple = multiple_q16 < kBelowNoiseMultipleQ16 ? kBelowNoiseMultipleQ16 : multiple_q16;
  float gain = 0;
  const float noise = DetectionNoise(r, w, &gain);
  const float t2 = 2.0f * noise * gain * static_cast<float>(multiple);
  if (!(t2 < 1.8e19f)) return UINT32_MAX;
  uint64_t square = static_cast<uint64_t>(t2);
  if (static_cast<float>(square) < t2) ++square;  // ceil
  uint64_t t = fixed::Isqrt64(square);
  if (t * t < square) ++t;
  return t > UINT32_MAX ? UINT32_MAX : static_cast<uint32_t>(t);
}

}  // namespace vlp::impact
