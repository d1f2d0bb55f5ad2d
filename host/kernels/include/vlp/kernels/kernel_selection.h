// Which kernel set the host runs the fixed-point banks with: the best one
// this CPU has, unless the environment variable VLP_KERNEL says otherwise
// ("portable" forces the firmware's portable C++ kernels; "avx2" insists on
// AVX2; "auto" or unset picks). All sets give the same bits.
#pragma once

namespace vlp::kernels {

enum class KernelSet { kPortable, kAvx2 };

// True when the CPU (and OS) run AVX2 code; false on non-x86 builds.
bool CpuHasAvx2();

// request: nullptr, "" or "auto" (best available), "portable" or "avx2".
// Throws vlp::Error("VLP_KERNEL", ...) for an unknown name or an
// unavailable set.
KernelSet SelectKernelSet(const char* request);

// SelectKernelSet(getenv("VLP_KERNEL")).
KernelSet KernelSetFromEnvironment();

const char* KernelSetName(KernelSet set);

}  // namespace vlp::kernels
