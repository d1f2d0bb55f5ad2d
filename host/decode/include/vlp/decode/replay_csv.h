// The replay CSV (issue 3's contract): one row per window and emitter,
//   window,t_s,emitter,frequency_hz,x_mm,y_mm,amplitude,snr_db,flags
// Printed exactly as host/replay's CSV writer prints them (row_writer.cpp):
// t_s %.9f, frequency_hz %.6f, x_mm/y_mm %.6f (exact: nm), amplitude %.6f
// (Q8 / 256: rounded to 1e-6, the last two binary digits of Q8 can vanish),
// snr_db %.2f (exact: cB), flags integer.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "vlp/protocol/messages.h"

namespace vlp::decode {

inline constexpr const char* kReplayCsvHeader =
    "window,t_s,emitter,frequency_hz,x_mm,y_mm,amplitude,snr_db,flags";

struct ReplayRow {
  uint32_t window = 0;
  uint64_t first_sample = 0;
  uint32_t sample_rate_hz = 0;
  uint16_t emitter = 0;
  uint32_t frequency_mhz = 0;
  int32_t x_nm = 0;
  int32_t y_nm = 0;
  uint32_t amplitude_q8 = 0;
  int16_t snr_cb = 0;
  uint16_t flags = 0;
};

// One CSV line (no newline).
std::string FormatReplayRow(const ReplayRow& row);

// Rows of one window report under a stream config. Throws vlp::Error(source,
// ...) if the report names an emitter the config does not know.
std::vector<ReplayRow> WindowRows(const protocol::StreamConfig& config,
                                  const protocol::WindowReport& report, const std::string& source);

// WindowRows, formatted: one line each, newline-terminated.
std::string FormatWindowRows(const protocol::StreamConfig& config,
                             const protocol::WindowReport& report, const std::string& source);

}  // namespace vlp::decode
