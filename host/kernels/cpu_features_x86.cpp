#include "vlp/kernels/kernel_selection.h"

namespace vlp::kernels {

// GCC/Clang's cpuid check also tests that the OS saves the YMM state.
bool CpuHasAvx2() { return __builtin_cpu_supports("avx2") != 0; }

}  // namespace vlp::kernels
