// Frames in the firmware's order (firmware/app/receiver_app.cpp): one
// sequence counter for every message, a stream config before window 0 and
// every `config_every` windows, as candump log lines or as CAN frames.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include "vlp/protocol/can_mapping.h"

namespace vlp::test_support {

inline protocol::StreamConfig StreamConfig3() {
  protocol::StreamConfig c;
  c.sample_rate_hz = 1000000;
  c.window_samples = 1000;
  c.num_emitters = 3;
  c.emitter[0] = {1, 50000000};
  c.emitter[1] = {2, 70000000};
  c.emitter[2] = {3, 90000000};
  return c;
}

inline protocol::WindowReport Window3(uint32_t index, uint16_t sequence) {
  protocol::WindowReport r;
  r.sequence = sequence;
  r.window_index = index;
  r.num_emitters = 3;
  for (uint16_t k = 0; k < 3; ++k)
    r.emitter[k] = {static_cast<uint16_t>(k + 1), static_cast<int32_t>(1000 * index + k), -7, 256 * 100, 3000, 0};
  return r;
}

// One entry per CAN frame, with the window it belongs to (-1: a config frame).
struct WireFrame {
  protocol::CanFrame frame;
  int window = -1;
};

inline std::vector<WireFrame> FirmwareFrames(bool fd, int windows, int config_every = 16) {
  std::vector<WireFrame> wire;
  uint16_t sequence = 0;
  for (int w = 0; w < windows; ++w) {
    if (w % config_every == 0) {
      protocol::StreamConfig c = StreamConfig3();
      c.sequence = sequence++;
      protocol::EncodeCanConfig(c, fd, protocol::kDefaultCanBase,
                                [&](const protocol::CanFrame& f) { wire.push_back({f, -1}); });
    }
    protocol::EncodeCanWindow(Window3(static_cast<uint32_t>(w), sequence++), fd, protocol::kDefaultCanBase,
                              [&](const protocol::CanFrame& f) { wire.push_back({f, w}); });
  }
  return wire;
}

inline std::string CandumpLine(const protocol::CanFrame& f, bool extended = false) {
  char id[16];
  std::snprintf(id, sizeof(id), extended ? "%08X" : "%03X", f.id);
  std::string line = std::string("(0.000000) vcan0 ") + id + (f.fd ? "##0" : "#");
  for (size_t i = 0; i < f.size; ++i) {
    char b[4];
    std::snprintf(b, sizeof(b), "%02X", f.data[i]);
    line += b;
  }
  return line + "\n";
}

inline std::string CandumpLog(const std::vector<WireFrame>& wire) {
  std::string log;
  for (const WireFrame& w : wire) log += CandumpLine(w.frame);
  return log;
}

}  // namespace vlp::test_support
