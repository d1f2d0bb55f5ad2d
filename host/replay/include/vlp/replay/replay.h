// Replays a capture through the configured method, streaming: memory is a
// fixed block of frames plus the method's per-window state, whatever the
// capture's length.
#pragma once

#include <cstdint>
#include <optional>
#include <ostream>
#include <string>

#include "vlp/rows/impact_row_codec.h"

namespace vlp::replay {

using Format = rows::Format;

struct ReplayOptions {
  std::string capture_path;
  std::string config_path;
  std::optional<double> sample_rate_hz;  // --sample-rate-hz
  Format format = Format::kCsv;
  bool channel_amplitudes = false;       // --channel-amplitudes: add rows::kChannelAmplitudeColumns
  bool progress = false;                 // a vlp::Progress line on stderr (terminal only, not with --quiet)
  size_t block_frames = 65536;
};

struct ReplaySummary {
  uint64_t windows = 0;
  uint64_t frames_processed = 0;
  uint64_t frames_skipped = 0;  // the partial last window
  uint64_t rows = 0;
};

// Rows to out, warnings (and progress) to log. Throws vlp::Error naming the
// capture or config file for bad input.
ReplaySummary RunReplay(const ReplayOptions& options, std::ostream& out, std::ostream& log);

}  // namespace vlp::replay
