// The Cortex-M4F boards' kernel set (mps2_an386, stm32g474), exported by
// the CMake target vlp_board_kernels of firmware/boards/cortex_m: SMLALD for
// the IQ bank's mixing, MLA/SMMLAR resonator steps plus the SMLAL run
// rotation for the Goertzel bank, and the DSP-extension split, moments and
// taper passes as both banks' front end.
#pragma once

#include "vlp/boards/cortex_m/dsp_front_end.h"
#include "vlp/boards/cortex_m/smlald_mix_kernel.h"
#include "vlp/boards/cortex_m/smmlar_resonate_rotate_kernel.h"
#include "vlp/demod/kernel_set.h"

namespace vlp::boards::cortex_m {
using KernelSet =
    demod::KernelSet<firmware::SmlaldMixKernel, firmware::SmmlarResonateRotateKernel, firmware::DspFrontEnd>;
}  // namespace vlp::boards::cortex_m
