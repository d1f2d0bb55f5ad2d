// The receiver app's run configuration, parsed from "key=value" words
// (freestanding: no heap, no locale, no strtod):
//
//   method=iq|goertzel       demodulator bank (default iq)
//   fs=1000000               sample rate, Hz (a capture's header must agree)
//   window=10000             samples per window
//   taper=0.1                Tukey taper fraction of each window (default 0.1, as receiver.toml)
//   emitter=ID:FREQ_HZ       repeatable, 1..8 (FREQ_HZ with up to 3 decimals)
//   psd_mm=9.0               PSD side length (or psd_x_mm / psd_y_mm)
//   adc_bits=12              clip rails at +-2^(bits-1) (default: int16 rails)
//   capture=PATH             host/QEMU boards: WAV capture to feed the DMA
//   out=PATH                 host board: file receiving the UART bytes
//   dma_rate_percent=P       QEMU/host: DMA at P% of fs (default 100; > 100 overruns)
//   link_bytes_per_block=B   host board: UART bytes it can send per block (0 = unlimited)
//   config_every=W           stream config frame every W windows (default 16)
//   can=classic|fd|off       CAN encoding on boards that have CAN (default fd)
//
// The same words give `vlp replay` its receiver.toml (docs/protocol.md).
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "vlp/protocol/messages.h"
#include "vlp/receiver/receiver.h"

namespace vlp::firmware {

enum class CanMode : uint8_t { kOff, kClassic, kFd };

struct AppConfig {
  protocol::Method method = protocol::Method::kIq;
  uint32_t sample_rate_hz = 1000000;
  uint32_t window_samples = 10000;
  uint16_t taper_permille = 100;
  uint8_t num_emitters = 0;
  uint16_t emitter_id[demod::kMaxEmitters] = {};
  uint32_t emitter_frequency_mhz[demod::kMaxEmitters] = {};
  int32_t psd_x_nm = 9000000;
  int32_t psd_y_nm = 9000000;
  uint8_t adc_bits = 16;
  char capture[160] = {};
  char out[160] = {};
  uint32_t dma_rate_percent = 100;
  uint32_t link_bytes_per_block = 0;
  uint32_t config_every = 16;
  CanMode can = CanMode::kFd;
};

// Parses text into config (defaults for absent keys). On failure returns
// false and points *error at a static description naming the key.
bool ParseAppConfig(const char* text, AppConfig& config, const char** error);

// The core's receiver configuration (frequency words from mHz, exactly as
// replay computes them from frequency_hz).
ReceiverConfig MakeReceiverConfig(const AppConfig& config);

// The stream description sent in config frames.
protocol::StreamConfig MakeStreamConfig(const AppConfig& config);

}  // namespace vlp::firmware
