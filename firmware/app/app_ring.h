// The DMA ring the app and every board share: 2 blocks (the DMA's half- and
// full-transfer interrupts) of kBlockFrames frames.
#pragma once

#include <stddef.h>

#include "vlp/ring/sample_ring.h"

namespace vlp::firmware {

// 512 frames: at 1 MS/s a block every 512 us (about 2 kHz of interrupts).
inline constexpr size_t kBlockFrames = 512;
using AppRing = SampleRing<kBlockFrames, 2>;

}  // namespace vlp::firmware
