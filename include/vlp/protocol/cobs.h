// Consistent Overhead Byte Stuffing (Cheshire & Baker 1999): removes every
// 0x00 from a frame so that 0x00 can delimit frames on the UART. Overhead is
// at most one byte per 254 bytes of input, plus one.
#pragma once

#include <stddef.h>
#include <stdint.h>

namespace vlp::protocol {

// Largest encoding of n bytes (without the 0x00 delimiter).
constexpr size_t CobsMaxEncodedSize(size_t n) { return n + n / 254 + 1; }

// Encodes n bytes into out (capacity cap). Returns the encoded size, or 0 if
// out is too small. The output contains no 0x00.
constexpr size_t CobsEncode(const uint8_t* in, size_t n, uint8_t* out, size_t cap) {
  if (cap < 1) return 0;
  size_t code_at = 0;  // where the current block's code byte goes
  size_t o = 1;
  uint8_t code = 1;
  for (size_t i = 0; i < n; ++i) {
    if (in[i] != 0) {
      if (o >= cap) return 0;
      out[o++] = in[i];
      ++code;
    }
    if (in[i] == 0 || code == 0xFF) {
      out[code_at] = code;
      code = 1;
      code_at = o;
      // A full 254-byte block at the very end needs no further code byte.
      if (in[i] == 0 || i + 1 < n) {
        if (o >= cap) return 0;
        ++o;
      }
    }
  }
  if (code_at < o) out[code_at] = code;
  return o;
}

enum class CobsStatus : uint8_t {
  kOk = 0,
  kEmpty,          // no bytes between delimiters
  kZeroInFrame,    // a 0x00 inside an encoded frame
  kCodeOverrun,    // a code byte points past the end of the frame
  kOutputTooSmall,
};

struct CobsResult {
  CobsStatus status = CobsStatus::kOk;
  size_t size = 0;  // decoded bytes
};

// Decodes one frame (delimiter already removed).
constexpr CobsResult CobsDecode(const uint8_t* in, size_t n, uint8_t* out, size_t cap) {
  if (n == 0) return {CobsStatus::kEmpty, 0};
  size_t i = 0, o = 0;
  while (i < n) {
    const uint8_t code = in[i++];
    if (code == 0) return {CobsStatus::kZeroInFrame, 0};
    const size_t run = code - 1u;
    if (i + run > n) return {CobsStatus::kCodeOverrun, 0};
    for (size_t j = 0; j < run; ++j) {
      if (in[i] == 0) return {CobsStatus::kZeroInFrame, 0};
      if (o >= cap) return {CobsStatus::kOutputTooSmall, 0};
      out[o++] = in[i++];
    }
    // A code below 0xFF stands for a 0x00 after its run, except at the end.
    if (code != 0xFF && i < n) {
      if (o >= cap) return {CobsStatus::kOutputTooSmall, 0};
      out[o++] = 0;
    }
  }
  return {CobsStatus::kOk, o};
}

}  // namespace vlp::protocol
