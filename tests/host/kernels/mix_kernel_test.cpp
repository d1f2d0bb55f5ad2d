// Avx2MixKernel against the portable kernel, bit for bit: random and
// full-scale inputs, every length 0..256 at every start alignment 0..15.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

#include "vlp/demod/mix_kernel.h"
#include "vlp/kernels/avx2_mix_kernel.h"
#include "vlp/kernels/kernel_selection.h"

namespace vlp::kernels {
namespace {

constexpr size_t kMaxLength = 256;
constexpr size_t kAlignments = 16;  // int16 offsets: every position within a 32-byte line

#define SKIP_WITHOUT_AVX2() \
  if (!CpuHasAvx2()) GTEST_SKIP() << "CPU has no AVX2"

struct Buffers {
  // Room for any offset 0..15 plus the longest run.
  std::vector<int16_t> x = std::vector<int16_t>(kMaxLength + kAlignments);
  std::vector<int16_t> cos = std::vector<int16_t>(kMaxLength + kAlignments);
  std::vector<int16_t> sin = std::vector<int16_t>(kMaxLength + kAlignments);
};

// Samples over int16's whole range, references over the Q15 tables' range
// (peak 32767: the contract's |x r| < 2^30).
Buffers RandomBuffers(uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> sample(-32768, 32767), reference(-32767, 32767);
  Buffers b;
  for (size_t i = 0; i < b.x.size(); ++i) {
    b.x[i] = static_cast<int16_t>(sample(rng));
    b.cos[i] = static_cast<int16_t>(reference(rng));
    b.sin[i] = static_cast<int16_t>(reference(rng));
  }
  return b;
}

// Every length at every alignment of each pointer (the three offsets move
// independently: x at a, cos at a + 5, sin at a + 11, mod 16).
void ExpectSameAsPortable(const Buffers& b) {
  for (size_t a = 0; a < kAlignments; ++a) {
    const int16_t* x = b.x.data() + a;
    const int16_t* c = b.cos.data() + (a + 5) % kAlignments;
    const int16_t* s = b.sin.data() + (a + 11) % kAlignments;
    for (size_t n = 0; n <= kMaxLength; ++n) {
      const demod::DotPair want = demod::PortableMixKernel::Mix(x, c, s, n);
      const demod::DotPair got = Avx2MixKernel::Mix(x, c, s, n);
      ASSERT_EQ(got.with_cos, want.with_cos) << "n " << n << " alignment " << a;
      ASSERT_EQ(got.with_sin, want.with_sin) << "n " << n << " alignment " << a;
      // The same alignment for all three, as the bank calls it.
      const demod::DotPair want_same = demod::PortableMixKernel::Mix(x, b.cos.data() + a, b.sin.data() + a, n);
      const demod::DotPair got_same = Avx2MixKernel::Mix(x, b.cos.data() + a, b.sin.data() + a, n);
      ASSERT_EQ(got_same.with_cos, want_same.with_cos) << "n " << n << " alignment " << a;
      ASSERT_EQ(got_same.with_sin, want_same.with_sin) << "n " << n << " alignment " << a;
    }
  }
}

TEST(Avx2MixKernel, RandomInputsEveryLengthAndAlignment) {
  SKIP_WITHOUT_AVX2();
  for (uint32_t seed = 1; seed <= 3; ++seed) ExpectSameAsPortable(RandomBuffers(seed));
}

// Full scale with one sign: every madd pair sum is near +-2^31, so int32
// accumulation of two of them would wrap.
TEST(Avx2MixKernel, FullScaleExtremes) {
  SKIP_WITHOUT_AVX2();
  for (int16_t x : {int16_t{-32768}, int16_t{32767}}) {
    for (int16_t r : {int16_t{-32767}, int16_t{32767}}) {
      Buffers b;
      std::fill(b.x.begin(), b.x.end(), x);
      std::fill(b.cos.begin(), b.cos.end(), r);
      std::fill(b.sin.begin(), b.sin.end(), static_cast<int16_t>(-r));
      ExpectSameAsPortable(b);
      const demod::DotPair got = Avx2MixKernel::Mix(b.x.data(), b.cos.data(), b.sin.data(), kMaxLength);
      EXPECT_EQ(got.with_cos, int64_t{x} * r * int64_t{kMaxLength});  // closed form
      EXPECT_EQ(got.with_sin, -int64_t{x} * r * int64_t{kMaxLength});
    }
  }
}

// Random picks among the extremes (and zero): pair sums of either sign.
TEST(Avx2MixKernel, MixedExtremes) {
  SKIP_WITHOUT_AVX2();
  std::mt19937 rng(7);
  const int16_t xs[] = {-32768, -32767, 0, 32767};
  const int16_t rs[] = {-32767, 0, 1, 32767};
  Buffers b;
  for (size_t i = 0; i < b.x.size(); ++i) {
    b.x[i] = xs[rng() % 4];
    b.cos[i] = rs[rng() % 4];
    b.sin[i] = rs[rng() % 4];
  }
  ExpectSameAsPortable(b);
}

// Beyond one chunk: more samples than the kernel's internal block (2^16),
// full scale, so the block split and the int64 recombination are exercised.
TEST(Avx2MixKernel, LongRunsBeyondOneBlock) {
  SKIP_WITHOUT_AVX2();
  for (size_t n : {size_t{65535}, size_t{65536}, size_t{65537}, size_t{200003}}) {
    std::vector<int16_t> x(n, -32768), c(n, -32767), s(n, 32767);
    for (size_t i = 0; i < n; i += 3) s[i] = -32767;
    const demod::DotPair want = demod::PortableMixKernel::Mix(x.data(), c.data(), s.data(), n);
    const demod::DotPair got = Avx2MixKernel::Mix(x.data(), c.data(), s.data(), n);
    EXPECT_EQ(got.with_cos, want.with_cos) << n;
    EXPECT_EQ(got.with_sin, want.with_sin) << n;
    EXPECT_EQ(got.with_cos, int64_t{32768} * 32767 * static_cast<int64_t>(n)) << n;
  }
}

}  // namespace
}  // namespace vlp::kernels
