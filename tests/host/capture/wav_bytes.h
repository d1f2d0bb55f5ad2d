// Builds WAV files byte by byte for the reader tests.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace vlp::test_support {

inline void Put16(std::string& s, uint16_t v) {
  s.push_back(static_cast<char>(v & 0xFF));
  s.push_back(static_cast<char>(v >> 8));
}
inline void Put32(std::string& s, uint32_t v) {
  for (int i = 0; i < 4; ++i) s.push_back(static_cast<char>((v >> (8 * i)) & 0xFF));
}

// A WAV with the given fmt fields and data bytes; extra chunks before data.
inline std::string MakeWav(uint16_t tag, uint16_t channels, uint32_t rate, uint16_t bits,
                           const std::string& data, const std::string& extra_chunks = "",
                           bool extensible = false, uint16_t sub_tag = 1) {
  std::string fmt;
  const uint16_t align = static_cast<uint16_t>(channels * bits / 8);
  Put16(fmt, extensible ? 0xFFFE : tag);
  Put16(fmt, channels);
  Put32(fmt, rate);
  Put32(fmt, rate * align);
  Put16(fmt, align);
  Put16(fmt, bits);
  if (extensible) {
    Put16(fmt, 22);
    Put16(fmt, bits);
    Put32(fmt, 0x33);  // channel mask
    Put16(fmt, sub_tag);
    const unsigned char tail[14] = {0x00, 0x00, 0x00, 0x00, 0x10, 0x00, 0x80,
                                    0x00, 0x00, 0xAA, 0x00, 0x38, 0x9B, 0x71};
    fmt.append(reinterpret_cast<const char*>(tail), 14);
  }
  std::string body = "WAVE";
  body += "fmt ";
  Put32(body, static_cast<uint32_t>(fmt.size()));
  body += fmt;
  body += extra_chunks;
  body += "data";
  Put32(body, static_cast<uint32_t>(data.size()));
  body += data;
  std::string file = "RIFF";
  Put32(file, static_cast<uint32_t>(body.size()));
  return file + body;
}

}  // namespace vlp::test_support
