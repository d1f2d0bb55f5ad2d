#include "vlp/kernels/kernel_selection.h"

#include <cstdlib>
#include <string>

#include "vlp/common/error.h"

namespace vlp::kernels {

KernelSet SelectKernelSet(const char* request) {
  const std::string name = request == nullptr ? "" : request;
  if (name.empty() || name == "auto") return CpuHasAvx2() ? KernelSet::kAvx2 : KernelSet::kPortable;
  if (name == "portable") return KernelSet::kPortable;
  if (name == "avx2") {
    if (!CpuHasAvx2()) throw Error("VLP_KERNEL", "avx2 requested but this CPU has no AVX2");
    return KernelSet::kAvx2;
  }
  throw Error("VLP_KERNEL", "unknown kernel set '" + name + "' (use auto, portable or avx2)");
}

KernelSet KernelSetFromEnvironment() { return SelectKernelSet(std::getenv("VLP_KERNEL")); }

const char* KernelSetName(KernelSet set) {
  switch (set) {
    case KernelSet::kPortable: return "portable";
    case KernelSet::kAvx2: return "avx2";
  }
  return "unknown";
}

}  // namespace vlp::kernels
