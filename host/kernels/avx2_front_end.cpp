// Every function here carries target("avx2") and has internal linkage or is
// the exported one, so no AVX2 code leaks into the rest of the program.
#include "vlp/kernels/avx2_front_end.h"

#include <immintrin.h>

#include "vlp/demod/front_end.h"

#define VLP_AVX2 __attribute__((target("avx2")))

namespace vlp::kernels {
namespace {

constexpr size_t kFramesPerStep = 4;  // 16 int16 samples, channel = lane % 4
// Per step each int32 lane takes two samples (|x| <= 2^15) and two squares
// split as (sq >> 16) <= 2^14 and (sq & 0xffff); each int16 clip counter
// takes at most one. 8192 steps keep all of them in range.
constexpr size_t kStepsPerBlock = 8192;

// The eight int32 lanes (channel = lane % 4) added to four int64 totals.
VLP_AVX2 inline void AddLanes(__m256i v, int64_t out[kChannels]) {
  const __m256i wide = _mm256_add_epi64(_mm256_cvtepi32_epi64(_mm256_castsi256_si128(v)),
                                        _mm256_cvtepi32_epi64(_mm256_extracti128_si256(v, 1)));
  alignas(32) int64_t lanes[4];
  _mm256_store_si256(reinterpret_cast<__m256i*>(lanes), wide);
  for (size_t c = 0; c < kChannels; ++c) out[c] += lanes[c];
}

struct BlockSums {
  int64_t sum[kChannels] = {};
  int64_t sq_hi[kChannels] = {};
  int64_t sq_lo[kChannels] = {};
  int64_t inside = 0;  // samples strictly between the rails
};

VLP_AVX2 void AccumulateBlock(const AdcFrame* frames, size_t steps, int16_t clip_low, int16_t clip_high,
                              BlockSums& out) {
  const __m256i zero = _mm256_setzero_si256();
  const __m256i one_zero = _mm256_set1_epi32(1);  // int16 pairs (1, 0)
  const __m256i low16 = _mm256_set1_epi32(0xffff);
  const __m256i low = _mm256_set1_epi16(clip_low), high = _mm256_set1_epi16(clip_high);
  __m256i sum = zero, sq_hi = zero, sq_lo = zero, inside = zero;
  for (size_t s = 0; s < steps; ++s) {
    const __m256i x = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(frames + s * kFramesPerStep));
    // (x, 0) int16 pairs: madd with (1, 0) is x, with itself x^2, exactly.
    const __m256i a = _mm256_unpacklo_epi16(x, zero), b = _mm256_unpackhi_epi16(x, zero);
    sum = _mm256_add_epi32(sum, _mm256_add_epi32(_mm256_madd_epi16(a, one_zero), _mm256_madd_epi16(b, one_zero)));
    const __m256i qa = _mm256_madd_epi16(a, a), qb = _mm256_madd_epi16(b, b);
    sq_hi = _mm256_add_epi32(sq_hi, _mm256_add_epi32(_mm256_srli_epi32(qa, 16), _mm256_srli_epi32(qb, 16)));
    sq_lo = _mm256_add_epi32(sq_lo, _mm256_add_epi32(_mm256_and_si256(qa, low16), _mm256_and_si256(qb, low16)));
    // clip_low < x < clip_high: -1 per such sample.
    inside = _mm256_sub_epi16(inside, _mm256_and_si256(_mm256_cmpgt_epi16(x, low), _mm256_cmpgt_epi16(high, x)));
  }
  AddLanes(sum, out.sum);
  AddLanes(sq_hi, out.sq_hi);
  AddLanes(sq_lo, out.sq_lo);
  // 16 int16 counters, each <= 8192: pairs to int32, then all of them.
  int64_t counts[kChannels] = {};
  AddLanes(_mm256_madd_epi16(inside, _mm256_set1_epi16(1)), counts);
  out.inside += counts[0] + counts[1] + counts[2] + counts[3];
}

}  // namespace

VLP_AVX2 uint32_t Avx2AccumulateChannelStats(const AdcFrame* frames, size_t n, int16_t clip_low, int16_t clip_high,
                                             demod::ChannelStats stats[kChannels]) {
  uint64_t clipped = 0;
  size_t done = 0;
  while (n - done >= kFramesPerStep) {
    const size_t steps_left = (n - done) / kFramesPerStep;
    const size_t steps = steps_left < kStepsPerBlock ? steps_left : kStepsPerBlock;
    BlockSums b;
    AccumulateBlock(frames + done, steps, clip_low, clip_high, b);
    for (size_t c = 0; c < kChannels; ++c) {
      stats[c].sum += b.sum[c];
      stats[c].sum_sq += static_cast<uint64_t>(b.sq_hi[c]) * 65536u + static_cast<uint64_t>(b.sq_lo[c]);
    }
    clipped += steps * kFramesPerStep * kChannels - static_cast<uint64_t>(b.inside);
    done += steps * kFramesPerStep;
  }
  clipped += demod::AccumulateChannelStats(frames + done, n - done, clip_low, clip_high, stats);
  return static_cast<uint32_t>(clipped);
}

}  // namespace vlp::kernels
