// Interference test: is an emitter's tone alone in its band? (docs/fixed-point.md,
// "Interference"). A tone at the emitter's frequency gives the same pattern
// over the four anodes in both halves of the window, up to one common
// complex factor g (a clock offset rotates it, a change of the light scales
// it). A second tone near the emitter's bin (a drifted emitter, a foreign
// modulated source) rotates against it between the halves and, its spot
// being elsewhere, with another pattern: the halves disagree. That second
// tone biases the impact point, and the broadband noise it adds to every
// emitter's SNR hides the bias from locate's chi^2 test.
//
// Per emitter k, the halves' sums Z1, Z2 = Z - Z1 are first rid of what the
// window's other content leaks into them through the cut at N/2 (the whole
// window's taper does not cover a half): every other emitter's tone and each
// half's tone-free mean, from the bank's own estimates and the taper-weighted
// unit-tone sums over each half (tables computed once per configuration).
// The tones' images at -w leak ~1e-3 of a tone, below the noise and the 1 %
// floor, and are left in. Then
//   R_k = min_g sum_c |Z2_c - g Z1_c|^2  (6 real degrees of freedom of noise).
// White noise gives every emitter's R the same scale, so R_k over the mean of
// the K' other detected emitters' R is F(6, 6K'): the emitter is flagged
// kFlagInterference when that ratio exceeds the F quantile at the detection
// P_fa (detection_pfa) AND the halves differ by more than kInterferenceFraction
// of the tone (R_k > fraction^2 sum_c |Z1_c|^2: a strong emitter's own
// model error is not noise). No test with fewer than two detected emitters,
// nor in a window with missing samples (no halves: snr_estimate.h).
//
// Single precision (the M4F's FPU), IEEE + - * / only: the same bits on MCU
// and host. Freestanding.
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "vlp/demod/bank_config.h"
#include "vlp/demod/window_result.h"
#include "vlp/demod/window_taper.h"
#include "vlp/impact/detection.h"
#include "vlp/impact/snr_estimate.h"
#include "vlp/nco/nco.h"

