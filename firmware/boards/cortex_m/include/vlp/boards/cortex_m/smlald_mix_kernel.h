// The IQ bank's mix kernel for Cortex-M4 (DSP extension). SMLALD multiplies
// two packed 16-bit pairs and adds both products to a 64-bit accumulator
// exactly, so the sums are PortableMixKernel's integers in another order:
// the same bits (the fw-qemu tests compare with the host replay).
//
// The reference is a PairedReferenceTable: per two samples {cos, cos, sin,
// sin}, so one LDM brings the four words that four SMLALDs need. Per 16
// samples the hand-scheduled loop (smlald_mix_kernel.cpp) is 4 x (two LDMs,
// four SMLALDs) and the loop branch: 26 instructions, 1.63 per sample.
// The bank hands x and the table at one position; an odd position takes one
// sample in C first, so both are word-aligned for the loop.
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "vlp/demod/mix_kernel.h"

extern "C" {
// For k < emitters: partial(k) += {sum x*cos, sum x*sin} over 4*quads samples
// (quads >= 1) with the table at paired_reference + k * reference_bytes,
// partial(k) at partial + k * partial_bytes; x and the tables word-aligned.
void vlp_smlald_mix_emitters(const int16_t* x, const int16_t* paired_reference, uint32_t quads, uint32_t emitters,
                             uint32_t reference_bytes, vlp::demod::DotPair* partial, uint32_t partial_bytes);
}

namespace vlp::firmware {

struct SmlaldMixKernel {
  template <uint32_t kFrames>
  using Reference = demod::PairedReferenceTable<kFrames>;

  // Every emitter over one channel row: the loop over emitters is in the
  // assembly too (about 30 instructions per emitter and segment around the
  // 1.63 per sample).
  template <uint32_t kFrames>
  static void MixEmitters(const int16_t* x, const Reference<kFrames>* refs, size_t emitters, uint32_t position,
                          size_t n, demod::DotPair* partial, size_t stride) {
    if (emitters == 0) return;
    if ((position & 1u) != 0 && n > 0) {
      AddEach(x, refs, emitters, position, 1, partial, stride);
      ++x;
      ++position;
      --n;
    }
    const uint32_t quads = static_cast<uint32_t>(n / 4);
    if (quads > 0) {
      vlp_smlald_mix_emitters(x, &refs[0].v[Reference<kFrames>::CosIndex(position)], quads,
                              static_cast<uint32_t>(emitters), sizeof(Reference<kFrames>), partial,
                              stride * sizeof(demod::DotPair));
    }
    if (n % 4 != 0) AddEach(x + 4 * quads, refs, emitters, position + 4 * quads, n % 4, partial, stride);
  }

  // One emitter: the same loop.
  template <uint32_t kFrames>
  static demod::DotPair Mix(const int16_t* x, const Reference<kFrames>& ref, uint32_t position, size_t n) {
    demod::DotPair d;
    MixEmitters(x, &ref, 1, position, n, &d, 1);
    return d;
  }

 private:
  template <uint32_t kFrames>
  static void AddEach(const int16_t* x, const Reference<kFrames>* refs, size_t emitters, uint32_t position,
                      size_t n, demod::DotPair* partial, size_t stride) {
    for (size_t k = 0; k < emitters; ++k) {
      const demod::DotPair d = demod::MixWithTable(x, refs[k], position, n);
      partial[k * stride].with_cos += d.with_cos;
      partial[k * stride].with_sin += d.with_sin;
    }
  }
};

}  // namespace vlp::firmware
