// Opens a capture by its extension: .wav -> WavReader, .raw/.bin ->
// RawReader. "-" (stdin) and a FIFO are streamed: WAV if their extension is
// .wav or they begin with RIFF/RF64/BW64, else raw (.raw/.bin or anything
// else). A sample rate given here must match the capture's own (WAV header
// or sidecar) and is required for a raw capture without a sidecar (stdin
// has none).
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "vlp/capture/capture_reader.h"

namespace vlp::capture {

std::unique_ptr<CaptureReader> OpenCapture(const std::string& path,
                                           std::optional<double> sample_rate_hz = std::nullopt);

}  // namespace vlp::capture
