// Every function here carries target("avx2") and has internal linkage or is
// the kernel itself, so no AVX2 code leaks into the rest of the program.
#include "vlp/kernels/avx2_resonator_kernel.h"

#include <immintrin.h>

#define VLP_AVX2 __attribute__((target("avx2")))

namespace vlp::kernels {
namespace {

constexpr size_t kGroupLanes = 8;  // one register: two emitters x four channels
constexpr size_t kMaxGroups = 4;   // the bank's 32 lanes; states stay in registers

VLP_AVX2 inline __m256i Load(const int32_t* p) { return _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p)); }
VLP_AVX2 inline void Store(int32_t* p, __m256i v) { _mm256_storeu_si256(reinterpret_cast<__m256i*>(p), v); }

// int32(((int64)c * s1 + 2^29) >> 30) per lane. Only the result's low 32
// bits are kept, i.e. bits 30..61 of the 64-bit sum, so a logical shift does
// what the arithmetic one does: right by 30 for the even lanes (bits land
// in the low half), left by 2 for the odd lanes (they land in the high half).
VLP_AVX2 inline __m256i Feedback(__m256i c_even, __m256i c_odd, __m256i s1, __m256i round) {
  const __m256i even = _mm256_srli_epi64(_mm256_add_epi64(_mm256_mul_epi32(c_even, s1), round), 30);
  const __m256i odd =
      _mm256_slli_epi64(_mm256_add_epi64(_mm256_mul_epi32(c_odd, _mm256_srli_epi64(s1, 32)), round), 2);
  return _mm256_blend_epi32(even, odd, 0xaa);
}

// kGroups groups of eight lanes from lane 0 of the pointers, all samples.
template <size_t kGroups>
VLP_AVX2 void RunGroups(const int32_t (*input)[kChannels], uint32_t len, const int32_t* coefficient,
                        int32_t* s1_state, int32_t* s2_state) {
  __m256i c_even[kGroups], c_odd[kGroups], s1[kGroups], s2[kGroups];
  for (size_t g = 0; g < kGroups; ++g) {
    c_even[g] = Load(coefficient + g * kGroupLanes);
    c_odd[g] = _mm256_srli_epi64(c_even[g], 32);
    s1[g] = Load(s1_state + g * kGroupLanes);
    s2[g] = Load(s2_state + g * kGroupLanes);
  }
  const __m256i round = _mm256_set1_epi64x(int64_t{1} << 29);
  for (uint32_t t = 0; t < len; ++t) {
    // Lane l reads channel l % 4: the frame's four values, twice.
    const __m256i x = _mm256_broadcastsi128_si256(_mm_loadu_si128(reinterpret_cast<const __m128i*>(input[t])));
    for (size_t g = 0; g < kGroups; ++g) {
      // x - s2 is off the feedback's dependency chain. No overflow: the
      // bank's headroom keeps the state within int32, as in the portable.
      const __m256i s = _mm256_add_epi32(_mm256_sub_epi32(x, s2[g]), Feedback(c_even[g], c_odd[g], s1[g], round));
      s2[g] = s1[g];
      s1[g] = s;
    }
  }
  for (size_t g = 0; g < kGroups; ++g) {
    Store(s1_state + g * kGroupLanes, s1[g]);
    Store(s2_state + g * kGroupLanes, s2[g]);
  }
}

}  // namespace

VLP_AVX2 void Avx2ResonatorKernel::Run(const int32_t (*input)[kChannels], uint32_t len, const int32_t* coefficient,
                                       int32_t* s1_state, int32_t* s2_state, size_t lanes) {
  size_t groups = (lanes + kGroupLanes - 1) / kGroupLanes;
  while (groups > 0) {
    const size_t here = groups < kMaxGroups ? groups : kMaxGroups;
    switch (here) {
      case 1: RunGroups<1>(input, len, coefficient, s1_state, s2_state); break;
      case 2: RunGroups<2>(input, len, coefficient, s1_state, s2_state); break;
      case 3: RunGroups<3>(input, len, coefficient, s1_state, s2_state); break;
      default: RunGroups<4>(input, len, coefficient, s1_state, s2_state); break;
    }
    const size_t done = here * kGroupLanes;
    coefficient += done;
    s1_state += done;
    s2_state += done;
    groups -= here;
  }
}

}  // namespace vlp::kernels
