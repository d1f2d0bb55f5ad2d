// libFuzzer target: any bytes through `vlp decode`'s two readers (the first
// byte picks a UART byte stream or a candump text log): the replay CSV or a
// vlp::Error, never a crash.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "vlp/common/error.h"
#include "vlp/decode/stream_decode.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  std::istringstream in(std::string(reinterpret_cast<const char*>(data + 1), size - 1));
  std::ostringstream out, warnings;
  try {
    if (data[0] & 1) vlp::decode::DecodeCandumpLog(in, "fuzz.log", out, warnings);
    else vlp::decode::DecodeUartStream(in, "fuzz.bin", out, warnings);
  } catch (const vlp::Error&) {
  }
  return 0;
}
