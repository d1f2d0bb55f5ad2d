// CAN transport (firmware/can/vlp.dbc describes every frame). 11-bit IDs
// from a base (default 0x100); all fields little-endian ("Intel").
//
// Classic CAN, 8-byte frames, per window: Window, Counters, Samples, then
// per emitter slot k a Position (base+0x20+k) and a Quality (base+0x30+k)
// frame. The stream description is Config plus one ConfigEmitter per slot
// (no sequence number: DecodedFrame::numbered is false). The emitter id of
// slot k comes from ConfigEmitter k of the last complete description, so a
// description that lost a frame (reported truncated) leaves the previous
// one in force.
//
// CAN FD: FdConfig (the config frame body, <= 62 bytes), FdWindow (the
// window frame's fixed 24 bytes) and FdEmitters (up to 3 emitter records of
// 18 bytes after a 4-byte header: sequence u16, first slot u8, count u8).
// FdConfig and FdEmitters are always sent 64 bytes long, zero-padded: a DBC
// message has one length, and DBC clients (cantools, bus analysers) check
// it; the padding costs at most 40 bytes per window (a last FdEmitters
// frame with one record). The CAN CRC guards every frame, so no CRC-16 is
// added.
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "vlp/protocol/byte_io.h"
#include "vlp/protocol/emitter_record.h"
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
// The lengths firmware/can/vlp.dbc declares for the FD messages.
inline constexpr uint8_t kCanFdConfigBytes = 64;
inline constexpr uint8_t kCanFdWindowBytes = 24;
inline constexpr uint8_t kCanFdEmittersBytes = 64;
static_assert(ConfigFrameBytes(kMaxEmitters) - kCrcBytes <= kCanFdConfigBytes, "FdConfig holds 8 emitters");
static_assert(kWindowFixedBytes == kCanFdWindowBytes, "FdWindow is the window frame's fixed part");
static_assert(4 + kWindowEmitterBytes * kFdEmittersPerFrame <= kCanFdEmittersBytes, "FdEmitters holds 3 records");

struct CanFrame {
  uint32_t id = 0;
  uint8_t size = 0;   // data bytes (classic <= 8, FD <= 64)
  bool fd = false;
  uint8_t data[64] = {};
};

namespace detail {
// One frame of `size` data bytes (zero-padded) holding what put(ByteWriter&) writes.
template <class Put, class Send>
void SendCanFrame(uint32_t id, uint8_t size, bool fd, Put&& put, Send& send) {
  CanFrame f;
  ByteWriter w(f.data, size);
  put(w);
  f.id = id;
  f.size = size;
  f.fd = fd;
  send(static_cast<const CanFrame&>(f));
}
}  // namespace detail

// send(const CanFrame&) once per frame, in order.
template <class Send>
void EncodeCanConfig(const StreamConfig& c, bool fd, uint32_t base, Send&& send) {
  if (fd) {
    detail::SendCanFrame(base + kCanFdConfig, kCanFdConfigBytes, true,
                         [&](ByteWriter& w) { PutStreamConfigBody(w, c); }, send);
    return;
  }
  detail::SendCanFrame(base + kCanConfig, 8, false, [&](ByteWriter& w) {
    w.U32(c.sample_rate_hz);
    w.U32(c.window_samples);
  }, send);
  const uint8_t k = detail::ClampedEmitterCount(c.num_emitters);
  for (uint8_t s = 0; s < k; ++s) {
    detail::SendCanFrame(base + kCanConfigEmitter, 8, false, [&](ByteWriter& w) {
      w.U8(s);
      w.U8(static_cast<uint8_t>(k | static_cast<uint8_t>(c.method) << 4));
      PutEmitterRecord(w, c.emitter[s]);
    }, send);
  }
}

