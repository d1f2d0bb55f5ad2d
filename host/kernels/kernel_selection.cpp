#include "vlp/kernels/kernel_selection.h"

#include <cstdlib>
#include <string>

#include "vlp/common/error.h"

namespace vlp::kernels {

KernelSelection SelectKernelSet(const char* request) {
  const std::string name = request == nullptr ? "" : request;
  if (name.empty() || name == "auto") return CpuHasAvx2() ? KernelSelection::kAvx2 : KernelSelection::kPortable;
  for (const KernelSelection selection : kAllKernelSelections) {
    if (name != KernelSetName(selection)) continue;
    if (!KernelSetAvailable(selection)) throw Error("VLP_KERNEL", name + " requested but this CPU has no AVX2");
    return selection;
  }
  throw Error("VLP_KERNEL", "unknown kernel set '" + name + "' (use auto, portable or avx2)");
}

bool KernelSetAvailable(KernelSelection selection) {
  return selection == KernelSelection::kPortable || CpuHasAvx2();
}

KernelSelection KernelSetFromEnvironment() { return SelectKernelSet(std::getenv("VLP_KERNEL")); }

const char* KernelSetName(KernelSelection selection) {
  switch (selection) {
    case KernelSelection::kPortable: return "portable";
    case KernelSelection::kAvx2: return "avx2";
  }
  return "unknown";
}

}  // namespace vlp::kernels
