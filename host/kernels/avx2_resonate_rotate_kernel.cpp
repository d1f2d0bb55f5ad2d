// Every function here carries target("avx2") and has internal linkage or is
// the kernel itself, so no AVX2 code leaks into the rest of the program.
#include "vlp/kernels/avx2_resonate_rotate_kernel.h"

#include <immintrin.h>

#define VLP_AVX2 __attribute__((target("avx2")))

namespace vlp::kernels {
namespace {

constexpr size_t kGroupLanes = 8;  // one register: two emitters x four channels
constexpr size_t kMaxGroups = 4;   // the bank's 32 lanes; states stay in registers

VLP_AVX2 inline __m256i Load(const int32_t* p) { return _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p)); }
VLP_AVX2 inline void Store(int32_t* p, __m256i v) { _mm256_storeu_si256(reinterpret_cast<__m256i*>(p), v); }

// n * s1 + floor((f * s1 + 2^31) / 2^32) per lane, mod 2^32. The high word
// of each 64-bit product sits in the odd lane's position already; the even
// lanes' is shifted down (a logical shift: only the low 32 bits are kept).
VLP_AVX2 inline __m256i Feedback(__m256i integer, __m256i fraction_even, __m256i fraction_odd, __m256i s1,
                                 __m256i round) {
  const __m256i even = _mm256_srli_epi64(_mm256_add_epi64(_mm256_mul_epi32(fraction_even, s1), round), 32);
  const __m256i odd = _mm256_add_epi64(_mm256_mul_epi32(fraction_odd, _mm256_srli_epi64(s1, 32)), round);
  return _mm256_add_epi32(_mm256_mullo_epi32(integer, s1), _mm256_blend_epi32(even, odd, 0xaa));
}

// kGroups groups of eight lanes from lane 0 of the pointers, all samples.
template <size_t kGroups>
VLP_AVX2 void RunGroups(const int32_t (*input)[kChannels], uint32_t len, const int32_t* coefficient,
                        int32_t* s1_state, int32_t* s2_state) {
  __m256i integer[kGroups], fraction_even[kGroups], fraction_odd[kGroups], s1[kGroups], s2[kGroups];
  for (size_t g = 0; g < kGroups; ++g) {
    // The (integer, fraction) pairs of eight lanes, apart.
    const __m256i pick_even = _mm256_setr_epi32(0, 2, 4, 6, 1, 3, 5, 7);
    const __m256i lo = _mm256_permutevar8x32_epi32(Load(coefficient + 2 * g * kGroupLanes), pick_even);
    const __m256i hi = _mm256_permutevar8x32_epi32(Load(coefficient + 2 * g * kGroupLanes + kGroupLanes), pick_even);
    integer[g] = _mm256_permute2x128_si256(lo, hi, 0x20);
    fraction_even[g] = _mm256_permute2x128_si256(lo, hi, 0x31);
    fraction_odd[g] = _mm256_srli_epi64(fraction_even[g], 32);
    s1[g] = Load(s1_state + g * kGroupLanes);
    s2[g] = Load(s2_state + g * kGroupLanes);
  }
  const __m256i round = _mm256_set1_epi64x(int64_t{1} << 31);
  for (uint32_t t = 0; t < len; ++t) {
    // Lane l reads channel l % 4: the frame's four values, twice.
    const __m256i x = _mm256_broadcastsi128_si256(_mm_loadu_si128(reinterpret_cast<const __m128i*>(input[t])));
    for (size_t g = 0; g < kGroups; ++g) {
      // 32-bit wrapping adds, as the portable kernel's result mod 2^32.
      const __m256i s = _mm256_add_epi32(_mm256_sub_epi32(x, s2[g]),
                                         Feedback(integer[g], fraction_even[g], fraction_odd[g], s1[g], round));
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

VLP_AVX2 void Avx2ResonateRotateKernel::Run(const int32_t (*input)[kChannels], uint32_t len, const int32_t* coefficient,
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
    coefficient += 2 * done;
    s1_state += done;
    s2_state += done;
    groups -= here;
  }
}

}  // namespace vlp::kernels
