// The read loop both capture readers share (private header): how many frames
// to ask for, the short read, and the truncation checks. Each format decodes
// the bytes itself and words its own errors.
#pragma once

#include <cstddef>
#include <cstdint>
#include <istream>
#include <string>
#include <vector>

#include "vlp/capture/capture_reader.h"

namespace vlp::capture::detail {

// A format's wording of a short read (the text after "<name>: ").
struct ShortReadErrors {
  // The input ended at `frame`, before the `total` frames the header or length gave.
  std::string (*before_total)(uint64_t frame, uint64_t total);
  // A capture read to its end stopped inside a frame, `bytes` into its data.
  std::string (*inside_frame)(uint64_t bytes);
};

// Reads up to max frames of frame_bytes each into *buffer for `reader`: at
// most its total_frames() - frames_read() if it has a count, else to the end
// of `in` (which sets *at_end). Returns the number of whole frames read; 0 at
// the end. Throws vlp::Error(reader.name(), ...) on a short read with a known
// count, or an end inside a frame. The caller decodes and counts them.
size_t ReadFrameBytes(const CaptureReader& reader, std::istream& in, size_t frame_bytes, size_t max, bool* at_end,
                      std::vector<unsigned char>* buffer, const ShortReadErrors& errors);

}  // namespace vlp::capture::detail
