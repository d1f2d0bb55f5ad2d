// The IQ bank's mix kernel (vlp/demod/mix_kernel.h) with AVX2: sixteen
// 16x16 products per instruction (_mm256_madd_epi16). Integer sums are exact
// in any order, so it gives the portable kernel's bits (tests/host/kernels).
// Call it only where CpuHasAvx2() (vlp/kernels/kernel_selection.h) is true.
#pragma once

#include <cstddef>
#include <cstdint>

#include "vlp/demod/mix_kernel.h"

namespace vlp::kernels {

struct Avx2MixKernel : demod::SplitTableMixKernel<Avx2MixKernel> {
  using SplitTableMixKernel::Mix;
  // Same contract as demod::PortableMixKernel::Mix: any int16 alignment,
  // |x r| < 2^30 (the references never reach -32768), any n.
  static demod::DotPair Mix(const int16_t* x, const int16_t* ref_cos, const int16_t* ref_sin, size_t n);
};

}  // namespace vlp::kernels
