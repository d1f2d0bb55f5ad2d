// The hot loop of the IQ bank: dot products of one chunk of a channel with
// an emitter's reference cosine and sine. Integer sums are exact in any
// order, so an optimised version (SIMD on the host, SMLALD on the MCU) must
// and can give the same bits as this one.
//
// Formats: x is the ADC sample (int16, |x| <= 2^15), r the reference in Q15
// with peak 32767, so |x r| < 2^30 and a chunk of up to 2^16 samples sums to
// below 2^46 in int64.
#pragma once

#include <stddef.h>
#include <stdint.h>

namespace vlp::demod {

struct DotPair {
  int64_t with_cos = 0;
  int64_t with_sin = 0;
};

// One emitter's reference over a chunk, cos(w u) and sin(w u),
// Q15, u in [0, kFrames). The layout is the kernel's choice:
// SplitReferenceTable keeps two arrays (a SIMD load takes 16 of one);
// PairedReferenceTable keeps {cos u, cos u+1, sin u, sin u+1} per even u, so
// that one load gives a dual 16-bit MAC both pairs it needs.
template <uint32_t kFrames>
struct SplitReferenceTable {
  int16_t cos[kFrames];
  int16_t sin[kFrames];

  void Set(uint32_t u, int16_t c, int16_t s) {
    cos[u] = c;
    sin[u] = s;
  }
  int16_t Cos(uint32_t u) const { return cos[u]; }
  int16_t Sin(uint32_t u) const { return sin[u]; }
};

template <uint32_t kFrames>
struct PairedReferenceTable {
  static_assert(kFrames % 2 == 0, "pairs");
  static constexpr uint32_t CosIndex(uint32_t u) { return 2 * (u & ~1u) + (u & 1u); }
  alignas(4) int16_t v[2 * kFrames];

  void Set(uint32_t u, int16_t c, int16_t s) {
    v[CosIndex(u)] = c;
    v[CosIndex(u) + 2] = s;
  }
  int16_t Cos(uint32_t u) const { return v[CosIndex(u)]; }
  int16_t Sin(uint32_t u) const { return v[CosIndex(u) + 2]; }
};

// x[0..n) against the reference from position on, through any table layout.
template <class Table>
DotPair MixWithTable(const int16_t* x, const Table& ref, uint32_t position, size_t n) {
  int64_t c = 0, s = 0;
  for (size_t t = 0; t < n; ++t) {
    c += static_cast<int32_t>(x[t]) * ref.Cos(position + static_cast<uint32_t>(t));
    s += static_cast<int32_t>(x[t]) * ref.Sin(position + static_cast<uint32_t>(t));
  }
  return {c, s};
}

// The kernel interface the IQ bank is templated on (BasicIqDemodulatorBank):
// a type with a table layout Reference<kFrames> and the statics
//   DotPair Mix(x, reference, position, n);
//   void MixEmitters(x, references, emitters, position, n, partial, stride):
//       partial[k * stride] += Mix(x, references[k], position, n) for each k
//       (one call per channel and segment: an MCU keeps the loop in registers).
// A board or the host may bring a faster one; tests compare every kernel
// with this one.
//
// A kernel over two arrays, Mix(x, ref_cos, ref_sin, n) with pointers at any
// int16 alignment, gets that interface on SplitReferenceTable from this base.
template <class Kernel>
struct SplitTableMixKernel {
  template <uint32_t kFrames>
  using Reference = SplitReferenceTable<kFrames>;

  template <uint32_t kFrames>
  static DotPair Mix(const int16_t* x, const Reference<kFrames>& ref, uint32_t position, size_t n) {
    return Kernel::Mix(x, ref.cos + position, ref.sin + position, n);
  }

  template <uint32_t kFrames>
  static void MixEmitters(const int16_t* x, const Reference<kFrames>* refs, size_t emitters, uint32_t position,
                          size_t n, DotPair* partial, size_t stride) {
    for (size_t k = 0; k < emitters; ++k) {
      const DotPair d = Kernel::Mix(x, refs[k].cos + position, refs[k].sin + position, n);
      partial[k * stride].with_cos += d.with_cos;
      partial[k * stride].with_sin += d.with_sin;
    }
  }
};

struct PortableMixKernel : SplitTableMixKernel<PortableMixKernel> {
  using SplitTableMixKernel::Mix;
  static DotPair Mix(const int16_t* x, const int16_t* ref_cos, const int16_t* ref_sin, size_t n);
};

inline DotPair MixChunk(const int16_t* x, const int16_t* ref_cos, const int16_t* ref_sin,
                        size_t n) {
  int64_t c = 0, s = 0;
  for (size_t t = 0; t < n; ++t) {
    c += static_cast<int32_t>(x[t]) * ref_cos[t];
    s += static_cast<int32_t>(x[t]) * ref_sin[t];
  }
  return {c, s};
}

inline DotPair PortableMixKernel::Mix(const int16_t* x, const int16_t* ref_cos,
                                      const int16_t* ref_sin, size_t n) {
  return MixChunk(x, ref_cos, ref_sin, n);
}

}  // namespace vlp::demod
