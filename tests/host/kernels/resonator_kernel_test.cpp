// Avx2ResonatorKernel against the portable kernel, bit for bit: every lane
// count 1..32, lengths 0..256, pointer offsets 0..7, full-scale inputs and
// coefficients (within the bank's int32 headroom, so neither kernel wraps).
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

#include "vlp/demod/goertzel_bank.h"
#include "vlp/kernels/avx2_resonator_kernel.h"
#include "vlp/kernels/kernel_selection.h"

namespace vlp::kernels {
namespace {

constexpr size_t kLanes = 32;     // the bank's arrays
constexpr size_t kGuard = 8;      // untouched entries past the padded lanes
constexpr size_t kOffsets = 8;    // int32 offsets: every position in a 32-byte line
constexpr int32_t kMaxTwoCos = 2147483646;  // 2 cos(w) in Q30, as rounded by the bank

#define SKIP_WITHOUT_AVX2() \
  if (!CpuHasAvx2()) GTEST_SKIP() << "CPU has no AVX2"

struct Case {
  std::vector<int32_t> input;        // frames x 4 channels, plus the offset
  std::vector<int32_t> coefficient;  // kLanes + guard, plus the offset
  std::vector<int32_t> s1, s2;
};

// |input| <= input_peak, |initial state| <= state_peak, coefficients over
// the whole Q30 range of 2 cos(w) with the extremes (and -2^31) mixed in.
Case RandomCase(std::mt19937& rng, uint32_t frames, int32_t input_peak, int32_t state_peak) {
  std::uniform_int_distribution<int32_t> in(-input_peak, input_peak), st(-state_peak, state_peak),
      co(-kMaxTwoCos, kMaxTwoCos);
  Case c;
  c.input.resize((frames + 2) * kChannels);
  for (auto& v : c.input) v = in(rng);
  // Full-scale samples at the start, where the state is growing.
  for (size_t i = 0; i < 2 * kChannels && i < c.input.size(); ++i) c.input[i] = (i % 2 ? -input_peak : input_peak);
  const size_t n = kLanes + kGuard + kOffsets;
  c.coefficient.resize(n);
  c.s1.resize(n);
  c.s2.resize(n);
  const int32_t extremes[] = {kMaxTwoCos, -kMaxTwoCos, INT32_MIN, 0, 1 << 30, -(1 << 30)};
  for (size_t l = 0; l < n; ++l) {
    c.coefficient[l] = rng() % 3 == 0 ? extremes[rng() % 6] : co(rng);
    c.s1[l] = st(rng);
    c.s2[l] = st(rng);
  }
  return c;
}

void ExpectSameAsPortable(const Case& base, uint32_t len, size_t lanes, size_t offset) {
  Case want = base, got = base;
  const auto* input = reinterpret_cast<const int32_t(*)[kChannels]>(base.input.data() + offset % kChannels);
  demod::PortableResonatorKernel::Run(input, len, base.coefficient.data() + offset, want.s1.data() + offset,
                                      want.s2.data() + offset, lanes);
  Avx2ResonatorKernel::Run(input, len, base.coefficient.data() + offset, got.s1.data() + offset,
                           got.s2.data() + offset, lanes);
  for (size_t l = 0; l < want.s1.size(); ++l) {
    ASSERT_EQ(got.s1[l], want.s1[l]) << "entry " << l << " len " << len << " lanes " << lanes << " offset " << offset;
    ASSERT_EQ(got.s2[l], want.s2[l]) << "entry " << l << " len " << len << " lanes " << lanes << " offset " << offset;
  }
}

// The bank's regime: a chunk of <= 32 samples from rest, inputs at full
// scale in Q5 (16-bit samples << 5): |s| <= 2^20 * 528 < 2^30.
TEST(Avx2ResonatorKernel, BankChunksFullScaleEveryLaneCount) {
  SKIP_WITHOUT_AVX2();
  std::mt19937 rng(11);
  for (size_t offset = 0; offset < kOffsets; ++offset) {
    for (uint32_t len = 0; len <= 32; ++len) {
      const Case c = RandomCase(rng, len, 1 << 20, 0);
      for (size_t lanes = 1; lanes <= kLanes; ++lanes) ExpectSameAsPortable(c, len, lanes, offset);
    }
  }
}

// Longer runs from a non-zero state with smaller inputs: |s| stays below
// 2^12 * 257 * 258 / 2 + 2^20 * 2 * 257 < 2^31 whatever the coefficient.
TEST(Avx2ResonatorKernel, LongRunsFromNonZeroState) {
  SKIP_WITHOUT_AVX2();
  std::mt19937 rng(12);
  for (uint32_t len = 0; len <= 256; ++len) {
    const Case c = RandomCase(rng, len, 1 << 12, 1 << 20);
    for (size_t lanes : {size_t{4}, size_t{8}, size_t{12}, size_t{20}, size_t{32}})
      ExpectSameAsPortable(c, len, lanes, len % kOffsets);
  }
}

// A closed form: with 2 cos(w) = 0 exactly, s[t] = x[t] - s[t-2].
TEST(Avx2ResonatorKernel, ZeroCoefficientClosedForm) {
  SKIP_WITHOUT_AVX2();
  int32_t input[3][kChannels] = {{1, 2, 3, 4}, {10, 20, 30, 40}, {100, 200, 300, 400}};
  int32_t coefficient[8] = {}, s1[8] = {}, s2[8] = {};
  Avx2ResonatorKernel::Run(input, 3, coefficient, s1, s2, 8);
  for (size_t l = 0; l < 8; ++l) {
    EXPECT_EQ(s2[l], input[1][l % 4]) << l;
    EXPECT_EQ(s1[l], input[2][l % 4] - input[0][l % 4]) << l;
  }
}

}  // namespace
}  // namespace vlp::kernels
