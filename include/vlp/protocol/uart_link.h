// UART transport: each frame is COBS-encoded and followed by one 0x00, so a
// receiver that starts mid-stream resynchronises at the next 0x00.
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "vlp/protocol/cobs.h"
#include "vlp/protocol/frame.h"

namespace vlp::protocol {

inline constexpr size_t kMaxUartPacketBytes = CobsMaxEncodedSize(kMaxFrameBytes) + 1;

// COBS(frame) + 0x00 into out; returns the packet size or 0 if it does not fit.
constexpr size_t EncodeUartPacket(const uint8_t* frame, size_t n, uint8_t* out, size_t cap) {
  if (cap < 1) return 0;
  const size_t m = CobsEncode(frame, n, out, cap - 1);
  if (m == 0) return 0;
  out[m] = 0;
  return m + 1;
}

// Splits a byte stream at 0x00 delimiters and decodes each packet. Runs of
// delimiters (idle line) are ignored; every other packet, good or bad, is
// reported to on_frame(const DecodedFrame&).
class UartDeframer {
 public:
  template <class OnFrame>
  void Feed(const uint8_t* data, size_t n, OnFrame&& on_frame) {
    for (size_t i = 0; i < n; ++i) {
      const uint8_t b = data[i];
      if (b != 0) {
        if (size_ < sizeof(packet_)) packet_[size_++] = b;
        else too_long_ = true;
        continue;
      }
      if (size_ == 0 && !too_long_) continue;
      on_frame(static_cast<const DecodedFrame&>(DecodePacket()));
      size_ = 0;
      too_long_ = false;
    }
  }

  // Bytes waiting for their delimiter (a truncated last packet if > 0 at the end).
  size_t pending() const { return size_; }

 private:
  DecodedFrame DecodePacket() {
    DecodedFrame d;
    if (too_long_) {
      d.status = DecodeStatus::kFrameTooLong;
      return d;
    }
    uint8_t frame[kMaxFrameBytes];
    const CobsResult c = CobsDecode(packet_, size_, frame, sizeof(frame));
    if (c.status == CobsStatus::kOutputTooSmall) {
      d.status = DecodeStatus::kFrameTooLong;
      return d;
    }
    if (c.status != CobsStatus::kOk) {
      d.status = DecodeStatus::kCobs;
      return d;
    }
    return DecodeFrame(frame, c.size);
  }

  uint8_t packet_[kMaxUartPacketBytes] = {};
  size_t size_ = 0;
  bool too_long_ = false;
};

}  // namespace vlp::protocol
