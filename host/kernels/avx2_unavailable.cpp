// Non-x86 builds: no AVX2, so SelectKernelSet never picks these kernels;
// they exist only so the host code that names both bank types links.
#include <cstdlib>

#include "vlp/kernels/avx2_front_end.h"
#include "vlp/kernels/avx2_mix_kernel.h"
#include "vlp/kernels/avx2_resonate_rotate_kernel.h"
#include "vlp/kernels/kernel_selection.h"

namespace vlp::kernels {

bool CpuHasAvx2() { return false; }

demod::DotPair Avx2MixKernel::Mix(const int16_t*, const int16_t*, const int16_t*, size_t) { std::abort(); }

void Avx2ResonateRotateKernel::Run(const int32_t (*)[kChannels], uint32_t, const int32_t*, int32_t*, int32_t*,
                              size_t) {
  std::abort();
}

uint32_t Avx2AccumulateChannelStats(const AdcFrame*, size_t, int16_t, int16_t, demod::ChannelStats*) { std::abort(); }

}  // namespace vlp::kernels
