#include "vlp/fixed/fixed_math.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "vlp/fixed/deterministic_log.h"

namespace vlp::fixed {
namespace {

TEST(FixedMath, MulQ30MatchesWideProduct) {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 200000; ++trial) {
    // |a| < 2^61 and any b: the result fits in 64 bits.
    const int64_t a = static_cast<int64_t>(rng()) >> (3 + trial % 40);
    const int32_t b = static_cast<int32_t>(rng());
    const __int128 exact = static_cast<__int128>(a) * b;
    ASSERT_EQ(MulQ30(a, b), static_cast<int64_t>(exact >> 30)) << a << " * " << b;
    ASSERT_EQ(MulQ30Round(a, b), static_cast<int64_t>((exact + (__int128{1} << 29)) >> 30));
  }
  EXPECT_EQ(MulQ30(int64_t{1} << 40, 1 << 30), int64_t{1} << 40);
  EXPECT_EQ(MulQ30(-3, 1 << 29), -2);  // floor(-1.5)
}

TEST(FixedMath, IsqrtIsFloorOfSqrt) {
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 100000; ++trial) {
    const uint64_t v = rng() >> (trial % 64);
    const uint64_t r = Isqrt64(v);
    ASSERT_LE(static_cast<__int128>(r) * r, v);
    ASSERT_GT(static_cast<__int128>(r + 1) * (r + 1), v);
  }
  // Perfect squares and their neighbours, where a floor goes wrong first.
  for (int trial = 0; trial < 100000; ++trial) {
    const uint64_t r = (rng() >> (32 + trial % 32)) | 1;
    ASSERT_EQ(Isqrt64(r * r), r);
    ASSERT_EQ(Isqrt64(r * r - 1), r - 1);
    ASSERT_EQ(Isqrt64(r * r + 2 * r), r);  // (r + 1)^2 - 1
  }
  EXPECT_EQ(Isqrt64(0), 0u);
  EXPECT_EQ(Isqrt64(1), 1u);
  EXPECT_EQ(Isqrt64(0xFFFFFFFE00000001ull), 0xFFFFFFFFu);  // (2^32 - 1)^2
  EXPECT_EQ(Isqrt64(0xFFFFFFFE00000000ull), 0xFFFFFFFEu);
  EXPECT_EQ(Isqrt64(std::numeric_limits<uint64_t>::max()), 0xFFFFFFFFu);
}

TEST(FixedMath, RoundDivAndShift) {
  EXPECT_EQ(RoundDiv(7, 2), 4);
  EXPECT_EQ(RoundDiv(-7, 2), -4);
  EXPECT_EQ(RoundDiv(5, 3), 2);
  EXPECT_EQ(NormalizingShift(uint64_t{1} << 40, 31), 10);
  EXPECT_EQ(NormalizingShift(100, 31), 0);
  EXPECT_EQ(BitLength(0), 0);
  EXPECT_EQ(BitLength(255), 8);
}

TEST(FixedMath, DeterministicLog10fMatchesLibmToSinglePrecision) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> exponent(-44.0, 38.0);
  double worst = 0;
  for (int trial = 0; trial < 200000; ++trial) {
    const float x = static_cast<float>(std::pow(10.0, exponent(rng)));
    if (!(x > 0.0f)) continue;
    worst = std::max(worst, std::abs(static_cast<double>(DeterministicLog10f(x)) - std::log10(static_cast<double>(x))));
  }
  // ~2 ulp of |log10| <= 44 in float, and well below the 5e-4 that would
  // move a centi-dB.
  EXPECT_LT(worst, 2e-5);
  for (float x : {1.0f, 10.0f, 0.1f, 1.41421356f, 1.41421368f, 1e-45f, 3e38f}) {
    EXPECT_NEAR(DeterministicLog10f(x), std::log10(static_cast<double>(x)), 1e-5) << x;
  }
  EXPECT_EQ(DeterministicLog10f(0.0f), -400.0f);
  EXPECT_EQ(DeterministicLog10f(std::nanf("")), -400.0f);
  EXPECT_EQ(DeterministicLog10f(-1.0f), -400.0f);
}

}  // namespace
}  // namespace vlp::fixed