namespace vlp::impact {

// The halves may differ by this fraction of the tone before it counts (1 %).
inline constexpr float kInterferenceFraction = 0.01f;

struct ComplexF {
  float re = 0;
  float im = 0;
};

inline ComplexF Mul(ComplexF a, ComplexF b) { return {a.re * b.re - a.im * b.im, a.re * b.im + a.im * b.re}; }

struct InterferenceTables {
  bool enabled = false;
  // Taper-weighted sums of e^{j v u} over the first half (1) and the second
  // (2), from the window's start, for v = w_m - w_k (diff, m != k) and -w_k
  // (mean).
  ComplexF diff1[demod::kMaxEmitters][demod::kMaxEmitters], diff2[demod::kMaxEmitters][demod::kMaxEmitters];
  ComplexF mean1[demod::kMaxEmitters], mean2[demod::kMaxEmitters];
  // F(6, 6K') upper quantile at the detection P_fa, K' = 1 .. emitters - 1.
  float f_critical[demod::kMaxEmitters] = {};
};

namespace interference_detail {

inline ComplexF Phasor(uint32_t phase) {
  constexpr float kQ30 = 1.0f / 1073741824.0f;
  const nco::CosSin p = nco::CosSinQ30(phase);
  return {static_cast<float>(p.cos) * kQ30, static_cast<float>(p.sin) * kQ30};
}

// sum_{a <= u < b} e^{j v u}, closed form (word != 0).
inline ComplexF FlatSum(uint32_t word, uint32_t a, uint32_t b) {
  if (b <= a) return {};
  const ComplexF end = Phasor(word * b), start = Phasor(word * a), step = Phasor(word);
  const float nr = end.re - start.re, ni = end.im - start.im, dr = step.re - 1.0f, di = step.im;
  const float inv = 1.0f / (dr * dr + di * di);
  return {(nr * dr + ni * di) * inv, (ni * dr - nr * di) * inv};
}

// The closed-form parts of both halves' weighted sums of e^{j v u}, given
// the rising taper's sum (the falling one is its mirror: the taper's zones
// lie inside their halves, window_taper.h). Single precision: the tables
// need to be good to well below 1 %.
inline void HalfSums(ComplexF rising, uint32_t word, uint32_t t, uint32_t n, ComplexF* first, ComplexF* second) {
  const uint32_t half = n / 2;
  const ComplexF last = Phasor(word * (n - 1));  // sum_p w_p e^{j v (N-1-p)} = e^{j v (N-1)} conj(rising)
  const ComplexF falling = Mul(last, ComplexF{rising.re, -rising.im});
  const ComplexF flat1 = FlatSum(word, t, half), flat2 = FlatSum(word, half, n - t);
  *first = {rising.re + flat1.re, rising.im + flat1.im};
  *second = {flat2.re + falling.re, flat2.im + falling.im};
}

// e^y for y <= 0 (+ - * / only): (e^{y/64})^64, the inner by its series.
inline double ExpNonPositive(double y) {
  const double x = y / 64.0;
  double term = 1.0, sum = 1.0;
  for (int i = 1; i < 20; ++i) {
    term *= x / i;
    sum += term;
  }
  for (int i = 0; i < 6; ++i) sum *= sum;
  return sum;
}

// P(F(6, 6K) > f) = x^a (1 + a (1-x) + a (a+1)/2 (1-x)^2), x = K / (K + f),
// a = 3K: the incomplete beta I_x(3K, 3) in closed form.
inline double FSurvival(double f, int k) {
  const double x = k / (k + f), a = 3.0 * k, y = 1.0 - x;
  double power = 1.0, base = x;  // x^(3K) by squaring
  for (int e = 3 * k; e > 0; e >>= 1) {
    if (e & 1) power *= base;
    base *= base;
  }
  return power * (1.0 + a * y + a * (a + 1.0) / 2.0 * y * y);
}

}  // namespace interference_detail

// Once at configuration. multiple_q16 = -2 ln P_fa
// (ReceiverConfig::detection_multiple_q16); 0 turns the test off, as it
// does detection.
inline InterferenceTables ComputeInterferenceTables(const demod::BankConfig& config, uint32_t multiple_q16) {
  InterferenceTables t;
  if (multiple_q16 == 0 || config.num_emitters < 2 || config.num_emitters > demod::kMaxEmitters) return t;
  t.enabled = true;
  const demod::WindowTaper taper(config.window_samples, config.taper_permille);
  const uint32_t n = config.window_samples, taper_samples = taper.taper_samples();
  const size_t num = config.num_emitters;
  // The rising taper's sums sum_p w_p e^{j v p} for every v at once: each
  // weight computed once, each phasor by its step (the error over T steps,
  // ~T 1e-7, is far below what the tables need).
  constexpr size_t kMax = demod::kMaxEmitters;
  uint32_t word[kMax][kMax];  // [k][m]: w_m - w_k; [k][k]: -w_k
  ComplexF phasor[kMax][kMax], step[kMax][kMax], rising[kMax][kMax] = {};
  for (size_t k = 0; k < num; ++k)
    for (size_t m = 0; m < num; ++m) {
      word[k][m] = (m == k ? 0u : config.emitter[m].frequency_word) - config.emitter[k].frequency_word;
      phasor[k][m] = {1.0f, 0.0f};
      step[k][m] = interference_detail::Phasor(word[k][m]);
    }
  for (uint32_t p = 0; p < taper_samples; ++p) {
    const float w = static_cast<float>(taper.WeightQ15(p)) * (1.0f / 32768.0f);
    for (size_t k = 0; k < num; ++k)
      for (size_t m = 0; m < num; ++m) {
        rising[k][m].re += w * phasor[k][m].re;
        rising[k][m].im += w * phasor[k][m].im;
        phasor[k][m] = Mul(phasor[k][m], step[k][m]);
      }
  }
  for (size_t k = 0; k < num; ++k)
    for (size_t m = 0; m < num; ++m) {
      ComplexF* first = m == k ? &t.mean1[k] : &t.diff1[k][m];
      ComplexF* second = m == k ? &t.mean2[k] : &t.diff2[k][m];
      interference_detail::HalfSums(rising[k][m], word[k][m], taper_samples, n, first, second);
    }
  // Soft double on the MCU, once: 32 halvings per K' of a closed form.
  const double pfa = interference_detail::ExpNonPositive(-static_cast<double>(multiple_q16) / 131072.0);
  for (int others = 1; others < config.num_emitters; ++others) {
    double lo = 1.0, hi = 1e7;  // FSurvival falls with f
    for (int i = 0; i < 32; ++i) {  // to 0.003 of the quantile's range
      const double mid = 0.5 * (lo + hi);
      if (interference_detail::FSurvival(mid, others) > pfa) lo = mid;
      else hi = mid;
    }
    t.f_critical[others] = static_cast<float>(hi);
  }
  return t;
}

// R_k (in the bank's squared Z units) and sum_c |Z1_c|^2 of each emitter.
struct HalvesDisagreement {
  float residual[demod::kMaxEmitters] = {};
  float first_power[demod::kMaxEmitters] = {};
};

// Only the detected emitters (detected[k]) are measured and taken out of the
// others' halves: an undetected one's tone is at the noise's level.
// `means`: the window's tone-free half means (WindowNoise::means).
inline HalvesDisagreement MeasureHalvesDisagreement(const demod::WindowResult& r, const InterferenceTables& t,
                                                    const HalfMeans& means, const bool* detected) {
  HalvesDisagreement d;
  const size_t num = r.num_emitters;
  const float inv_w = 1.0f / (means.w1 + means.w2);
  const float scale = static_cast<float>(r.reference_scale);
  const uint32_t n0 = static_cast<uint32_t>(r.first_sample);
  // Once per window: each tone's Z / W and e^{j w_m n0}.
  ComplexF tone[demod::kMaxEmitters][kChannels] = {};
  ComplexF at_start[demod::kMaxEmitters] = {};
  for (size_t m = 0; m < num; ++m) {
    if (!detected[m]) continue;
    at_start[m] = interference_detail::Phasor(r.emitter[m].frequency_word * n0);
    for (size_t c = 0; c < kChannels; ++c)
      tone[m][c] = {Int64ToFloat(r.emitter[m].channel[c].i) * inv_w, Int64ToFloat(r.emitter[m].channel[c].q) * inv_w};
  }
  for (size_t k = 0; k < num; ++k) {
    if (!detected[k]) continue;
    ComplexF z1[kChannels], z2[kChannels];
    for (size_t c = 0; c < kChannels; ++c) {
      const demod::ChannelIq& h = r.emitter[k].first_half[c];
      const demod::ChannelIq& a = r.emitter[k].channel[c];
      z1[c] = {Int64ToFloat(h.i), Int64ToFloat(h.q)};
      z2[c] = {Int64ToFloat(a.i - h.i), Int64ToFloat(a.q - h.q)};
    }
    // Each half's mean: scale mu_h e^{-j w_k n0} S_h(-w_k).
    const ComplexF back = {at_start[k].re, -at_start[k].im};
    const ComplexF m1 = Mul(back, t.mean1[k]), m2 = Mul(back, t.mean2[k]);
    for (size_t c = 0; c < kChannels; ++c) {
      const float s1 = scale * means.first[c], s2 = scale * means.second[c];
      z1[c].re -= s1 * m1.re;
      z1[c].im -= s1 * m1.im;
      z2[c].re -= s2 * m2.re;
      z2[c].im -= s2 * m2.im;
    }
    // Tone m != k: (Z_m / W) e^{j(w_m - w_k) n0} S_h(w_m - w_k).
    for (size_t m = 0; m < num; ++m) {
      if (m == k || !detected[m]) continue;
      const ComplexF rot = Mul(at_start[m], back);
      const ComplexF d1 = Mul(rot, t.diff1[k][m]), d2 = Mul(rot, t.diff2[k][m]);
      for (size_t c = 0; c < kChannels; ++c) {
        const ComplexF e1 = Mul(tone[m][c], d1), e2 = Mul(tone[m][c], d2);
        z1[c].re -= e1.re;
        z1[c].im -= e1.im;
        z2[c].re -= e2.re;
        z2[c].im -= e2.im;
      }
    }
    // g = sum z2 conj(z1) / sum |z1|^2; R = sum |z2 - g z1|^2.
    float p1 = 0, gr = 0, gi = 0;
    for (size_t c = 0; c < kChannels; ++c) {
      p1 += z1[c].re * z1[c].re + z1[c].im * z1[c].im;
      gr += z2[c].re * z1[c].re + z2[c].im * z1[c].im;
      gi += z2[c].im * z1[c].re - z2[c].re * z1[c].im;
    }
    float residual = 0;
    if (p1 > 0) {
      gr /= p1;
      gi /= p1;
      for (size_t c = 0; c < kChannels; ++c) {
        const float er = z2[c].re - (gr * z1[c].re - gi * z1[c].im);
        const float ei = z2[c].im - (gr * z1[c].im + gi * z1[c].re);
        residual += er * er + ei * ei;
      }
    }
    d.residual[k] = residual;
    d.first_power[k] = p1;
  }
  return d;
}

// Whether emitter k's halves disagree beyond its detected peers' (see above);
// detected[j]: emitter j passed detection in this window.
inline bool Interfered(const HalvesDisagreement& d, const InterferenceTables& t, const bool* detected, size_t num,
                       size_t k) {
  if (!t.enabled || !detected[k]) return false;
  float sum = 0;
  int others = 0;
  for (size_t j = 0; j < num; ++j) {
    if (j == k || !detected[j]) continue;
    sum += d.residual[j];
    ++others;
  }
  if (others == 0) return false;
  const float mean = sum / static_cast<float>(others);
  return d.residual[k] > t.f_critical[others] * mean &&
         d.residual[k] > kInterferenceFraction * kInterferenceFraction * d.first_power[k];
}

}  // namespace vlp::impact
