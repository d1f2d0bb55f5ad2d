// libFuzzer target: any byte string is either a WAV the reader streams to the
// end or a vlp::Error; never a crash, hang or unbounded allocation. Each
// input is read twice: as a file (seekable, length known) and as a pipe
// (no seeking, read to its end).
#include <cstddef>
#include <cstdint>
#include <memory>
#include <sstream>
#include <string>

#include "non_seekable_stream.h"
#include "vlp/capture/wav_reader.h"
#include "vlp/common/error.h"

namespace {

void ReadThrough(std::unique_ptr<std::istream> in) {
  try {
    vlp::capture::WavReader r(std::move(in), "fuzz.wav");
    vlp::AdcFrame frames[97];
    while (r.Read(frames, 97) > 0) {
    }
  } catch (const vlp::Error&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  ReadThrough(std::make_unique<std::istringstream>(bytes));
  ReadThrough(std::make_unique<vlp::fuzz::NonSeekableStream>(bytes));
  return 0;
}
