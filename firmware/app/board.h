// What the receiver app needs from a board. Every board (firmware/boards/
// <name>/, chosen by VLP_BOARD at build time) implements each function once;
// the app never asks which board it runs on.
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "app_config.h"
#include "app_ring.h"
#include "vlp/protocol/can_mapping.h"

namespace vlp::firmware::board {

// Clocks, pins, watchdog, UART/CAN. Called first.
void Init();

// The run's configuration text ("key=value ..."; see app_config.h): the host
// board's argv, QEMU's -append, or a constant compiled into a real board.
const char* ConfigText();

// Opens the sample source (capture file or ADC). Returns false with a reason.
bool OpenSource(const AppConfig& config, const char** error);

// Starts the DMA (or its stand-in) filling ring at the configured rate; each
// half/full transfer calls ring.OnBlockComplete() and wakes WaitForEvent().
void StartAcquisition(AppRing& ring, const AppConfig& config);

// True once a finite source (a capture) has delivered its last block.
bool AcquisitionFinished();

// Sleeps until the next interrupt unless a block event is already pending.
void WaitForEvent();

// Non-blocking: queues a whole UART packet or nothing (false = no room).
bool SendUart(const uint8_t* packet, size_t n);

// Non-blocking: queues one CAN frame (false = no room, or no CAN).
bool SendCan(const protocol::CanFrame& frame);

// True if the board has a CAN controller (CAN frames are encoded only then).
bool HasCan();

// Epoch pulse: one per window, when its frame is queued.
void EpochPulse();

void KickWatchdog();

// Free-running cycle count (DWT CYCCNT on hardware; virtual time in QEMU).
uint64_t CycleCount();
// Cycles spent in the DMA stand-in's interrupt (0 where real DMA copies).
uint64_t ProducerCycles();

// A line of diagnostics (semihosting, stderr; nothing on a real board).
void Log(const char* text);

// Ends the run (host/QEMU exit status; a real board resets).
[[noreturn]] void Exit(int status);

}  // namespace vlp::firmware::board
