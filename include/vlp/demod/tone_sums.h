// Taper-weighted sums of a unit complex tone over the window, from the
// window's start: S(w, a, b) = sum_{a <= u < b} w_u e^{j w u}. They let the
// noise estimate (impact/snr_estimate.h) take each emitter's tone out of the
// window halves' weighted means exactly.
//
// Once per emitter at configuration, in double (+ - * / only: the same bits
// on the MCU's soft float and on the host): the flat part in closed form,
// the taper's T samples summed (the falling taper is the rising one's
// mirror, w_{N-1-p} = w_p). Phases from the NCO's table (nco.h).
#pragma once

#include <stdint.h>

#include "vlp/demod/window_taper.h"
#include "vlp/nco/nco.h"

namespace vlp::demod {

struct ComplexSum {
  double re = 0;
  double im = 0;
};

// e^{j w u} for a frequency word (w = 2 pi word / 2^32) at sample u, Q30 -> double.
inline ComplexSum UnitPhasor(uint32_t word, uint32_t u) {
  constexpr double kQ30 = 1.0 / (uint32_t{1} << 30);
  const nco::CosSin p = nco::CosSinQ30(word * u);
  return {p.cos * kQ30, p.sin * kQ30};
}

// sum_{a <= u < b} e^{j w u} = (e^{j w b} - e^{j w a}) / (e^{j w} - 1); word != 0.
inline ComplexSum FlatToneSum(uint32_t word, uint32_t a, uint32_t b) {
  if (b <= a) return {};
  const ComplexSum end = UnitPhasor(word, b), start = UnitPhasor(word, a), step = UnitPhasor(word, 1);
  const double nr = end.re - start.re, ni = end.im - start.im;
  const double dr = step.re - 1.0, di = step.im;
  const double inv = 1.0 / (dr * dr + di * di);
  return {(nr * dr + ni * di) * inv, (ni * dr - nr * di) * inv};
}

struct TaperedToneSums {
  ComplexSum first_half;  // S(w, 0, N/2)
  ComplexSum whole;       // S(w, 0, N)
};

// The taper's zones lie inside their halves (2 T <= N: window_taper.h).
inline TaperedToneSums ComputeTaperedToneSums(const WindowTaper& taper, uint32_t word, uint32_t n) {
  const uint32_t t = taper.taper_samples(), half = n / 2;
  ComplexSum rising;  // sum_{p < T} w_p e^{j w p}
  for (uint32_t p = 0; p < t; ++p) {
    const double w = taper.WeightQ15(p) * (1.0 / 32768.0);
    const ComplexSum e = UnitPhasor(word, p);
    rising.re += w * e.re;
    rising.im += w * e.im;
  }
  const ComplexSum flat1 = FlatToneSum(word, t, half), flat2 = FlatToneSum(word, half, n - t);
  // sum_{p < T} w_p e^{j w (N-1-p)} = e^{j w (N-1)} conj(rising)
  const ComplexSum last = UnitPhasor(word, n - 1);
  const ComplexSum falling = {last.re * rising.re + last.im * rising.im, last.im * rising.re - last.re * rising.im};
  TaperedToneSums s;
  s.first_half = {rising.re + flat1.re, rising.im + flat1.im};
  s.whole = {s.first_half.re + flat2.re + falling.re, s.first_half.im + flat2.im + falling.im};
  return s;
}

}  // namespace vlp::demod