template <class Send>
void EncodeCanWindow(const WindowReport& r, bool fd, uint32_t base, Send&& send) {
  const uint8_t k = detail::ClampedEmitterCount(r.num_emitters);
  if (fd) {
    detail::SendCanFrame(base + kCanFdWindow, kCanFdWindowBytes, true,
                         [&](ByteWriter& w) { PutWindowReportFixedPart(w, r); }, send);
    for (uint8_t first = 0; first < k; first += kFdEmittersPerFrame) {
      const size_t left = static_cast<size_t>(k - first);
      const uint8_t count = static_cast<uint8_t>(left < kFdEmittersPerFrame ? left : kFdEmittersPerFrame);
      detail::SendCanFrame(base + kCanFdEmitters, kCanFdEmittersBytes, true, [&](ByteWriter& w) {
        w.U16(r.sequence);
        w.U8(first);
        w.U8(count);
        for (uint8_t i = 0; i < count; ++i) PutEmitterRecord(w, r.emitter[first + i]);
      }, send);
    }
    return;
  }
  detail::SendCanFrame(base + kCanWindow, 8, false, [&](ByteWriter& w) {
    w.U32(r.window_index);
    w.U16(r.sequence);
    w.U8(k);
    w.U8(0);
  }, send);
  // The counters: two classic frames of two u32 each.
  auto send_words = [&](uint32_t id, uint32_t a, uint32_t b) {
    detail::SendCanFrame(id, 8, false, [&](ByteWriter& w) {
      w.U32(a);
      w.U32(b);
    }, send);
  };
  send_words(base + kCanCounters, r.overruns_total, r.dropped_frames);
  send_words(base + kCanSamples, r.clipped_samples, r.missing_samples);
  for (uint8_t s = 0; s < k; ++s) {
    const EmitterReport& e = r.emitter[s];
    detail::SendCanFrame(base + kCanPosition + s, 8, false, [&](ByteWriter& w) {
      w.I32(e.x_nm);
      w.I32(e.y_nm);
    }, send);
    detail::SendCanFrame(base + kCanQuality + s, 8, false, [&](ByteWriter& w) {
      w.U32(e.amplitude_q8);
      w.I16(e.snr_cb);
      w.U8(static_cast<uint8_t>(e.flags));
      w.U8(static_cast<uint8_t>(r.sequence));
    }, send);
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
    if (off == kCanConfig) {
      OnConfig(f, on_frame);
    } else if (off == kCanConfigEmitter) {
      OnConfigEmitter(f, on_frame);
    } else if (off == kCanFdConfig) {
      OnFdConfig(f, on_frame);
    } else if (off == kCanWindow) {
      OnWindow(f, on_frame);
    } else if (off == kCanCounters || off == kCanSamples) {
      OnCounters(f, off == kCanCounters, on_frame);
    } else if (off >= kCanPosition && off < kCanPosition + kMaxEmitters) {
      OnPosition(f, off - kCanPosition, on_frame);
    } else if (off >= kCanQuality && off < kCanQuality + kMaxEmitters) {
      OnQuality(f, off - kCanQuality, on_frame);
    } else if (off == kCanFdWindow) {
      OnFdWindow(f, on_frame);
    } else if (off == kCanFdEmitters) {
      OnFdEmitters(f, on_frame);
    }
  }

  // A window or description still waiting for frames at the end of the log is truncated.
  template <class OnFrame>
  void Finish(OnFrame&& on_frame) {
    AbandonConfig(on_frame);
    AbandonWindow(on_frame);
  }

 private:
  enum : uint32_t { kHaveHeader = 1, kHaveCounters = 2, kHaveSamples = 4 };

  // Config: starts a classic description (sample rate, window length).
  template <class OnFrame>
  void OnConfig(const CanFrame& f, OnFrame& on_frame) {
    if (!Need(f, 8, MessageType::kStreamConfig, on_frame)) return;
    AbandonConfig(on_frame);
    ByteReader r(f.data, f.size);
    pending_ = StreamConfig{};
    pending_.sample_rate_hz = r.U32();
    pending_.window_samples = r.U32();
    config_slots_ = 0;
    config_started_ = true;
    orphan_reported_ = false;
  }

  // ConfigEmitter: one slot of the classic description; the last completes it.
  template <class OnFrame>
  void OnConfigEmitter(const CanFrame& f, OnFrame& on_frame) {
    if (!Need(f, 8, MessageType::kStreamConfig, on_frame)) return;
    if (!config_started_) {
      // Its Config frame was lost: one report per description, not per slot
      // (silent before any description: a link joined mid-stream).
      if (!orphan_reported_) Report(DecodeStatus::kTruncated, MessageType::kStreamConfig, on_frame);
      orphan_reported_ = true;
      return;
    }
    ByteReader r(f.data, f.size);
    const uint8_t slot = r.U8();
    const uint8_t km = r.U8();
    const uint8_t k = km & 0x0F, method = km >> 4;
    if (slot >= kMaxEmitters || k > kMaxEmitters || slot >= k || method > 1 ||
        (config_slots_ != 0 && k != pending_.num_emitters)) {
      config_started_ = false;
      orphan_reported_ = true;
      Report(DecodeStatus::kBadField, MessageType::kStreamConfig, on_frame);
      return;
    }
    pending_.num_emitters = k;
    pending_.method = static_cast<Method>(method);
    pending_.emitter[slot] = GetEmitterChannel(r);
    config_slots_ |= 1u << slot;
    if (config_slots_ == (1u << k) - 1) {
      config_started_ = false;
      orphan_reported_ = false;
      if (pending_.sample_rate_hz == 0 || pending_.window_samples == 0)
        Report(DecodeStatus::kBadField, MessageType::kStreamConfig, on_frame);
      else
        Complete(pending_, false, on_frame);
    }
  }

  // FdConfig: the config frame's body, zero-padded to the DBC's length.
  template <class OnFrame>
  void OnFdConfig(const CanFrame& f, OnFrame& on_frame) {
    size_t n = f.size;
    if (n >= 2 && f.data[1] <= kMaxEmitters && ConfigFrameBytes(f.data[1]) - kCrcBytes < n)
      n = ConfigFrameBytes(f.data[1]) - kCrcBytes;  // drop the padding
    DecodedFrame d = DecodeBody(f.data, n);
    if (d.status == DecodeStatus::kOk && d.type != MessageType::kStreamConfig) d.status = DecodeStatus::kUnknownType;
    if (d.status == DecodeStatus::kOk) Complete(d.config, true, on_frame);
    else on_frame(static_cast<const DecodedFrame&>(d));
  }

  // Window: opens a classic window; its emitter count says which frames follow.
  template <class OnFrame>
  void OnWindow(const CanFrame& f, OnFrame& on_frame) {
    if (!Need(f, 8, MessageType::kWindowReport, on_frame)) return;
    AbandonConfig(on_frame);
    AbandonWindow(on_frame);
    ByteReader r(f.data, f.size);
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
  }

  // Counters (overruns, dropped frames) or Samples (clipped, missing).
  template <class OnFrame>
  void OnCounters(const CanFrame& f, bool counters, OnFrame& on_frame) {
    if (!Need(f, 8, MessageType::kWindowReport, on_frame) || !window_open_) return;
    ByteReader r(f.data, f.size);
    if (counters) {
      window_.overruns_total = r.U32();
      window_.dropped_frames = r.U32();
      parts_ |= kHaveCounters;
    } else {
      window_.clipped_samples = r.U32();
      window_.missing_samples = r.U32();
      parts_ |= kHaveSamples;
    }
  }

  // Position of slot s: its impact point.
  template <class OnFrame>
  void OnPosition(const CanFrame& f, uint32_t s, OnFrame& on_frame) {
    if (!Need(f, 8, MessageType::kWindowReport, on_frame) || !window_open_) return;
    ByteReader r(f.data, f.size);
    window_.emitter[s].x_nm = r.I32();
    window_.emitter[s].y_nm = r.I32();
    parts_ |= 1u << (3 + s);
  }

  // Quality of slot s: amplitude, SNR, flags and the window's sequence (low byte).
  template <class OnFrame>
  void OnQuality(const CanFrame& f, uint32_t s, OnFrame& on_frame) {
    if (!Need(f, 8, MessageType::kWindowReport, on_frame) || !window_open_) return;
    ByteReader r(f.data, f.size);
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
  }

  // FdWindow: the window frame's fixed part; FdEmitters frames bring the records.
  template <class OnFrame>
  void OnFdWindow(const CanFrame& f, OnFrame& on_frame) {
    AbandonWindow(on_frame);
    size_t n = f.size;
    if (n > kWindowFixedBytes && f.data[1] <= kMaxEmitters) n = kWindowFixedBytes;  // drop any padding
    DecodedFrame d = DecodeBody(f.data, n, WindowBody::kFixedPartOnly);
    if (d.status == DecodeStatus::kOk && d.type != MessageType::kWindowReport) d.status = DecodeStatus::kUnknownType;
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
  }

  // FdEmitters: up to kFdEmittersPerFrame records of the open FD window.
  template <class OnFrame>
  void OnFdEmitters(const CanFrame& f, OnFrame& on_frame) {
    if (!window_open_ || f.size < 4) return;
    ByteReader r(f.data, f.size);
    const uint16_t seq = r.U16();
    const uint8_t first = r.U8(), count = r.U8();
    if (seq != window_.sequence || first + count > window_.num_emitters || count == 0 ||
        count > kFdEmittersPerFrame || r.remaining() < kWindowEmitterBytes * count) {
      Report(DecodeStatus::kBadField, MessageType::kWindowReport, on_frame);
      window_open_ = false;
      return;
    }
    for (uint8_t i = 0; i < count; ++i) {
      window_.emitter[first + i] = GetEmitterReport(r);
      fd_slots_ |= 1u << (first + i);
    }
    if (fd_slots_ == (1u << window_.num_emitters) - 1) {
      window_open_ = false;
      Emit(window_, on_frame);
    }
  }

  template <class OnFrame>
  bool Need(const CanFrame& f, size_t n, MessageType t, OnFrame& on_frame) {
    if (f.size >= n) return true;
    Report(DecodeStatus::kTruncated, t, on_frame);
    return false;
  }

  // A classic description cut short (a ConfigEmitter lost) is reported once.
  template <class OnFrame>
  void AbandonConfig(OnFrame& on_frame) {
    if (!config_started_) return;
    config_started_ = false;
    orphan_reported_ = false;
    Report(DecodeStatus::kTruncated, MessageType::kStreamConfig, on_frame);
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
  void Complete(const StreamConfig& c, bool numbered, OnFrame& on_frame) {
    config_ = c;
    DecodedFrame d;
    d.status = DecodeStatus::kOk;
    d.type = MessageType::kStreamConfig;
    d.numbered = numbered;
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

  uint32_t base_;
  StreamConfig config_{};   // the last complete description: windows take their emitter ids from it
  StreamConfig pending_{};  // the classic description being assembled
  uint32_t config_slots_ = 0;
  bool config_started_ = false;
  bool orphan_reported_ = true;  // orphan ConfigEmitter frames are ignored silently
  WindowReport window_{};
  uint32_t parts_ = 0, expected_ = 0, fd_slots_ = 0;
  bool window_open_ = false;
};

}  // namespace vlp::protocol
