// Every function here carries target("avx2") and has internal linkage or is
// the kernel itself, so no AVX2 code can leak into the rest of the program
// through a shared inline function.
#include "vlp/kernels/avx2_mix_kernel.h"

#include <immintrin.h>

#define VLP_AVX2 __attribute__((target("avx2")))

namespace vlp::kernels {
namespace {

// _mm256_madd_epi16 gives eight exact pair sums, each |.| < 2^31 since
// |x r| < 2^30; two of them may not fit int32. So each pair sum is split as
// v = (v >> 16) * 2^16 + (v & 0xffff), both parts summed in int32 lanes,
// and the parts recombined in int64 at the end of a block. A block of 2^16
// samples is 4097 steps at most (with the tail): |hi| < 2^27, lo < 2^28.
constexpr size_t kBlockSamples = size_t{1} << 16;
constexpr size_t kStep = 16;

// Loaded at offset r (1..15): the last r int16 lanes all ones, the rest zero.
alignas(32) constexpr int16_t kTailMask[2 * kStep] = {0,  0,  0,  0,  0,  0,  0,  0,  0,  0,  0,
                                                       0,  0,  0,  0,  0,  -1, -1, -1, -1, -1, -1,
                                                       -1, -1, -1, -1, -1, -1, -1, -1, -1, -1};

struct SplitSum {
  __m256i hi;
  __m256i lo;
};

VLP_AVX2 inline __m256i Load(const int16_t* p) { return _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p)); }

VLP_AVX2 inline void AddPairs(__m256i pairs, SplitSum& sum) {
  sum.hi = _mm256_add_epi32(sum.hi, _mm256_srai_epi32(pairs, 16));
  sum.lo = _mm256_add_epi32(sum.lo, _mm256_and_si256(pairs, _mm256_set1_epi32(0xffff)));
}

VLP_AVX2 inline __m256i WidenSum(__m256i v) {
  return _mm256_add_epi64(_mm256_cvtepi32_epi64(_mm256_castsi256_si128(v)),
                          _mm256_cvtepi32_epi64(_mm256_extracti128_si256(v, 1)));
}

VLP_AVX2 inline int64_t Total(const SplitSum& sum) {
  const __m256i t = _mm256_add_epi64(_mm256_slli_epi64(WidenSum(sum.hi), 16), WidenSum(sum.lo));
  const __m128i h = _mm_add_epi64(_mm256_castsi256_si128(t), _mm256_extracti128_si256(t, 1));
  return _mm_cvtsi128_si64(h) + _mm_extract_epi64(h, 1);
}

VLP_AVX2 inline void Accumulate(__m256i x, const int16_t* ref_cos, const int16_t* ref_sin, SplitSum& c,
                                SplitSum& s) {
  AddPairs(_mm256_madd_epi16(x, Load(ref_cos)), c);
  AddPairs(_mm256_madd_epi16(x, Load(ref_sin)), s);
}

// n <= kBlockSamples.
VLP_AVX2 void MixBlock(const int16_t* x, const int16_t* ref_cos, const int16_t* ref_sin, size_t n,
                       demod::DotPair& out) {
  if (n < kStep) {
    const demod::DotPair d = demod::MixChunk(x, ref_cos, ref_sin, n);
    out.with_cos += d.with_cos;
    out.with_sin += d.with_sin;
    return;
  }
  SplitSum c{_mm256_setzero_si256(), _mm256_setzero_si256()};
  SplitSum s = c;
  size_t t = 0;
  for (; t + kStep <= n; t += kStep) Accumulate(Load(x + t), ref_cos + t, ref_sin + t, c, s);
  if (t < n) {
    // The tail as the block's last 16 samples (in bounds since n >= 16),
    // the ones already summed masked to zero in x.
    const size_t start = n - kStep;
    const __m256i x_tail = _mm256_and_si256(Load(x + start), Load(kTailMask + (n - t)));
    Accumulate(x_tail, ref_cos + start, ref_sin + start, c, s);
  }
  out.with_cos += Total(c);
  out.with_sin += Total(s);
}

}  // namespace

VLP_AVX2 demod::DotPair Avx2MixKernel::Mix(const int16_t* x, const int16_t* ref_cos, const int16_t* ref_sin,
                                           size_t n) {
  demod::DotPair out;
  for (size_t t = 0; t < n; t += kBlockSamples) {
    const size_t len = n - t < kBlockSamples ? n - t : kBlockSamples;
    MixBlock(x + t, ref_cos + t, ref_sin + t, len, out);
  }
  return out;
}

}  // namespace vlp::kernels
