// Avx2ResonateRotateKernel against the portable kernel, bit for bit: every lane
// count 1..32, lengths 0..256, pointer offsets 0..7, full-scale inputs and
// every coefficient (integer part -2..2, any Q32 fraction); and both against
// closed forms at the headroom's worst case.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "vlp/demod/goertzel_bank.h"
#include "vlp/kernels/avx2_resonate_rotate_kernel.h"
#include "vlp/kernels/kernel_selection.h"

namespace vlp::kernels {
namespace {

constexpr size_t kLanes = 32;     // the bank's arrays
constexpr size_t kGuard = 8;      // untouched entries past the padded lanes
constexpr size_t kOffsets = 8;    // int32 offsets: every position in a 32-byte line
constexpr int32_t kFullScale = 1 << demod::kGoertzelInputBits;

#define SKIP_WITHOUT_AVX2() \
  if (!CpuHasAvx2()) GTEST_SKIP() << "CPU has no AVX2"

struct Case {
  std::vector<int32_t> input;        // frames x 4 channels, plus the offset
  std::vector<int32_t> coefficient;  // (integer, fraction) per lane: 2 (kLanes + guard + offset)
  std::vector<int32_t> s1, s2;
};

// |input| <= input_peak, |initial state| <= state_peak; coefficients over
// the whole range the bank makes, with the extremes mixed in.
Case RandomCase(std::mt19937& rng, uint32_t frames, int32_t input_peak, int32_t state_peak) {
  std::uniform_int_distribution<int32_t> in(-input_peak, input_peak), st(-state_peak, state_peak),
      integer(-2, 2), fraction(INT32_MIN, INT32_MAX);
  Case c;
  c.input.resize((frames + 2) * kChannels);
  for (auto& v : c.input) v = in(rng);
  // Full-scale samples at the start, where the state is growing.
  for (size_t i = 0; i < 2 * kChannels && i < c.input.size(); ++i) c.input[i] = (i % 2 ? -input_peak : input_peak);
  const size_t n = kLanes + kGuard + kOffsets;
  c.coefficient.resize(2 * n);
  c.s1.resize(n);
  c.s2.resize(n);
  const int32_t extremes[] = {0, INT32_MIN, INT32_MAX, 1, -1, 1 << 30};
  for (size_t l = 0; l < n; ++l) {
    c.coefficient[2 * l] = integer(rng);
    c.coefficient[2 * l + 1] = rng() % 3 == 0 ? extremes[rng() % 6] : fraction(rng);
    c.s1[l] = st(rng);
    c.s2[l] = st(rng);
  }
  return c;
}

void ExpectSameAsPortable(const Case& base, uint32_t len, size_t lanes, size_t offset) {
  Case want = base, got = base;
  const auto* input = reinterpret_cast<const int32_t(*)[kChannels]>(base.input.data() + offset % kChannels);
  demod::PortableResonateRotateKernel::Run(input, len, base.coefficient.data() + 2 * offset, want.s1.data() + offset,
                                      want.s2.data() + offset, lanes);
  Avx2ResonateRotateKernel::Run(input, len, base.coefficient.data() + 2 * offset, got.s1.data() + offset,
                           got.s2.data() + offset, lanes);
  // The lanes asked for agree; the AVX2 kernel may write its padding lanes
  // (up to the next multiple of 8), nothing beyond.
  const size_t padded = offset + (lanes + 7) / 8 * 8;
  for (size_t l = 0; l < want.s1.size(); ++l) {
    if (l >= offset + lanes && l < padded) continue;
    ASSERT_EQ(got.s1[l], want.s1[l]) << "entry " << l << " len " << len << " lanes " << lanes << " offset " << offset;
    ASSERT_EQ(got.s2[l], want.s2[l]) << "entry " << l << " len " << len << " lanes " << lanes << " offset " << offset;
  }
}

// The bank's regime: a run of <= 128 samples from rest, inputs at full
// scale (|x| <= 2^20).
TEST(Avx2ResonateRotateKernel, BankChunksFullScaleEveryLaneCount) {
  SKIP_WITHOUT_AVX2();
  std::mt19937 rng(11);
  for (size_t offset = 0; offset < kOffsets; ++offset) {
    for (uint32_t len = 0; len <= demod::kGoertzelChunkFrames; ++len) {
      const Case c = RandomCase(rng, len, kFullScale, 0);
      for (size_t lanes = 1; lanes <= kLanes; ++lanes) ExpectSameAsPortable(c, len, lanes, offset);
    }
  }
}

// Longer runs from a non-zero state, beyond the headroom: both kernels
// compute mod 2^32, so they agree even where the state wraps.
TEST(Avx2ResonateRotateKernel, LongRunsFromNonZeroStateWrapAlike) {
  SKIP_WITHOUT_AVX2();
  std::mt19937 rng(12);
  for (uint32_t len = 0; len <= 256; ++len) {
    const Case c = RandomCase(rng, len, kFullScale, INT32_MAX);
    for (size_t lanes : {size_t{4}, size_t{8}, size_t{12}, size_t{20}, size_t{32}})
      ExpectSameAsPortable(c, len, lanes, len % kOffsets);
  }
}

// A closed form: with 2 cos(w) = 0 exactly, s[t] = x[t] - s[t-2].
TEST(Avx2ResonateRotateKernel, ZeroCoefficientClosedForm) {
  SKIP_WITHOUT_AVX2();
  int32_t input[3][kChannels] = {{1, 2, 3, 4}, {10, 20, 30, 40}, {100, 200, 300, 400}};
  int32_t coefficient[16] = {}, s1[8] = {}, s2[8] = {};
  Avx2ResonateRotateKernel::Run(input, 3, coefficient, s1, s2, 8);
  for (size_t l = 0; l < 8; ++l) {
    EXPECT_EQ(s2[l], input[1][l % 4]) << l;
    EXPECT_EQ(s1[l], input[2][l % 4] - input[0][l % 4]) << l;
  }
}

// The headroom's worst case (goertzel_bank.h): a = 2 (w = 0) with a constant
// full-scale input, and a = -2 (w = pi) with an alternating one, over a
// whole run from rest: s[t] = -+2^20 (t+1)(t+2)/2 exactly, 2^20 * 2016 at
// the run's end, 1.6 % below 2^31. A wrap would show as a sign flip.
template <class Kernel>
void ExpectWorstCaseClosedForm() {
  constexpr uint32_t kLen = 63;  // the bank's run at w = 0 and pi (HeadroomRunLength)
  int32_t input[kLen][kChannels];
  for (uint32_t t = 0; t < kLen; ++t) {
    for (size_t c = 0; c < kChannels; ++c) {
      // channels 0, 1: a = 2, x = -2^20; channels 2, 3: a = -2, x = (-1)^t 2^20.
      input[t][c] = c < 2 ? -kFullScale : (t % 2 ? -kFullScale : kFullScale);
    }
  }
  const demod::ResonatorCoefficient at_dc = demod::MakeResonatorCoefficient(0);
  const demod::ResonatorCoefficient at_nyquist = demod::MakeResonatorCoefficient(uint32_t{1} << 31);
  ASSERT_EQ(at_dc.integer, 2);
  ASSERT_EQ(at_dc.fraction_q32, 0);
  ASSERT_EQ(at_nyquist.integer, -2);
  ASSERT_EQ(at_nyquist.fraction_q32, 0);
  ASSERT_EQ(demod::HeadroomRunLength(at_dc, demod::kGoertzelChunkFrames), kLen);
  ASSERT_EQ(demod::HeadroomRunLength(at_nyquist, demod::kGoertzelChunkFrames), kLen);
  int32_t coefficient[16] = {}, s1[8] = {}, s2[8] = {};
  for (size_t l = 0; l < 8; ++l) {
    const demod::ResonatorCoefficient a = l % kChannels < 2 ? at_dc : at_nyquist;
    coefficient[2 * l] = a.integer;
    coefficient[2 * l + 1] = a.fraction_q32;
  }
  Kernel::Run(input, kLen, coefficient, s1, s2, 8);
  const int64_t last = int64_t{kFullScale} * kLen * (kLen + 1) / 2;  // s[L-1]
  const int64_t before = int64_t{kFullScale} * (kLen - 1) * kLen / 2;  // s[L-2]
  ASSERT_LT(last, int64_t{1} << 31);
  ASSERT_GT(last, int64_t{1} << 30);
  for (size_t l = 0; l < 8; ++l) {
    if (l % kChannels < 2) {
      EXPECT_EQ(s1[l], -last) << l;
      EXPECT_EQ(s2[l], -before) << l;
    } else {  // x[u] = (-1)^u 2^20, U_m(-1) = (-1)^m (m+1): s[t] = (-1)^t 2^20 (t+1)(t+2)/2
      EXPECT_EQ(s1[l], kLen % 2 ? last : -last) << l;
      EXPECT_EQ(s2[l], kLen % 2 ? -before : before) << l;
    }
  }
}

TEST(PortableResonateRotateKernel, WorstCaseHeadroomClosedForm) {
  ExpectWorstCaseClosedForm<demod::PortableResonateRotateKernel>();
}

TEST(Avx2ResonateRotateKernel, WorstCaseHeadroomClosedForm) {
  SKIP_WITHOUT_AVX2();
  ExpectWorstCaseClosedForm<Avx2ResonateRotateKernel>();
}

// The lowest frequency (in 2^16 word steps) where a 128-sample run fits the
// headroom, where it is tightest: the input x[u] = 2^20 sign(U_{L-1-u})
// drives the state to within 1 % of 2^31. Both kernels against the same
// recursion in int64 (no wrap possible): equal only if neither wrapped.
template <class Kernel>
void ExpectMatchedWorstCaseAtTheLongestRun() {
  constexpr uint32_t kLen = demod::kGoertzelChunkFrames;
  uint32_t word = 0;
  while (demod::HeadroomRunLength(demod::MakeResonatorCoefficient(word), kLen) < kLen) word += 1u << 16;
  const demod::ResonatorCoefficient a = demod::MakeResonatorCoefficient(word);
  std::vector<double> u(kLen);  // U_m(a/2)
  const double ad = a.integer + a.fraction_q32 / 4294967296.0;
  for (uint32_t m = 0; m < kLen; ++m) u[m] = m == 0 ? 1 : (m == 1 ? ad : ad * u[m - 1] - u[m - 2]);
  std::vector<int32_t> input(kLen * kChannels);
  for (uint32_t t = 0; t < kLen; ++t)
    for (size_t c = 0; c < kChannels; ++c) input[t * kChannels + c] = (u[kLen - 1 - t] < 0 ? -1 : 1) * kFullScale;
  int64_t s1 = 0, s2 = 0, peak = 0;  // the recursion in int64, channel 0
  for (uint32_t t = 0; t < kLen; ++t) {
    const int64_t s = input[t * kChannels] - s2 + int64_t{a.integer} * s1 +
                      ((int64_t{a.fraction_q32} * s1 + (int64_t{1} << 31)) >> 32);
    s2 = s1;
    s1 = s;
    peak = std::max(peak, s < 0 ? -s : s);
  }
  EXPECT_GT(peak, int64_t{2030} << 20);  // within 1 % of 2^31
  EXPECT_LT(peak, int64_t{1} << 31);
  int32_t coefficient[16], k1[8] = {}, k2[8] = {};
  for (size_t l = 0; l < 8; ++l) {
    coefficient[2 * l] = a.integer;
    coefficient[2 * l + 1] = a.fraction_q32;
  }
  Kernel::Run(reinterpret_cast<const int32_t(*)[kChannels]>(input.data()), kLen, coefficient, k1, k2, 8);
  for (size_t l = 0; l < 8; ++l) {
    EXPECT_EQ(k1[l], s1) << "word " << word << " lane " << l;
    EXPECT_EQ(k2[l], s2) << "word " << word << " lane " << l;
  }
}

TEST(PortableResonateRotateKernel, MatchedWorstCaseAtTheLongestRun) {
  ExpectMatchedWorstCaseAtTheLongestRun<demod::PortableResonateRotateKernel>();
}

TEST(Avx2ResonateRotateKernel, MatchedWorstCaseAtTheLongestRun) {
  SKIP_WITHOUT_AVX2();
  ExpectMatchedWorstCaseAtTheLongestRun<Avx2ResonateRotateKernel>();
}

// RunRows (the bank's untapered chunks: the statistics split's int16
// rows, x 2^F) against Run on the rows widened by hand: the portable and
// AVX2 kernels, F = 5 and 9 (16-bit and 12-bit rails), every lane count.
TEST(ResonateRotateKernel, RunRowsIsRunOnTheWidenedRows) {
  std::mt19937 rng(14);
  constexpr size_t kStride = 100;
  for (int shift : {5, 9}) {
    const int32_t peak = shift == 5 ? 32767 : 2047;
    std::uniform_int_distribution<int32_t> sample(-peak - 1, peak);
    for (uint32_t len : {0u, 1u, 2u, 17u, 63u, 95u, 96u}) {
      const Case c = RandomCase(rng, len, 0, 0);
      std::vector<int16_t> rows(kChannels * kStride);
      for (auto& v : rows) v = static_cast<int16_t>(sample(rng));
      std::vector<int32_t> widened(std::max<size_t>(len, 1) * kChannels);
      for (uint32_t t = 0; t < len; ++t)
        for (size_t ch = 0; ch < kChannels; ++ch) widened[t * kChannels + ch] = rows[ch * kStride + t] * (1 << shift);
      const auto* input = reinterpret_cast<const int32_t(*)[kChannels]>(widened.data());
      for (size_t lanes = 1; lanes <= kLanes; ++lanes) {
        Case want = c, portable = c, avx2 = c;
        demod::PortableResonateRotateKernel::Run(input, len, c.coefficient.data(), want.s1.data(), want.s2.data(), lanes);
        demod::PortableResonateRotateKernel::RunRows(rows.data(), kStride, shift, len, c.coefficient.data(),
                                                portable.s1.data(), portable.s2.data(), lanes);
        for (size_t l = 0; l < lanes; ++l) {
          ASSERT_EQ(portable.s1[l], want.s1[l]) << shift << " " << len << " " << lanes << " " << l;
          ASSERT_EQ(portable.s2[l], want.s2[l]) << shift << " " << len << " " << lanes << " " << l;
        }
        if (!CpuHasAvx2()) continue;
        Avx2ResonateRotateKernel::RunRows(rows.data(), kStride, shift, len, c.coefficient.data(), avx2.s1.data(),
                                     avx2.s2.data(), lanes);
        for (size_t l = 0; l < lanes; ++l) {
          ASSERT_EQ(avx2.s1[l], want.s1[l]) << shift << " " << len << " " << lanes << " " << l;
          ASSERT_EQ(avx2.s2[l], want.s2[l]) << shift << " " << len << " " << lanes << " " << l;
        }
      }
    }
  }
}

// The coefficient is 2 cos(w) to 2^-33, never beyond +-2.
TEST(ResonatorCoefficient, WithinHalfAQ32StepOfTwoCos) {
  std::mt19937 rng(13);
  for (int i = 0; i < 20000; ++i) {
    const uint32_t word = i < 8 ? (uint32_t{1} << 29) * i + (i % 2) : static_cast<uint32_t>(rng());
    const demod::ResonatorCoefficient a = demod::MakeResonatorCoefficient(word);
    const long double value = a.integer + a.fraction_q32 / 4294967296.0L;
    const long double expected = 2 * std::cos(2 * M_PIl * word / 4294967296.0L);
    ASSERT_LE(std::fabs(value - expected), 0.5L / 4294967296.0L + 1e-15L) << word;
    ASSERT_LE(std::fabs(value), 2.0L) << word;
    ASSERT_GE(a.integer, -2);
    ASSERT_LE(a.integer, 2);
  }
}

}  // namespace
}  // namespace vlp::kernels
