// CAN transport (firmware/can/vlp.dbc describes every frame). 11-bit IDs
// from a base (default 0x100); all fields little-endian ("Intel").
//
// Classic CAN, 8-byte frames, per window: Window, Counters, Samples, then
// per emitter slot k a Position (base+0x20+k) and a Quality (base+0x30+k)
// frame. The stream description is Config plus one ConfigEmitter per slot.
// The emitter id of slot k comes from ConfigEmitter k.
//
// CAN FD: FdConfig (the config frame body, <= 64 bytes), FdWindow (the
// window frame's fixed 24 bytes) and FdEmitters (up to 3 emitter records of
// 18 bytes after a 4-byte header: sequence u16, first slot u8, count u8).
// The CAN CRC guards every frame, so no CRC-16 is added.
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "vlp/protocol/byte_io.h"
#include "vlp/protocol/frame.h"
#include "vlp/protocol/messages.h"

namespace vlp::protocol {

inline constexpr uint32_t kDefaultCanBase = 0x100;

enum CanOffset : uint32_t {
  kCanConfig = 0x00,
  kCanConfigEmitter = 0x01,
  kCanWindow = 0x10,
  kCanCounters = 0x11,
  kCanSamples = 0x12,
  kCanPosition = 0x20,  // + slot
  kCanQuality = 0x30,   // + slot
  kCanFdConfig = 0x40,
  kCanFdWindow = 0x41,
  kCanFdEmitters = 0x42,
};

inline constexpr size_t kFdEmittersPerFrame = 3;

struct CanFrame {
  uint32_t id = 0;
  uint8_t size = 0;   // data bytes (classic <= 8, FD <= 64)
  bool fd = false;
  uint8_t data[64] = {};
};

// FD data lengths are 0..8, 12, 16, 20, 24, 32, 48, 64: pads up.
constexpr uint8_t CanFdLength(size_t n) {
  constexpr uint8_t kSizes[] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 12, 16, 20, 24, 32, 48, 64};
  for (uint8_t s : kSizes)
    if (s >= n) return s;
  return 64;
}

namespace detail {
inline void PutEmitterRecord(ByteWriter& w, const EmitterReport& e) {
  w.U16(e.id);
  w.I32(e.x_nm);
  w.I32(e.y_nm);
  w.U32(e.amplitude_q8);
  w.I16(e.snr_cb);
  w.U16(e.flags);
}
}  // namespace detail

// send(const CanFrame&) once per frame, in order.
template <class Send>
void EncodeCanConfig(const StreamConfig& c, bool fd, uint32_t base, Send&& send) {
  CanFrame f;
  const uint8_t k = c.num_emitters > kMaxEmitters ? kMaxEmitters : c.num_emitters;
  if (fd) {
    uint8_t body[kMaxFrameBytes];
    const size_t n = EncodeStreamConfig(c, body, sizeof(body)) - kCrcBytes;
    f.id = base + kCanFdConfig;
    f.fd = true;
    f.size = CanFdLength(n);
    for (size_t i = 0; i < n; ++i) f.data[i] = body[i];
    send(static_cast<const CanFrame&>(f));
    return;
  }
  {
    ByteWriter w(f.data, 8);
    w.U32(c.sample_rate_hz);
    w.U32(c.window_samples);
    f.id = base + kCanConfig;
    f.size = 8;
    send(static_cast<const CanFrame&>(f));
  }
  for (uint8_t s = 0; s < k; ++s) {
    CanFrame e;
    ByteWriter w(e.data, 8);
    w.U8(s);
    w.U8(static_cast<uint8_t>(k | static_cast<uint8_t>(c.method) << 4));
    w.U16(c.emitter[s].id);
    w.U32(c.emitter[s].frequency_mhz);
    e.id = base + kCanConfigEmitter;
    e.size = 8;
    send(static_cast<const CanFrame&>(e));
  }
}

