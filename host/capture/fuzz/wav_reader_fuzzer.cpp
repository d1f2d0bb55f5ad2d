// libFuzzer target: any byte string is either a WAV the reader streams to the
// end or a vlp::Error; never a crash, hang or unbounded allocation.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <sstream>
#include <string>

#include "vlp/capture/wav_reader.h"
#include "vlp/common/error.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    vlp::capture::WavReader r(
        std::make_unique<std::istringstream>(std::string(reinterpret_cast<const char*>(data), size)),
        "fuzz.wav");
    vlp::AdcFrame frames[97];
    while (r.Read(frames, 97) > 0) {
    }
  } catch (const vlp::Error&) {
  }
  return 0;
}
