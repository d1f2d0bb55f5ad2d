#include "read_frames.h"

#include "vlp/common/error.h"

namespace vlp::capture::detail {

size_t ReadFrameBytes(const CaptureReader& reader, std::istream& in, size_t frame_bytes, size_t max, bool* at_end,
                      std::vector<unsigned char>* buffer, const ShortReadErrors& errors) {
  const std::optional<uint64_t> total = reader.total_frames();
  const uint64_t frames_read = reader.frames_read();
  size_t n = max;
  if (total) {
    const uint64_t left = *total - frames_read;
    n = static_cast<size_t>(max < left ? max : left);
  }
  if (n == 0 || *at_end) return 0;
  buffer->resize(n * frame_bytes);
  in.read(reinterpret_cast<char*>(buffer->data()), static_cast<std::streamsize>(buffer->size()));
  const size_t got = static_cast<size_t>(in.gcount());
  if (got < buffer->size()) {
    if (total) throw Error(reader.name(), errors.before_total(frames_read + got / frame_bytes, *total));
    *at_end = true;  // read to the end: this is it
    if (got % frame_bytes != 0) throw Error(reader.name(), errors.inside_frame(frames_read * frame_bytes + got));
    n = got / frame_bytes;
  }
  return n;
}

}  // namespace vlp::capture::detail
