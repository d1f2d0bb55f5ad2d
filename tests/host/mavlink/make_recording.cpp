// Writes the recorded run mavlink_live_test.py feeds to `vlp live`: a
// 3-emitter calib.toml and a candump log (classic CAN) of a stream config and
// WINDOWS window reports of known, slightly tilted poses, each window's frames
// stamped 0.1 s after the previous one's (so every window has its own capture
// time); window NO_FIX has every emitter flagged, so it has no position.
//   make_mavlink_recording OUT_DIR WINDOWS NO_FIX
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>

#include "live_test_data.h"  // tests/host/live
#include "vlp/geometry/receiver_model.h"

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
  for (int i = 0; i < windows; ++i) {
    const geometry::Pose<double> pose{150.0 - 41.0 * i, -120.0 + 23.0 * i, 100.0 + 7.0 * i, -2.9 + 0.55 * i,
                                      0.02 - 0.006 * i, -0.015 + 0.004 * i};
    protocol::WindowReport r;
    r.sequence = static_cast<uint16_t>(i + 1);
    r.window_index = static_cast<uint32_t>(i);
    r.num_emitters = static_cast<uint8_t>(site.emitters.size());
    for (size_t k = 0; k < site.emitters.size(); ++k) {
      double x = 0, y = 0;
      if (!geometry::ProjectToPsd(site.intrinsics, site.misalignment, pose, site.emitters[k].xyz_mm, &x, &y)) {
        std::cerr << "make_mavlink_recording: window " << i << ": emitter " << site.emitters[k].id << " not seen\n";
        return 1;
      }
      const uint16_t id = static_cast<uint16_t>(std::stoi(site.emitters[k].id));
      r.emitter[k] = {id, static_cast<int32_t>(std::lround(x * 1e6)), static_cast<int32_t>(std::lround(y * 1e6)),
                      256 * 900, 4500, static_cast<uint16_t>(i == no_fix ? 1 : 0)};
    }
    const double t = t0 + 0.1 * (i + 1);
    protocol::EncodeCanWindow(r, false, protocol::kDefaultCanBase,
                              [&](const protocol::CanFrame& f) { log << Stamped(test_support::CandumpLine(f), t); });
  }
  log.close();
  if (!log) {
    std::cerr << "make_mavlink_recording: " << dir << "/run.log: write failed\n";
    return 1;
  }
  return 0;
}
