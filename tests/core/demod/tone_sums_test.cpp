#include "vlp/demod/tone_sums.h"

#include <gtest/gtest.h>

#include <complex>

namespace vlp::demod {
namespace {

// The closed forms plus the taper's sum against the plain sum of w_u e^{j w u}.
TEST(TaperedToneSums, MatchTheDirectSum) {
  for (uint32_t n : {10u, 999u, 2000u, 65536u}) {
    for (uint16_t taper_permille : {0, 100, 250, 1000}) {
      for (double f : {0.0123, 0.05, 0.31, 0.4999}) {
        const uint32_t word = nco::FrequencyWord(f, 1.0);
        const WindowTaper taper(n, taper_permille);
        std::complex<double> half, whole;
        for (uint32_t u = 0; u < n; ++u) {
          const double w = taper.WeightQ15(u) / 32768.0;
          const std::complex<double> e = std::polar(1.0, 2 * M_PI * (word * 2.3283064365386963e-10) * u);
          (u < n / 2 ? half : whole) += w * e;
        }
        whole += half;
        const TaperedToneSums s = ComputeTaperedToneSums(taper, word, n);
        // Relative to the sum's largest possible size (n): the NCO's phases
        // are good to 5e-9, a direct sum of 65 536 terms to ~1e-12.
        const double tol = 1e-7 * n;
        EXPECT_NEAR(s.first_half.re, half.real(), tol) << n << " " << taper_permille << " " << f;
        EXPECT_NEAR(s.first_half.im, half.imag(), tol) << n << " " << taper_permille << " " << f;
        EXPECT_NEAR(s.whole.re, whole.real(), tol) << n << " " << taper_permille << " " << f;
        EXPECT_NEAR(s.whole.im, whole.imag(), tol) << n << " " << taper_permille << " " << f;
      }
    }
  }
}

}  // namespace
}  // namespace vlp::demod
