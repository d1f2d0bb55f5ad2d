#include "vlp/nco/nco.h"

#include <fftw3.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

namespace vlp::nco {
namespace {

TEST(SineTable, MatchesLibmToHalfAnLsb) {
  for (size_t i = 0; i <= kSineTableSize; ++i) {
    const double expected = kSineAmplitude * std::sin(2 * M_PI * static_cast<double>(i) / kSineTableSize);
    ASSERT_LE(std::abs(kSineTable.value[i] - expected), 0.5 + 1e-6) << i;
  }
}

TEST(Nco, InterpolatedCosSinWithinBound) {
  // Taylor step bound (pi / 1024)^3 / 6 plus a few Q30 roundings.
  const double bound = std::pow(M_PI / kSineTableSize, 3) / 6 + 4.0 / kSineAmplitude;
  double worst = 0;
  for (uint64_t p = 0; p < (uint64_t{1} << 32); p += 0x1001u * 7u) {
    const uint32_t phase = static_cast<uint32_t>(p);
    const CosSin cs = CosSinQ30(phase);
    const double angle = 2 * M_PI * phase / 4294967296.0;
    worst = std::max(worst, std::abs(cs.cos / double(kSineAmplitude) - std::cos(angle)));
    worst = std::max(worst, std::abs(cs.sin / double(kSineAmplitude) - std::sin(angle)));
  }
  EXPECT_LE(worst, bound);
}

TEST(Nco, PreciseCosSinIsRoundedExact) {
  for (uint64_t p = 0; p < (uint64_t{1} << 32); p += 0x1234567u) {
    const uint32_t phase = static_cast<uint32_t>(p);
    const CosSin cs = PreciseCosSinQ30(phase);
    const double angle = 2 * M_PI * phase / 4294967296.0;
    ASSERT_LE(std::abs(cs.cos - kSineAmplitude * std::cos(angle)), 0.5 + 1e-6) << phase;
    ASSERT_LE(std::abs(cs.sin - kSineAmplitude * std::sin(angle)), 0.5 + 1e-6) << phase;
  }
}

TEST(Nco, FrequencyWordAndPhaseAdvance) {
  EXPECT_EQ(FrequencyWord(250000, 1e6), 1u << 30);
  EXPECT_NEAR(WordFrequency(FrequencyWord(50000, 1e6), 1e6), 50000, 1e6 / 4294967296.0);
  Nco a(FrequencyWord(12345.6, 1e6)), b(a.frequency_word());
  for (int i = 0; i < 1000; ++i) a.Next();
  b.Advance(1000);
  EXPECT_EQ(a.phase(), b.phase());
}

// Spur level of the Q15 output (what the IQ bank's reference tables hold):
// a tone exactly on an FFT bin of a 2^16-point transform is periodic in the
// transform, so every other bin's power is a spur (no window needed).
double WorstSpurDbc(double bin_fraction_turns, int table_length_log2 = 16) {
  const int n = 1 << table_length_log2;
  const uint32_t word = static_cast<uint32_t>(bin_fraction_turns * 4294967296.0);
  Nco nco(word);
  std::vector<double> x(n);
  for (int t = 0; t < n; ++t) x[t] = RoundQ30ToQ15(nco.Next().cos);
  std::vector<fftw_complex> spectrum(n / 2 + 1);
  fftw_plan plan = fftw_plan_dft_r2c_1d(n, x.data(), spectrum.data(), FFTW_ESTIMATE);
  fftw_execute(plan);
  fftw_destroy_plan(plan);
  const int carrier = static_cast<int>(std::llround(bin_fraction_turns * n));
  double carrier_power = 0, worst = 0;
  for (int k = 0; k <= n / 2; ++k) {
    const double p = spectrum[k][0] * spectrum[k][0] + spectrum[k][1] * spectrum[k][1];
    if (k == carrier) carrier_power = p; else worst = std::max(worst, p);
  }
  return 10 * std::log10(worst / carrier_power);
}

TEST(Nco, SpursBelowMinus90Dbc) {
  // Bins chosen so that the phase exercises every interpolation fraction.
  for (int bin : {3277, 4591, 12345, 1}) {
    const double dbc = WorstSpurDbc(bin / 65536.0);
    std::printf("NCO Q15 output, bin %d of 65536: worst spur %.1f dBc\n", bin, dbc);
    EXPECT_LE(dbc, -90.0) << "bin " << bin;
  }
}

}  // namespace
}  // namespace vlp::nco
