#include "vlp/cdma/correlator.h"

#include <gtest/gtest.h>

#include <random>

namespace vlp::cdma {
namespace {

TEST(FftCorrelatorTest, MatchesTheDirectPeriodicSum) {
  const size_t n = 300;  // not a power of two on purpose
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g;
  std::vector<double> r(n), s(n), out(n);
  for (auto& v : r) v = g(rng);
  for (auto& v : s) v = g(rng);
  FftCorrelator corr(n);
  corr.Correlate(corr.Spectrum(r.data()), s.data(), out.data());
  for (size_t tau = 0; tau < n; tau += 13) {
    double direct = 0.0;
    for (size_t l = 0; l < n; ++l) direct += r[l] * s[(l + tau) % n];
    EXPECT_NEAR(out[tau], direct, 1e-9) << tau;
  }
}

}  // namespace
}  // namespace vlp::cdma