template <class Send>
void EncodeCanWindow(const WindowReport& r, bool fd, uint32_t base, Send&& send) {
  const uint8_t k = r.num_emitters > kMaxEmitters ? kMaxEmitters : r.num_emitters;
  if (fd) {
    CanFrame f;
    uint8_t body[kMaxFrameBytes];
    EncodeWindowReport(r, body, sizeof(body));
    f.id = base + kCanFdWindow;
    f.fd = true;
    f.size = CanFdLength(kWindowFixedBytes);
    for (size_t i = 0; i < kWindowFixedBytes; ++i) f.data[i] = body[i];
    send(static_cast<const CanFrame&>(f));
    for (uint8_t first = 0; first < k; first += kFdEmittersPerFrame) {
      const size_t left = static_cast<size_t>(k - first);
      const uint8_t count = static_cast<uint8_t>(left < kFdEmittersPerFrame ? left : kFdEmittersPerFrame);
      CanFrame e;
      ByteWriter w(e.data, sizeof(e.data));
      w.U16(r.sequence);
      w.U8(first);
      w.U8(count);
      for (uint8_t i = 0; i < count; ++i) detail::PutEmitterRecord(w, r.emitter[first + i]);
      e.id = base + kCanFdEmitters;
      e.fd = true;
      e.size = CanFdLength(w.size());
      send(static_cast<const CanFrame&>(e));
    }
    return;
  }
  CanFrame f;
  {
    ByteWriter w(f.data, 8);
    w.U32(r.window_index);
    w.U16(r.sequence);
    w.U8(k);
    w.U8(0);
    f.id = base + kCanWindow;
    f.size = 8;
    send(static_cast<const CanFrame&>(f));
  }
  // The counters: two classic frames of two u32 each.
  auto send_words = [&](uint32_t id, uint32_t a, uint32_t b) {
    CanFrame g;
    ByteWriter w(g.data, 8);
    w.U32(a);
    w.U32(b);
    g.id = id;
    g.size = 8;
    send(static_cast<const CanFrame&>(g));
  };
  send_words(base + kCanCounters, r.overruns_total, r.dropped_frames);
  send_words(base + kCanSamples, r.clipped_samples, r.missing_samples);
  for (uint8_t s = 0; s < k; ++s) {
    const EmitterReport& e = r.emitter[s];
    CanFrame p;
    ByteWriter wp(p.data, 8);
    wp.I32(e.x_nm);
    wp.I32(e.y_nm);
    p.id = base + kCanPosition + s;
    p.size = 8;
    send(static_cast<const CanFrame&>(p));
    CanFrame q;
    ByteWriter wq(q.data, 8);
    wq.U32(e.amplitude_q8);
    wq.I16(e.snr_cb);
    wq.U8(static_cast<uint8_t>(e.flags));
    wq.U8(static_cast<uint8_t>(r.sequence));
    q.id = base + kCanQuality + s;
    q.size = 8;
    send(static_cast<const CanFrame&>(q));
  }
}

// Reassembles messages from CAN frames (classic and FD may be mixed). Calls
// on_frame(const DecodedFrame&) for every completed message and for every
// message found broken (status != kOk). Frames with other IDs are ignored.
class CanAssembler {
 public:
  explicit CanAssembler(uint32_t base = kDefaultCanBase) : base_(base) {}

