// One ADC conversion of the PSD's four anodes, as the DMA writes it.
#pragma once

#include <stddef.h>
#include <stdint.h>

namespace vlp {

// Channel order of every frame, capture file and table in the project.
enum Channel : uint8_t { kX1 = 0, kX2 = 1, kY1 = 2, kY2 = 3 };
inline constexpr size_t kChannels = 4;

// Signed samples: the board subtracts the ADC's mid-scale (the STM32G4 ADC
// offset registers do it in hardware), so DC-free input is centred on 0.
struct AdcFrame {
  int16_t ch[kChannels];
};
static_assert(sizeof(AdcFrame) == 8, "the DMA writes 4 x 16-bit per frame");

}  // namespace vlp
