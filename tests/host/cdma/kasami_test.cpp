#include "vlp/cdma/kasami.h"

#include <gtest/gtest.h>

#include <cstdlib>

#include "vlp/cdma/bpsk.h"
#include "vlp/common/error.h"

namespace vlp::cdma {
namespace {

class MSequenceTest : public ::testing::TestWithParam<int> {};

TEST_P(MSequenceTest, IsBalancedWithTwoValuedAutocorrelation) {
  const int n = GetParam();
  const Chips u = MSequence(n);
  const long length = (1L << n) - 1;
  ASSERT_EQ(static_cast<long>(u.size()), length);
  long sum = 0;
  for (auto c : u) sum += c;
  EXPECT_EQ(sum, -1);  // 2^(n-1) ones (-1 chips) and 2^(n-1)-1 zeros
  EXPECT_EQ(PeriodicCorrelation(u, u, 0), length);
  for (long s = 1; s < length; s += (n >= 10 ? 37 : 1)) EXPECT_EQ(PeriodicCorrelation(u, u, s), -1) << s;
}

INSTANTIATE_TEST_SUITE_P(Bits, MSequenceTest, ::testing::Values(4, 6, 8, 10, 12));

class KasamiTest : public ::testing::TestWithParam<int> {};

// Small-set bound: every off-peak auto- and every cross-correlation takes one
// of {-1, -(2^(n/2)+1), 2^(n/2)-1}; the set holds 2^(n/2) codes (Table 1).
TEST_P(KasamiTest, CorrelationsTakeTheThreeSmallSetValues) {
  const int n = GetParam();
  const auto set = KasamiSmallSet(n);
  const long t = 1L << (n / 2);
  ASSERT_EQ(static_cast<long>(set.size()), t);
  const long length = (1L << n) - 1;
  const size_t stride = n >= 10 ? 7 : 1;  // keep n = 10 fast: a subset of pairs
  for (size_t i = 0; i < set.size(); i += stride) {
    ASSERT_EQ(static_cast<long>(set[i].size()), length);
    for (size_t j = i; j < set.size(); j += stride) {
      for (long s = 0; s < length; s += (n >= 10 ? 11 : 1)) {
        if (i == j && s == 0) continue;
        const long r = PeriodicCorrelation(set[i], set[j], s);
        EXPECT_TRUE(r == -1 || r == -(t + 1) || r == t - 1) << i << "," << j << " shift " << s << ": " << r;
        EXPECT_LE(std::labs(r), t + 1);
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Bits, KasamiTest, ::testing::Values(4, 6, 8, 10));

TEST(KasamiTest, RejectsOddOrOutOfRangeBits) {
  EXPECT_THROW(KasamiSmallSet(5), vlp::Error);
  EXPECT_THROW(KasamiSmallSet(2), vlp::Error);
  EXPECT_THROW(KasamiSmallSet(14), vlp::Error);
}

TEST(BpskTest, ChipRateEqualsCarrierAndPhaseIsZeroAtChipEdges) {
  const auto code = KasamiSmallSet(4)[1];
  const double f = 50e3, fs = 1e6;
  const auto w = BpskWaveform(code, f, fs, 15 * 20);
  for (size_t chip = 0; chip < 15; ++chip) {
    EXPECT_NEAR(w[chip * 20], 0.0, 1e-12);                          // zero crossing at each edge
    EXPECT_NEAR(w[chip * 20 + 5], code[chip] * 1.0, 1e-12);         // quarter period: peak = chip
    EXPECT_NEAR(w[chip * 20 + 15], -code[chip] * 1.0, 1e-12);
  }
  // Periodic with L/f; a delay of one chip shifts by 20 samples.
  const auto d = BpskWaveform(code, f, fs, 100, 1.0 / f);
  for (size_t i = 0; i < 80; ++i) EXPECT_NEAR(d[i + 20], w[i], 1e-9);
}

}  // namespace
}  // namespace vlp::cdma
