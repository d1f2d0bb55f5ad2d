// The ring the app and every board share: 2 blocks of kBlockFrames frames.
// Every board's producer copies a completed block in (the STM32's interrupt
// interleaves its two ADC DMA streams, the others copy a capture), so both
// blocks survive until the next copy: the main loop has two block periods
// for a block, the one a window ends in included.
#pragma once

#include <stddef.h>

#include "vlp/ring/sample_ring.h"

namespace vlp::firmware {

// 512 frames: at 1 MS/s a block every 512 us (about 2 kHz of interrupts).
inline constexpr size_t kBlockFrames = 512;
using AppRing = SampleRing<kBlockFrames, 2, RingWriter::kCopyAtCompletion>;

}  // namespace vlp::firmware
