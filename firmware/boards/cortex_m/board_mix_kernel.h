// The core's kernels on the Cortex-M4F boards (firmware/app/receiver_app.cpp):
// SMLALD for the IQ bank's mixing, SMLAL for the Goertzel resonators.
#pragma once

#include "smlal_resonator_kernel.h"
#include "smlald_mix_kernel.h"

namespace vlp::firmware {
using BoardMixKernel = SmlaldMixKernel;
using BoardResonatorKernel = SmlalResonatorKernel;
}  // namespace vlp::firmware
