// libFuzzer target: any bytes are an impacts CSV (`vlp replay` output) that
// reads and groups by window, or a vlp::Error.
#include <cstddef>
#include <cstdint>

#include "fuzz_input_file.h"
#include "vlp/common/error.h"
#include "vlp/locate/impacts_file.h"
#include "vlp/rows/impact_row_codec.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    vlp::locate::ReadImpactWindows(vlp::fuzz::InputFile(data, size, "impacts.csv"));
  } catch (const vlp::Error&) {
  }
  return 0;
}
