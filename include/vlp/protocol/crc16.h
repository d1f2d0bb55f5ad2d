// CRC-16/CCITT-FALSE (poly 0x1021, init 0xFFFF, not reflected, xorout 0;
// check value of "123456789" = 0x29B1). Guards every UART frame.
#pragma once

#include <stddef.h>
#include <stdint.h>

namespace vlp::protocol {

inline constexpr uint16_t kCrc16Init = 0xFFFF;

struct Crc16Table {
  uint16_t value[256];
};

constexpr Crc16Table MakeCrc16Table() {
  Crc16Table t{};
  for (uint32_t b = 0; b < 256; ++b) {
    uint16_t crc = static_cast<uint16_t>(b << 8);
    for (int bit = 0; bit < 8; ++bit)
      crc = static_cast<uint16_t>((crc & 0x8000u) ? (crc << 1) ^ 0x1021u : crc << 1);
    t.value[b] = crc;
  }
  return t;
}

inline constexpr Crc16Table kCrc16Table = MakeCrc16Table();

// Continues a CRC over n more bytes (start with kCrc16Init).
constexpr uint16_t Crc16Update(uint16_t crc, const uint8_t* data, size_t n) {
  for (size_t i = 0; i < n; ++i)
    crc = static_cast<uint16_t>((crc << 8) ^ kCrc16Table.value[((crc >> 8) ^ data[i]) & 0xFFu]);
  return crc;
}

constexpr uint16_t Crc16(const uint8_t* data, size_t n) { return Crc16Update(kCrc16Init, data, n); }

}  // namespace vlp::protocol
