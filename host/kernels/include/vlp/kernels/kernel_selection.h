// Which kernel set the host runs the fixed-point banks with: the best one
// this CPU has, unless the environment variable VLP_KERNEL says otherwise
// ("portable" forces the firmware's portable C++ kernels; "avx2" insists on
// AVX2; "auto" or unset picks). All sets give the same bits.
//
// WithKernelSet(selection, f) is the one place a selection becomes types:
// replay, the bench and the tests call it instead of switching themselves.
#pragma once

#include <initializer_list>

#include "vlp/demod/kernel_set.h"
#include "vlp/kernels/avx2_front_end.h"
#include "vlp/kernels/avx2_mix_kernel.h"
#include "vlp/kernels/avx2_resonate_rotate_kernel.h"

namespace vlp::kernels {

enum class KernelSelection { kPortable, kAvx2 };

// Every selection, for the tests and the bench to go through.
inline constexpr std::initializer_list<KernelSelection> kAllKernelSelections = {KernelSelection::kPortable,
                                                                               KernelSelection::kAvx2};

// The host's sets (demod::KernelSet, vlp/demod/kernel_set.h).
using PortableKernelSet = demod::PortableKernelSet;
using Avx2KernelSet = demod::KernelSet<Avx2MixKernel, Avx2ResonateRotateKernel, Avx2FrontEnd>;

// True when the CPU (and OS) run AVX2 code; false on non-x86 builds.
bool CpuHasAvx2();

// Whether this machine can run the selection.
bool KernelSetAvailable(KernelSelection selection);

// request: nullptr, "" or "auto" (best available), "portable" or "avx2".
// Throws vlp::Error("VLP_KERNEL", ...) for an unknown name or an
// unavailable set.
KernelSelection SelectKernelSet(const char* request);

// SelectKernelSet(getenv("VLP_KERNEL")).
KernelSelection KernelSetFromEnvironment();

const char* KernelSetName(KernelSelection selection);

// f(K{}) with K the selection's demod::KernelSet type (an empty struct;
// demod::IqBankFor<K> / GoertzelBankFor<K> give its banks), returning what
// f returns (the same type for every set). The caller checks availability
// (SelectKernelSet does).
template <class F>
decltype(auto) WithKernelSet(KernelSelection selection, F&& f) {
  switch (selection) {
    case KernelSelection::kAvx2: return f(Avx2KernelSet{});
    case KernelSelection::kPortable: break;
  }
  return f(PortableKernelSet{});
}

}  // namespace vlp::kernels
