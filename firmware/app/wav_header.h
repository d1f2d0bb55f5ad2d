// Finds the sample data of a RIFF/WAVE capture (issue 3's format: PCM,
// 4 channels X1 X2 Y1 Y2, 16-bit) from its first bytes. Freestanding, so the
// QEMU board can parse what it reads through semihosting.
#pragma once

#include <stddef.h>
#include <stdint.h>

namespace vlp::firmware {

struct WavLayout {
  uint32_t sample_rate_hz = 0;
  uint32_t data_offset = 0;  // byte offset of the first frame
  uint32_t data_bytes = 0;
};

// head: the file's first n bytes (the data chunk header must be inside).
// Returns nullptr on success, or what is wrong.
inline const char* ParseWavHeader(const uint8_t* head, size_t n, WavLayout& out) {
  auto u16 = [&](size_t at) { return static_cast<uint32_t>(head[at] | head[at + 1] << 8); };
  auto u32 = [&](size_t at) { return u16(at) | u16(at + 2) << 16; };
  auto tag = [&](size_t at, const char* t) {
    return head[at] == t[0] && head[at + 1] == t[1] && head[at + 2] == t[2] && head[at + 3] == t[3];
  };
  if (n < 12 || !tag(0, "RIFF") || !tag(8, "WAVE")) return "capture: not a RIFF/WAVE file";
  bool have_format = false;
  size_t at = 12;
  while (at + 8 <= n) {
    const uint32_t size = u32(at + 4);
    if (tag(at, "fmt ")) {
      if (size < 16 || at + 8 + 16 > n) return "capture: truncated fmt chunk";
      if (u16(at + 8) != 1) return "capture: not integer PCM (format 1)";
      if (u16(at + 10) != 4) return "capture: needs 4 channels (X1 X2 Y1 Y2)";
      if (u16(at + 22) != 16) return "capture: needs 16-bit samples";
      out.sample_rate_hz = u32(at + 12);
      have_format = true;
    } else if (tag(at, "data")) {
      if (!have_format) return "capture: data chunk before fmt chunk";
      out.data_offset = static_cast<uint32_t>(at + 8);
      out.data_bytes = size;
      return nullptr;
    }
    at += 8 + size + (size & 1u);
  }
  return "capture: no data chunk in the first bytes";
}

}  // namespace vlp::firmware