  template <class OnFrame>
  void Feed(const CanFrame& f, OnFrame&& on_frame) {
    if (f.id < base_ || f.id >= base_ + 0x50) return;
    const uint32_t off = f.id - base_;
    ByteReader r(f.data, f.size);
    if (off == kCanConfig) {
      if (!Need(f, 8, on_frame)) return;
      config_ = StreamConfig{};
      config_.sample_rate_hz = r.U32();
      config_.window_samples = r.U32();
      config_slots_ = 0;
      config_started_ = true;
    } else if (off == kCanConfigEmitter) {
      if (!Need(f, 8, on_frame)) return;
      const uint8_t slot = r.U8();
      const uint8_t km = r.U8();
      const uint8_t k = km & 0x0F, method = km >> 4;
      if (!config_started_ || slot >= kMaxEmitters || k > kMaxEmitters || slot >= k ||
          method > 1) {
        Report(DecodeStatus::kBadField, MessageType::kStreamConfig, on_frame);
        return;
      }
      config_.num_emitters = k;
      config_.method = static_cast<Method>(method);
      config_.emitter[slot].id = r.U16();
      config_.emitter[slot].frequency_mhz = r.U32();
      config_slots_ |= 1u << slot;
      if (config_slots_ == (1u << k) - 1) Complete(config_, on_frame);
    } else if (off == kCanFdConfig) {
      DecodedFrame d = DecodeBody(f, MessageType::kStreamConfig);
      if (d.status == DecodeStatus::kOk) Complete(d.config, on_frame);
      else on_frame(static_cast<const DecodedFrame&>(d));
    } else if (off == kCanWindow) {
      if (!Need(f, 8, on_frame)) return;
      AbandonWindow(on_frame);
      window_ = WindowReport{};
      window_.window_index = r.U32();
      window_.sequence = r.U16();
      window_.num_emitters = r.U8();
      if (window_.num_emitters > kMaxEmitters) {
        Report(DecodeStatus::kTooManyEmitters, MessageType::kWindowReport, on_frame);
        return;
      }
      parts_ = kHaveHeader;
      expected_ = kHaveHeader | kHaveCounters | kHaveSamples |
                  (((1u << window_.num_emitters) - 1) << 3) |
                  (((1u << window_.num_emitters) - 1) << 11);
      window_open_ = true;
    } else if (off == kCanCounters || off == kCanSamples) {
      if (!Need(f, 8, on_frame) || !window_open_) return;
      if (off == kCanCounters) {
        window_.overruns_total = r.U32();
        window_.dropped_frames = r.U32();
        parts_ |= kHaveCounters;
      } else {
        window_.clipped_samples = r.U32();
        window_.missing_samples = r.U32();
        parts_ |= kHaveSamples;
      }
    } else if (off >= kCanPosition && off < kCanPosition + kMaxEmitters) {
      if (!Need(f, 8, on_frame) || !window_open_) return;
      const uint32_t s = off - kCanPosition;
      window_.emitter[s].x_nm = r.I32();
      window_.emitter[s].y_nm = r.I32();
      parts_ |= 1u << (3 + s);
    } else if (off >= kCanQuality && off < kCanQuality + kMaxEmitters) {
      if (!Need(f, 8, on_frame) || !window_open_) return;
      const uint32_t s = off - kCanQuality;
      EmitterReport& e = window_.emitter[s];
      e.amplitude_q8 = r.U32();
      e.snr_cb = r.I16();
      e.flags = r.U8();
      if (r.U8() != static_cast<uint8_t>(window_.sequence)) {
        Report(DecodeStatus::kBadField, MessageType::kWindowReport, on_frame);
        window_open_ = false;
        return;
      }
      parts_ |= 1u << (11 + s);
      if (parts_ == expected_) {
        for (size_t k = 0; k < window_.num_emitters; ++k) window_.emitter[k].id = config_.emitter[k].id;
        window_open_ = false;
        Emit(window_, on_frame);
      }
    } else if (off == kCanFdWindow) {
      AbandonWindow(on_frame);
      DecodedFrame d = DecodeBody(f, MessageType::kWindowReport);
      if (d.status != DecodeStatus::kOk) {
        on_frame(static_cast<const DecodedFrame&>(d));
        return;
      }
      window_ = d.window;
      fd_slots_ = 0;
      window_open_ = true;
      if (window_.num_emitters == 0) {
        window_open_ = false;
        Emit(window_, on_frame);
      }
    } else if (off == kCanFdEmitters) {
      if (!window_open_ || f.size < 4) return;
      const uint16_t seq = r.U16();
      const uint8_t first = r.U8(), count = r.U8();
      if (seq != window_.sequence || first + count > window_.num_emitters || count == 0 ||
          count > kFdEmittersPerFrame || r.remaining() < kWindowEmitterBytes * count) {
        Report(DecodeStatus::kBadField, MessageType::kWindowReport, on_frame);
        window_open_ = false;
        return;
      }
      for (uint8_t i = 0; i < count; ++i) {
        EmitterReport& e = window_.emitter[first + i];
        e.id = r.U16();
        e.x_nm = r.I32();
        e.y_nm = r.I32();
        e.amplitude_q8 = r.U32();
        e.snr_cb = r.I16();
        e.flags = r.U16();
        fd_slots_ |= 1u << (first + i);
      }
      if (fd_slots_ == (1u << window_.num_emitters) - 1) {
        window_open_ = false;
        Emit(window_, on_frame);
      }
    }
  }

