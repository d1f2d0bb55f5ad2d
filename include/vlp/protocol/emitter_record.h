// The per-emitter records of the messages (docs/protocol.md), one codec for
// the UART frames and both CAN mappings (classic ConfigEmitter, CAN FD
// bodies): little-endian, in this order.
//   channel (stream config): id u16, frequency_mhz u32             6 bytes
//   report  (window report): id u16, x_nm i32, y_nm i32, amplitude_q8 u32,
//                            snr_cb i16, flags u16                 18 bytes
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "vlp/protocol/byte_io.h"
#include "vlp/protocol/messages.h"

namespace vlp::protocol {

inline constexpr size_t kConfigEmitterBytes = 6;
inline constexpr size_t kWindowEmitterBytes = 18;

constexpr void PutEmitterRecord(ByteWriter& w, const EmitterChannel& c) {
  w.U16(c.id);
  w.U32(c.frequency_mhz);
}

constexpr void PutEmitterRecord(ByteWriter& w, const EmitterReport& e) {
  w.U16(e.id);
  w.I32(e.x_nm);
  w.I32(e.y_nm);
  w.U32(e.amplitude_q8);
  w.I16(e.snr_cb);
  w.U16(e.flags);
}

// Past the reader's end the fields read 0 and r.ok() turns false.
// The fields are on the wire in the order of the struct, and a braced
// initialiser list is evaluated in order.
constexpr EmitterChannel GetEmitterChannel(ByteReader& r) { return EmitterChannel{r.U16(), r.U32()}; }

constexpr EmitterReport GetEmitterReport(ByteReader& r) {
  return EmitterReport{r.U16(), r.I32(), r.I32(), r.U32(), r.I16(), r.U16()};
}

}  // namespace vlp::protocol
