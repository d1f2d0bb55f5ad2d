// A kernel set: the three policies the banks are templated on, bundled so a
// board or the host names its kernels once and every bank type follows.
//   Mix             the IQ bank's mix kernel (mix_kernel.h)
//   ResonateRotate  the Goertzel bank's resonate-rotate kernel
//                   (resonate_rotate_kernel.h)
//   FrontEnd        both banks' split, statistics and taper (front_end.h)
// Requirements: kernel_policies.h (checked here and at the banks). Every set
// gives the portable set's bits (tests/host/kernels, the fw-qemu runs).
// The boards export theirs through the CMake target vlp_board_kernels
// (firmware/boards/*/CMakeLists.txt); the host picks one at run time with
// kernels::WithKernelSet (host/kernels).
#pragma once

#include "vlp/demod/front_end.h"
#include "vlp/demod/goertzel_bank.h"
#include "vlp/demod/iq_demodulator_bank.h"
#include "vlp/demod/kernel_policies.h"
#include "vlp/demod/mix_kernel.h"
#include "vlp/demod/resonate_rotate_kernel.h"

namespace vlp::demod {

template <class MixKernel, class ResonateRotateKernel, class FrontEndPolicy>
struct KernelSet {
  static_assert(CheckMixKernel<MixKernel, kIqChunkFrames>(), "KernelSet: the mix kernel");
  static_assert(CheckResonateRotateKernel<ResonateRotateKernel>(), "KernelSet: the resonate-rotate kernel");
  static_assert(CheckFrontEnd<FrontEndPolicy>(), "KernelSet: the front end");
  using Mix = MixKernel;
  using ResonateRotate = ResonateRotateKernel;
  using FrontEnd = FrontEndPolicy;
};

template <class K>
using IqBankFor = BasicIqDemodulatorBank<typename K::Mix, typename K::FrontEnd>;
template <class K>
using GoertzelBankFor = BasicGoertzelBank<typename K::ResonateRotate, typename K::FrontEnd>;

// The reference set: the core's portable C++ (the host board's, and the
// MCU firmware's benchmark peer).
using PortableKernelSet = KernelSet<PortableMixKernel, PortableResonateRotateKernel, PortableFrontEnd>;

}  // namespace vlp::demod
