// Opens a capture by its extension: .wav -> WavReader, .raw/.bin ->
// RawReader. A sample rate given here must match the file's own (WAV header
// or sidecar) and is required for a raw file without a sidecar.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "vlp/capture/capture_reader.h"

namespace vlp::capture {

std::unique_ptr<CaptureReader> OpenCapture(const std::string& path,
                                           std::optional<double> sample_rate_hz = std::nullopt);

}  // namespace vlp::capture
