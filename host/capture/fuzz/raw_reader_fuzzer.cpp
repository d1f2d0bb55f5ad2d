// libFuzzer target for the raw reader and its sidecar parser: the first byte
// picks which one sees the input.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <sstream>
#include <string>

#include "vlp/capture/raw_reader.h"
#include "vlp/common/error.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const std::string bytes(reinterpret_cast<const char*>(data + 1), size - 1);
  try {
    if (data[0] & 1) {
      vlp::capture::ParseRawSidecar(bytes, "fuzz.raw.toml");
    } else {
      vlp::capture::RawReader r(std::make_unique<std::istringstream>(bytes), "fuzz.raw", 1e6);
      vlp::AdcFrame frames[61];
      while (r.Read(frames, 61) > 0) {
      }
    }
  } catch (const vlp::Error&) {
  }
  return 0;
}
