// Binary frame of one message (docs/protocol.md): little-endian fields, then
// CRC-16/CCITT-FALSE of everything before it (2 bytes, little-endian).
//
//   byte 0   version << 4 | type        (version 1; type 1 config, 2 window)
//   byte 1   number of emitters K (0..8)
//   2..3     sequence (u16, one counter for every frame on the link)
//   config : sample_rate_hz u32, window_samples u32, method u8, reserved u8,
//            K channel records (emitter_record.h)                 14 + 6K bytes
//   window : window_index u32, overruns_total u32, clipped_samples u32,
//            missing_samples u32, dropped_frames u32,
//            K report records (emitter_record.h)                  24 + 18K bytes
//   crc    : u16
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "vlp/protocol/byte_io.h"
#include "vlp/protocol/crc16.h"
#include "vlp/protocol/emitter_record.h"
#include "vlp/protocol/messages.h"

namespace vlp::protocol {

inline constexpr size_t kHeaderBytes = 4;
inline constexpr size_t kCrcBytes = 2;
inline constexpr size_t kConfigFixedBytes = 14;
inline constexpr size_t kWindowFixedBytes = 24;
inline constexpr size_t kMaxFrameBytes = kWindowFixedBytes + kWindowEmitterBytes * kMaxEmitters + kCrcBytes;

constexpr size_t ConfigFrameBytes(size_t k) { return kConfigFixedBytes + kConfigEmitterBytes * k + kCrcBytes; }
constexpr size_t WindowFrameBytes(size_t k) { return kWindowFixedBytes + kWindowEmitterBytes * k + kCrcBytes; }

enum class DecodeStatus : uint8_t {
  kOk = 0,
  kTruncated,          // shorter than a header + CRC
  kBadCrc,
  kBadVersion,
  kUnknownType,
  kTooManyEmitters,
  kLengthMismatch,     // size does not match the type and emitter count
  kBadField,           // a field out of its range (e.g. unknown method)
  kCobs,               // the UART framing itself was broken
  kFrameTooLong,       // more bytes than any frame before a delimiter
};

constexpr const char* DecodeStatusText(DecodeStatus s) {
  switch (s) {
    case DecodeStatus::kOk: return "ok";
    case DecodeStatus::kTruncated: return "truncated frame";
    case DecodeStatus::kBadCrc: return "CRC mismatch";
    case DecodeStatus::kBadVersion: return "unsupported protocol version";
    case DecodeStatus::kUnknownType: return "unknown message type";
    case DecodeStatus::kTooManyEmitters: return "more than 8 emitters";
    case DecodeStatus::kLengthMismatch: return "length does not match emitter count";
    case DecodeStatus::kBadField: return "field out of range";
    case DecodeStatus::kCobs: return "broken COBS framing";
    case DecodeStatus::kFrameTooLong: return "frame longer than the protocol allows";
  }
  return "unknown";
}

namespace detail {
constexpr size_t FinishFrame(uint8_t* out, ByteWriter& w, size_t cap) {
  if (!w.ok() || w.size() + kCrcBytes > cap) return 0;
  const uint16_t crc = Crc16(out, w.size());
  w.U16(crc);
  return w.ok() ? w.size() : 0;
}

constexpr uint8_t ClampedEmitterCount(uint8_t num_emitters) {
  return num_emitters > kMaxEmitters ? static_cast<uint8_t>(kMaxEmitters) : num_emitters;
}

constexpr void PutHeader(ByteWriter& w, MessageType type, uint8_t k, uint16_t sequence) {
  w.U8(static_cast<uint8_t>(kProtocolVersion << 4 | static_cast<uint8_t>(type)));
  w.U8(k);
  w.U16(sequence);
}
}  // namespace detail

// A stream config's frame body (the frame without its CRC; CAN FD's FdConfig).
constexpr void PutStreamConfigBody(ByteWriter& w, const StreamConfig& c) {
  const uint8_t k = detail::ClampedEmitterCount(c.num_emitters);
  detail::PutHeader(w, MessageType::kStreamConfig, k, c.sequence);
  w.U32(c.sample_rate_hz);
  w.U32(c.window_samples);
  w.U8(static_cast<uint8_t>(c.method));
  w.U8(0);
  for (size_t i = 0; i < k; ++i) PutEmitterRecord(w, c.emitter[i]);
}

// A window report's header and fixed part, the first kWindowFixedBytes of
// its frame (CAN FD's FdWindow); the emitter records follow.
constexpr void PutWindowReportFixedPart(ByteWriter& w, const WindowReport& r) {
  detail::PutHeader(w, MessageType::kWindowReport, detail::ClampedEmitterCount(r.num_emitters), r.sequence);
  w.U32(r.window_index);
  w.U32(r.overruns_total);
  w.U32(r.clipped_samples);
  w.U32(r.missing_samples);
  w.U32(r.dropped_frames);
}

// Encoders return the frame size, or 0 if out (capacity cap) is too small.
constexpr size_t EncodeStreamConfig(const StreamConfig& c, uint8_t* out, size_t cap) {
  ByteWriter w(out, cap);
  PutStreamConfigBody(w, c);
  return detail::FinishFrame(out, w, cap);
}

constexpr size_t EncodeWindowReport(const WindowReport& r, uint8_t* out, size_t cap) {
  ByteWriter w(out, cap);
  PutWindowReportFixedPart(w, r);
  const uint8_t k = detail::ClampedEmitterCount(r.num_emitters);
  for (size_t i = 0; i < k; ++i) PutEmitterRecord(w, r.emitter[i]);
  return detail::FinishFrame(out, w, cap);
}

// A decoded frame: which message it was and its content.
struct DecodedFrame {
  DecodeStatus status = DecodeStatus::kTruncated;
  MessageType type = MessageType::kWindowReport;
  // False for a classic-CAN stream config, whose frames have no room for the
  // sequence number (it still uses one number of the link's counter).
  bool numbered = true;
  StreamConfig config;
  WindowReport window;
};

// What a frame body holds of a window report: all of it, or (CAN FD's
// FdWindow) the fixed part alone, the emitter records following in other
// frames (window.num_emitters of them, left zero here).
enum class WindowBody : uint8_t { kWhole, kFixedPartOnly };

// Checks and decodes a frame body of n bytes: a frame without its CRC, as
// the CAN FD frames carry it (the CAN CRC guards those).
constexpr DecodedFrame DecodeBody(const uint8_t* in, size_t n, WindowBody window_body = WindowBody::kWhole) {
  DecodedFrame d;
  if (n < kHeaderBytes) {
    d.status = DecodeStatus::kTruncated;
    return d;
  }
  if ((in[0] >> 4) != kProtocolVersion) {
    d.status = DecodeStatus::kBadVersion;
    return d;
  }
  const uint8_t type = in[0] & 0x0F;
  const uint8_t k = in[1];
  if (k > kMaxEmitters) {
    d.status = DecodeStatus::kTooManyEmitters;
    return d;
  }
  const bool config = type == static_cast<uint8_t>(MessageType::kStreamConfig);
  if (!config && type != static_cast<uint8_t>(MessageType::kWindowReport)) {
    d.status = DecodeStatus::kUnknownType;
    return d;
  }
  const bool whole = window_body == WindowBody::kWhole;
  const size_t want = config ? ConfigFrameBytes(k) - kCrcBytes
                             : whole ? WindowFrameBytes(k) - kCrcBytes : kWindowFixedBytes;
  if (n != want) {
    d.status = DecodeStatus::kLengthMismatch;
    return d;
  }
  d.type = static_cast<MessageType>(type);
  ByteReader r(in + 2, n - 2);
  if (config) {
    StreamConfig& c = d.config;
    c.num_emitters = k;
    c.sequence = r.U16();
    c.sample_rate_hz = r.U32();
    c.window_samples = r.U32();
    const uint8_t method = r.U8();
    r.U8();
    for (size_t i = 0; i < k; ++i) c.emitter[i] = GetEmitterChannel(r);
    if (method > static_cast<uint8_t>(Method::kGoertzel) || c.sample_rate_hz == 0 ||
        c.window_samples == 0) {
      d.status = DecodeStatus::kBadField;
      return d;
    }
    c.method = static_cast<Method>(method);
  } else {
    WindowReport& w = d.window;
    w.num_emitters = k;
    w.sequence = r.U16();
    w.window_index = r.U32();
    w.overruns_total = r.U32();
    w.clipped_samples = r.U32();
    w.missing_samples = r.U32();
    w.dropped_frames = r.U32();
    if (whole)
      for (size_t i = 0; i < k; ++i) w.emitter[i] = GetEmitterReport(r);
  }
  d.status = r.ok() && r.remaining() == 0 ? DecodeStatus::kOk : DecodeStatus::kLengthMismatch;
  return d;
}

// Checks and decodes one frame (after COBS decoding).
constexpr DecodedFrame DecodeFrame(const uint8_t* in, size_t n) {
  DecodedFrame d;
  if (n < kHeaderBytes + kCrcBytes) {
    d.status = DecodeStatus::kTruncated;
    return d;
  }
  if (n > kMaxFrameBytes) {
    d.status = DecodeStatus::kFrameTooLong;
    return d;
  }
  const uint16_t expected = static_cast<uint16_t>(in[n - 2] | (in[n - 1] << 8));
  if (Crc16(in, n - kCrcBytes) != expected) {
    d.status = DecodeStatus::kBadCrc;
    return d;
  }
  return DecodeBody(in, n - kCrcBytes);
}

}  // namespace vlp::protocol
