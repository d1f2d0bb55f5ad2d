#include "live_test_data.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "vlp/decode/stream_decode.h"
#include "vlp/locate/impacts_file.h"
#include "vlp/locate/locate_file.h"
#include "vlp/protocol/uart_link.h"
#include "vlp/rows/impact_row_codec.h"
#include "support/temp_path.h"

namespace vlp::test_support {

calib::Calibration Site(int emitters) {
  calib::Calibration c;
  c.intrinsics = {8.0, 0.05, -0.03, 1e-3, 0.0};
  c.misalignment = {0.01, -0.005, 0.02};
  c.emitters = {{"2", {0, 0, 2950}}, {"4", {600, 600, 2950}}, {"5", {-500, 700, 2900}}};
  c.emitters.resize(static_cast<size_t>(emitters));
  c.plane_z_mm = 100.0;
  return c;
}

protocol::StreamConfig Config(int emitters) {
  protocol::StreamConfig c;
  c.sequence = 0;
  c.sample_rate_hz = 1000000;
  c.window_samples = 10000;
  c.num_emitters = static_cast<uint8_t>(emitters);
  const protocol::EmitterChannel channels[] = {{2, 50000000}, {4, 70000000}, {5, 90000000}};
  for (int k = 0; k < emitters; ++k) c.emitter[k] = channels[k];
  return c;
}

std::vector<geometry::Pose<double>> Truth(int windows) {
  std::vector<geometry::Pose<double>> poses;
  for (int i = 0; i < windows; ++i) poses.push_back({200.0 - 37.0 * i, -150.0 + 21.0 * i, 100.0, -1.2 + 0.3 * i, 0, 0});
  return poses;
}

std::vector<protocol::WindowReport> Windows(const calib::Calibration& site, int windows) {
  std::vector<protocol::WindowReport> reports;
  const std::vector<geometry::Pose<double>> truth = Truth(windows);
  for (int i = 0; i < windows; ++i) {
    protocol::WindowReport r;
    r.sequence = static_cast<uint16_t>(i + 1);
    r.window_index = static_cast<uint32_t>(i);
    r.num_emitters = static_cast<uint8_t>(site.emitters.size());
    for (size_t k = 0; k < site.emitters.size(); ++k) {
      double x = 0, y = 0;
      EXPECT_TRUE(geometry::ProjectToPsd(site.intrinsics, site.misalignment, truth[i], site.emitters[k].xyz_mm, &x, &y));
      const uint16_t id = static_cast<uint16_t>(std::stoi(site.emitters[k].id));
      r.emitter[k] = {id, static_cast<int32_t>(std::lround(x * 1e6)), static_cast<int32_t>(std::lround(y * 1e6)),
                      256 * 900, 4500, 0};
    }
    reports.push_back(r);
  }
  return reports;
}

namespace {
std::string Packet(const uint8_t* frame, size_t n) {
  uint8_t packet[protocol::kMaxUartPacketBytes];
  const size_t m = protocol::EncodeUartPacket(frame, n, packet, sizeof(packet));
  return std::string(reinterpret_cast<const char*>(packet), m);
}
}  // namespace

std::string UartPacket(const protocol::StreamConfig& config) {
  uint8_t frame[protocol::kMaxFrameBytes];
  return Packet(frame, protocol::EncodeStreamConfig(config, frame, sizeof(frame)));
}

std::string UartPacket(const protocol::WindowReport& window) {
  uint8_t frame[protocol::kMaxFrameBytes];
  return Packet(frame, protocol::EncodeWindowReport(window, frame, sizeof(frame)));
}

std::string UartPacketWithBadCrc(const protocol::WindowReport& window) {
  uint8_t frame[protocol::kMaxFrameBytes];
  const size_t n = protocol::EncodeWindowReport(window, frame, sizeof(frame));
  frame[10] ^= 0x10;
  return Packet(frame, n);
}

std::string UartStream(const protocol::StreamConfig& config, const std::vector<protocol::WindowReport>& windows) {
  std::string bytes = UartPacket(config);
  for (const auto& w : windows) bytes += UartPacket(w);
  return bytes;
}

std::string CandumpLine(const protocol::CanFrame& f) {
  char id[16];
  std::snprintf(id, sizeof(id), "%03X", f.id);
  std::string line = std::string("(1700000000.000000) can0 ") + id + (f.fd ? "##1" : "#");
  for (size_t i = 0; i < f.size; ++i) {
    char b[4];
    std::snprintf(b, sizeof(b), "%02X", f.data[i]);
    line += b;
  }
  return line + "\n";
}

std::string CandumpLog(const protocol::StreamConfig& config, const std::vector<protocol::WindowReport>& windows,
                       bool fd) {
  std::string log;
  auto add = [&](const protocol::CanFrame& f) { log += CandumpLine(f); };
  protocol::EncodeCanConfig(config, fd, protocol::kDefaultCanBase, add);
  for (const auto& w : windows) protocol::EncodeCanWindow(w, fd, protocol::kDefaultCanBase, add);
  return log;
}

std::string StripCaptureStamp(const std::string& live_csv) {
  std::istringstream in(live_csv);
  std::string out;
  for (std::string line; std::getline(in, line);) {
    for (int i = 0; i < 4; ++i) line = line.substr(0, line.rfind(','));
    out += line + "\n";
  }
  return out;
}

std::string DecodeThenLocate(const std::string& stream_path, bool candump, const calib::Calibration& site,
                             const locate::LocateOptions& options) {
  std::ifstream in(stream_path, std::ios::binary);
  std::ostringstream csv, warn;
  if (candump) decode::DecodeCandumpLog(in, stream_path, csv, warn);
  else decode::DecodeUartStream(in, stream_path, csv, warn);
  const std::string csv_path = test_support::WriteTempFile("decoded.csv", csv.str());
  std::vector<std::string> notes;
  const auto fixes = locate::LocateWindows(site, locate::GroupByWindow(rows::ReadImpactRows(csv_path)), options, &notes);
  std::ostringstream out;
  locate::WriteFixesCsv(out, fixes);
  return out.str();
}

}  // namespace vlp::test_support
