// Little-endian field access for the capture formats (private header).
#pragma once

#include <cstdint>
#include <cstring>

namespace vlp::capture::detail {

inline uint16_t Le16(const unsigned char* p) { return static_cast<uint16_t>(p[0] | (p[1] << 8)); }
inline uint32_t Le32(const unsigned char* p) {
  return uint32_t{p[0]} | (uint32_t{p[1]} << 8) | (uint32_t{p[2]} << 16) | (uint32_t{p[3]} << 24);
}
inline uint64_t Le64(const unsigned char* p) { return uint64_t{Le32(p)} | (uint64_t{Le32(p + 4)} << 32); }
inline void PutLe16(unsigned char* p, uint16_t v) {
  p[0] = static_cast<unsigned char>(v);
  p[1] = static_cast<unsigned char>(v >> 8);
}
inline void PutLe32(unsigned char* p, uint32_t v) {
  for (int i = 0; i < 4; ++i) p[i] = static_cast<unsigned char>(v >> (8 * i));
}
inline int16_t LeS16(const unsigned char* p) { return static_cast<int16_t>(Le16(p)); }

}  // namespace vlp::capture::detail
