// libFuzzer target: arbitrary bytes through the UART deframer and frame
// decoder, and as one CAN frame through the assembler. Must never crash,
// and every good frame must re-encode to the same bytes.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "vlp/protocol/can_mapping.h"
#include "vlp/protocol/uart_link.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace vlp::protocol;
  UartDeframer deframer;
  deframer.Feed(data, size, [](const DecodedFrame&) {});
  const DecodedFrame d = DecodeFrame(data, size);
  if (d.status == DecodeStatus::kOk) {
    uint8_t again[kMaxFrameBytes];
    const size_t n = d.type == MessageType::kWindowReport
                         ? EncodeWindowReport(d.window, again, sizeof(again))
                         : EncodeStreamConfig(d.config, again, sizeof(again));
    // Reserved byte of the config is not kept: compare windows only.
    if (d.type == MessageType::kWindowReport && (n != size || std::memcmp(again, data, n) != 0)) std::abort();
  }
  CanAssembler can;
  size_t i = 0;
  while (i + 3 <= size) {
    CanFrame f;
    f.id = 0x100 + data[i];
    f.fd = data[i + 1] & 1;
    f.size = static_cast<uint8_t>(data[i + 2] % (f.fd ? 65 : 9));
    i += 3;
    for (size_t b = 0; b < f.size && i < size; ++b) f.data[b] = data[i++];
    can.Feed(f, [](const DecodedFrame&) {});
  }
  can.Finish([](const DecodedFrame&) {});
  return 0;
}
