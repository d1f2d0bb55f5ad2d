// The receiver's main loop: wait for a DMA block event, drain the ring
// through the core's Receiver (IQ or Goertzel bank), send one window report
// per window (UART: COBS + CRC-16; CAN if the board has it), pulse the epoch
// line, kick the watchdog. No heap; the interrupts only mark blocks complete.
#pragma once

#include <stdint.h>

#include "app_config.h"
#include "app_ring.h"

namespace vlp::firmware {

struct AppCounters {
  uint32_t windows = 0;
  uint32_t frames_sent = 0;
  uint32_t dropped_frames = 0;     // UART packets the link had no room for
  uint32_t dropped_can_frames = 0;
  uint32_t overruns = 0;           // ring blocks lost (from the receiver)
  uint64_t clipped_samples = 0;    // channel-samples at a rail, all windows
  uint64_t samples = 0;            // frames consumed from the ring
  uint64_t drain_cycles = 0;       // cycles in Receiver::Drain (minus producer ISR)
  uint32_t blocks = 0;             // ring blocks processed
};

// Runs the app to the end of the source (never returns on a real board).
// Returns the exit status: 0 = ok, 2 = bad configuration or source.
int RunReceiverApp(AppRing& ring);

const AppCounters& Counters();

}  // namespace vlp::firmware