  // A window still waiting for frames at the end of the log is truncated.
  template <class OnFrame>
  void Finish(OnFrame&& on_frame) { AbandonWindow(on_frame); }

 private:
  enum : uint32_t { kHaveHeader = 1, kHaveCounters = 2, kHaveSamples = 4 };

  template <class OnFrame>
  bool Need(const CanFrame& f, size_t n, OnFrame& on_frame) {
    if (f.size >= n) return true;
    Report(DecodeStatus::kTruncated, MessageType::kWindowReport, on_frame);
    return false;
  }

  template <class OnFrame>
  void Report(DecodeStatus s, MessageType t, OnFrame& on_frame) {
    DecodedFrame d;
    d.status = s;
    d.type = t;
    on_frame(static_cast<const DecodedFrame&>(d));
  }

  template <class OnFrame>
  void AbandonWindow(OnFrame& on_frame) {
    if (!window_open_) return;
    window_open_ = false;
    Report(DecodeStatus::kTruncated, MessageType::kWindowReport, on_frame);
  }

  template <class OnFrame>
  void Complete(const StreamConfig& c, OnFrame& on_frame) {
    config_ = c;
    DecodedFrame d;
    d.status = DecodeStatus::kOk;
    d.type = MessageType::kStreamConfig;
    d.config = c;
    on_frame(static_cast<const DecodedFrame&>(d));
  }

  template <class OnFrame>
  void Emit(const WindowReport& w, OnFrame& on_frame) {
    DecodedFrame d;
    d.status = DecodeStatus::kOk;
    d.type = MessageType::kWindowReport;
    d.window = w;
    on_frame(static_cast<const DecodedFrame&>(d));
  }

  // An FD frame carrying a frame body without its CRC: add one, decode.
  DecodedFrame DecodeBody(const CanFrame& f, MessageType type) {
    uint8_t body[64 + kCrcBytes];
    size_t n = f.size;
    if (n >= 2) {
      const size_t k = f.data[1];
      const size_t want = type == MessageType::kStreamConfig ? ConfigFrameBytes(k) - kCrcBytes
                                                             : kWindowFixedBytes;
      if (k <= kMaxEmitters && want <= n) n = want;  // drop FD padding
    }
    for (size_t i = 0; i < n; ++i) body[i] = f.data[i];
    const uint16_t crc = Crc16(body, n);
    body[n] = static_cast<uint8_t>(crc);
    body[n + 1] = static_cast<uint8_t>(crc >> 8);
    if (type == MessageType::kWindowReport && n == kWindowFixedBytes && f.data[1] > 0) {
      // The fixed part alone: decode it as a window with zero emitters.
      const uint8_t k = body[1];
      body[1] = 0;
      const uint16_t crc0 = Crc16(body, n);
      body[n] = static_cast<uint8_t>(crc0);
      body[n + 1] = static_cast<uint8_t>(crc0 >> 8);
      DecodedFrame d = DecodeFrame(body, n + kCrcBytes);
      if (k > kMaxEmitters) d.status = DecodeStatus::kTooManyEmitters;
      d.window.num_emitters = k;
      return d;
    }
    DecodedFrame d = DecodeFrame(body, n + kCrcBytes);
    if (d.status == DecodeStatus::kOk && d.type != type) d.status = DecodeStatus::kUnknownType;
    return d;
  }

  uint32_t base_;
  StreamConfig config_{};
  uint32_t config_slots_ = 0;
  bool config_started_ = false;
  WindowReport window_{};
  uint32_t parts_ = 0, expected_ = 0, fd_slots_ = 0;
  bool window_open_ = false;
};

}  // namespace vlp::protocol
