// The core's kernels on the Cortex-M4F boards (firmware/app/receiver_app.cpp):
// SMLALD for the IQ bank's mixing, SUB/MLA/SMMLAR steps for the Goertzel
// resonators (SmlalResonatorKernel, named for its first version), and
// the split + statistics passes.
#pragma once

#include "smlal_resonator_kernel.h"
#include "smlald_mix_kernel.h"
#include "split_channel_stats.h"

namespace vlp::firmware {
using BoardMixKernel = SmlaldMixKernel;
using BoardResonatorKernel = SmlalResonatorKernel;
using BoardChannelStats = SplitChannelStats;
}  // namespace vlp::firmware
