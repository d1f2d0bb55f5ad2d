// Writes the recorded run mavlink_live_test.py feeds to `vlp live`: a
// 3-emitter calib.toml and a candump log (classic CAN) of a stream config and
// WINDOWS window reports of the live tests' known poses (live_test_data.h), each window's frames
// stamped 0.1 s after the previous one's (so every window has its own capture
// time); window NO_FIX has every emitter flagged, so it has no position.
//   make_mavlink_recording OUT_DIR WINDOWS NO_FIX
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "live_test_data.h"  // tests/host/live

namespace {

using namespace vlp;

std::string Stamped(std::string line, double t) {
  char stamp[32];
  std::snprintf(stamp, sizeof(stamp), "(%.6f)", t);
  return stamp + line.substr(line.find(')') + 1);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: make_mavlink_recording OUT_DIR WINDOWS NO_FIX\n";
    return 2;
  }
  const std::string dir = argv[1];
  const int windows = std::stoi(argv[2]), no_fix = std::stoi(argv[3]);
  const calib::Calibration site = test_support::Site(3);
  calib::WriteCalibration(dir + "/calib.toml", site);
  const protocol::StreamConfig config = test_support::Config(3);
  const double t0 = 1700000000.0;
  std::ofstream log(dir + "/run.log");
  protocol::EncodeCanConfig(config, false, protocol::kDefaultCanBase,
                            [&](const protocol::CanFrame& f) { log << Stamped(test_support::CandumpLine(f), t0); });
  std::vector<protocol::WindowReport> reports = test_support::Windows(site, windows);
  for (int i = 0; i < windows; ++i) {
    if (i == no_fix)
      for (size_t k = 0; k < reports[i].num_emitters; ++k) reports[i].emitter[k].flags = 1;
    const double t = t0 + 0.1 * (i + 1);
    protocol::EncodeCanWindow(reports[i], false, protocol::kDefaultCanBase,
                              [&](const protocol::CanFrame& f) { log << Stamped(test_support::CandumpLine(f), t); });
  }
  log.close();
  if (!log) {
    std::cerr << "make_mavlink_recording: " << dir << "/run.log: write failed\n";
    return 1;
  }
  return 0;
}
