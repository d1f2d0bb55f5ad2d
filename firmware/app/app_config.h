// The receiver app's run configuration, parsed from "key=value" words
// (freestanding: no heap, no locale, no strtod). The receiver's words
// (method, fs, window, taper, estimator, thresholds, adc_bits, psd, emitters)
// are vlp/config/config_words.h's, the same schema as receiver.toml
// (docs/receiver-toml.md); the board's own words are:
//
//   capture=PATH             host/QEMU boards: WAV capture to feed the DMA
//   out=PATH                 host board: file receiving the UART bytes
//   dma_rate_percent=P       QEMU/host: DMA at P% of fs (default 100; > 100 overruns)
//   link_bytes_per_block=B   host board: UART bytes it can send per block (0 = unlimited)
//   config_every=W           stream config frame every W windows (default 16)
//   can=classic|fd|off       CAN encoding on boards that have CAN (default fd)
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "vlp/config/receiver_params.h"
#include "vlp/protocol/messages.h"
#include "vlp/receiver/receiver.h"

namespace vlp::firmware {

enum class CanMode : uint8_t { kOff, kClassic, kFd };

// The receiver's settings (ReceiverParams) and the board's.
struct AppConfig : config::ReceiverParams {
  char capture[160] = {};
  char out[160] = {};
  uint32_t dma_rate_percent = 100;
  uint32_t link_bytes_per_block = 0;
  uint32_t config_every = 16;
  CanMode can = CanMode::kFd;
};

// Parses text into config (defaults for absent keys; method iq or goertzel,
// the ones the receiver runs). On failure returns false and points *error at
// a static description naming the key. config::Validate() is the caller's.
bool ParseAppConfig(const char* text, AppConfig& config, const char** error);

// The core's receiver configuration (config::ToReceiverConfig, as replay).
ReceiverConfig MakeReceiverConfig(const AppConfig& config);

// The stream description sent in config frames.
protocol::StreamConfig MakeStreamConfig(const AppConfig& config);

}  // namespace vlp::firmware
