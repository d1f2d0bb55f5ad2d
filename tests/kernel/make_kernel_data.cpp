// The VM test's input (tests/kernel): a calibration of the 3-emitter test
// site and candump logs of its windows in the firmware's frame order (one
// sequence counter, a stream config every 16 windows), paced one window per
// 5 ms, classic and FD, plus the faulty variants the cases replay with
// canplayer over vcan and compare with `vlp live --candump-file`.
//
//   make_kernel_data DIR
#include <cstdio>
#include <fstream>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

#include "live_test_data.h"
#include "vlp/calib/calibration_file.h"
#include "vlp/protocol/can_mapping.h"

namespace {

using vlp::protocol::CanFrame;
namespace protocol = vlp::protocol;

constexpr int kWindows = 60;
constexpr int kConfigEvery = 16;
constexpr long kWindowMicros = 5000;

struct Line {
  long us = 0;
  std::string text;
};

std::string FrameText(const CanFrame& f, bool extended = false) {
  char id[16];
  std::snprintf(id, sizeof(id), extended ? "%08X" : "%03X", f.id);
  std::string s = std::string(id) + (f.fd ? "##0" : "#");
  for (size_t i = 0; i < f.size; ++i) {
    char b[4];
    std::snprintf(b, sizeof(b), "%02X", f.data[i]);
    s += b;
  }
  return s;
}

// Frames of `windows` windows; edit(window, frame index in window, frame, out) may change, drop or add.
using Edit = std::function<void(int, int, const CanFrame&, std::vector<std::string>&)>;

std::vector<Line> Stream(bool fd, int windows, const Edit& edit, uint16_t* next_sequence = nullptr,
                         uint32_t window_samples = 0) {
  const vlp::calib::Calibration site = vlp::test_support::Site(3);
  std::vector<protocol::WindowReport> reports = vlp::test_support::Windows(site, windows);
  std::vector<Line> lines;
  uint16_t sequence = next_sequence != nullptr ? *next_sequence : 0;
  for (int w = 0; w < windows; ++w) {
    const long us = (w + 1) * kWindowMicros;
    int index = 0;
    auto add = [&](const CanFrame& f) {
      std::vector<std::string> out;
      if (edit) edit(w, index, f, out);
      else out.push_back(FrameText(f));
      ++index;
      for (const std::string& t : out) lines.push_back({us, t});
    };
    if (w % kConfigEvery == 0) {
      protocol::StreamConfig c = vlp::test_support::Config(3);
      if (window_samples != 0) c.window_samples = window_samples;
      c.sequence = sequence++;
      protocol::EncodeCanConfig(c, fd, protocol::kDefaultCanBase, add);
    }
    reports[w].sequence = sequence++;
    protocol::EncodeCanWindow(reports[w], fd, protocol::kDefaultCanBase, add);
  }
  if (next_sequence != nullptr) *next_sequence = sequence;
  return lines;
}

void Write(const std::string& path, const std::vector<Line>& lines) {
  std::ofstream out(path);
  for (const Line& l : lines) {
    char t[32];
    std::snprintf(t, sizeof(t), "(%ld.%06ld) ", 1000 + l.us / 1000000, l.us % 1000000);
    out << t << "vcan0 " << l.text << '\n';
  }
  if (!out) throw std::runtime_error(path + ": write failed");
}

bool Is(const CanFrame& f, uint32_t offset) { return f.id == protocol::kDefaultCanBase + offset; }

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: make_kernel_data DIR\n";
    return 2;
  }
  const std::string dir = argv[1];
  try {
    vlp::calib::WriteCalibration(dir + "/calib.toml", vlp::test_support::Site(3));
    for (bool fd : {false, true}) {
      const std::string kind = fd ? "fd" : "classic";
      Write(dir + "/" + kind + ".log", Stream(fd, kWindows, nullptr));
      // Frames lost: one emitter frame of window 10, all of window 20, a frame of config 32's description.
      Write(dir + "/" + kind + "_dropped.log", Stream(fd, kWindows, [&](int w, int i, const CanFrame& f, auto& out) {
              const bool config_part = fd ? Is(f, protocol::kCanFdConfig) : Is(f, protocol::kCanConfigEmitter);
              if ((w == 10 && i == (fd ? 1 : 4)) || w == 20 || (w == 32 && config_part && (fd || f.data[0] == 1))) return;
              out.push_back(FrameText(f));
            }));
      // Window 7 sent twice.
      {
        std::vector<std::string> window7;
        Write(dir + "/" + kind + "_duplicated.log", Stream(fd, kWindows, [&](int w, int, const CanFrame& f, auto& out) {
                out.push_back(FrameText(f));
                if (w == 7) window7.push_back(FrameText(f));
                if (w == 8 && !window7.empty()) {  // before window 8's first frame
                  out.insert(out.begin(), window7.begin(), window7.end());
                  window7.clear();
                }
              }));
      }
      // Frames that are not the protocol's: extended-id copies, remote frames, unknown ids.
      Write(dir + "/" + kind + "_foreign.log", Stream(fd, kWindows, [&](int w, int i, const CanFrame& f, auto& out) {
              if (i == 0) {
                out.push_back(FrameText(f, true));            // the same id, extended
                out.push_back("110#R");                         // a remote frame of the Window id
                out.push_back(w % 2 ? "155#0102" : "7FF#00");  // unknown ids
              }
              out.push_back(FrameText(f));
            }));
      // Truncated frames (window 12's second frame 4 bytes short) and a wrong protocol version (window 30).
      Write(dir + "/" + kind + "_broken.log", Stream(fd, kWindows, [&](int w, int i, const CanFrame& f, auto& out) {
              CanFrame g = f;
              if (w == 12 && i == 1) g.size = static_cast<uint8_t>(f.size > 8 ? 20 : 4);
              if (w == 30 && fd && Is(f, protocol::kCanFdWindow)) g.data[0] = static_cast<uint8_t>(0x20 | (g.data[0] & 0x0F));
              if (w == 30 && !fd && Is(f, protocol::kCanQuality + 1)) g.data[7] ^= 0x55;  // classic: the sequence check
              out.push_back(FrameText(g));
            }));
      // Joined mid-stream: the log starts inside window 3 (after the first config).
      {
        std::vector<Line> all = Stream(fd, kWindows, nullptr);
        const size_t cut = fd ? 1 + 2 * 3 + 1 : 4 + 9 * 3 + 4;  // config, windows 0..2, part of window 3
        Write(dir + "/" + kind + "_midstream.log", std::vector<Line>(all.begin() + static_cast<long>(cut), all.end()));
      }
    }
    // A burst for the receive-queue overflow: 10 x 60 FD windows, one sequence (canplayer -t, no pacing).
    std::vector<Line> burst;
    uint16_t sequence = 0;
    for (int i = 0; i < 10; ++i) {
      const std::vector<Line> part = Stream(true, kWindows, nullptr, &sequence);
      burst.insert(burst.end(), part.begin(), part.end());
    }
    Write(dir + "/burst.log", burst);
    // The capture-stamp case: 30 windows of 100 ms (TCG's scheduling jitter is well under a window).
    Write(dir + "/stamp.log", Stream(false, 30, nullptr, nullptr, 100000));
  } catch (const std::exception& e) {
    std::cerr << "make_kernel_data: " << e.what() << '\n';
    return 2;
  }
  return 0;
}
