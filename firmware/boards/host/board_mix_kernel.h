// The core's kernels on the host board: the portable ones.
#pragma once

#include "vlp/demod/channel_stats.h"
#include "vlp/demod/goertzel_bank.h"
#include "vlp/demod/mix_kernel.h"

namespace vlp::firmware {
using BoardMixKernel = demod::PortableMixKernel;
using BoardResonatorKernel = demod::PortableResonatorKernel;
using BoardChannelStats = demod::PortableChannelStats;
}  // namespace vlp::firmware
