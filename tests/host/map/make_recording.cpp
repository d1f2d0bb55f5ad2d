// A recorded run for the live-map tests: `map_recording OUT_DIR [WINDOWS]`
// writes OUT_DIR/calib.toml (3 emitters, tests/host/live's site), and the
// firmware's frames of WINDOWS windows (default 40) of a receiver driving a
// circle, as a candump log (run.candump) and a UART byte stream (run.bin).
// The impact points are the projections of the poses plus a few um of
// deterministic noise; window 9 has an emitter flagged low_signal, window
// 13 an overrun, window 21 every emitter flagged (no fix), and window 30's
// frame is missing (a sequence gap).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>

#include "../live/live_test_data.h"
#include "vlp/geometry/receiver_model.h"
#include "vlp/receiver/measurement.h"

namespace {

void Write(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out << bytes;
  if (!out.flush()) {
    std::cerr << "map_recording: " << path << ": write failed\n";
    std::exit(1);
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3) {
    std::cerr << "usage: map_recording OUT_DIR [WINDOWS]\n";
    return 2;
  }
  const std::string dir = argv[1];
  const int windows = argc == 3 ? std::atoi(argv[2]) : 40;
  using namespace vlp;
  const calib::Calibration site = test_support::Site(3);
  calib::WriteCalibration(dir + "/calib.toml", site);
  uint32_t seed = 12345;
  auto noise_nm = [&seed] {  // uniform in [-3000, 3000] nm
    seed = seed * 1664525u + 1013904223u;
    return static_cast<int32_t>(seed >> 8) % 3001 * ((seed & 1) ? 1 : -1);
  };
  std::vector<protocol::WindowReport> reports;
  uint16_t sequence = 1;
  for (int i = 0; i < windows; ++i, ++sequence) {
    if (i == 30) continue;  // lost on the link: its sequence number is skipped
    const double a = 2 * M_PI * i / windows;
    const geometry::Pose<double> pose{50 + 600 * std::cos(a), 250 + 450 * std::sin(a), site.plane_z_mm,
                                      a + M_PI / 2, 0, 0};
    protocol::WindowReport r;
    r.sequence = sequence;
    r.window_index = static_cast<uint32_t>(i);
    r.num_emitters = static_cast<uint8_t>(site.emitters.size());
    if (i >= 13) r.overruns_total = 1;
    if (i == 13) r.missing_samples = 64;
    for (size_t k = 0; k < site.emitters.size(); ++k) {
      double x = 0, y = 0;
      if (!geometry::ProjectToPsd(site.intrinsics, site.misalignment, pose, site.emitters[k].xyz_mm, &x, &y)) {
        std::cerr << "map_recording: window " << i << ": emitter not visible\n";
        return 1;
      }
      const uint16_t id = static_cast<uint16_t>(std::stoi(site.emitters[k].id));
      uint16_t flags = 0;
      if ((i == 9 && k == 1) || i == 21) flags = kFlagLowSignal;
      if (i == 13) flags |= kFlagOverrun;
      const int16_t snr_cb = static_cast<int16_t>(flags ? 450 : 3800 + 40 * static_cast<int>(k) + (i % 7) * 15);
      const uint32_t amplitude_q8 = static_cast<uint32_t>(256 * (900 - 5 * (i % 60)));
      r.emitter[k] = {id, static_cast<int32_t>(std::lround(x * 1e6)) + noise_nm(),
                      static_cast<int32_t>(std::lround(y * 1e6)) + noise_nm(), amplitude_q8, snr_cb, flags};
    }
    if (i == 13) r.emitter[0].flags = 0, r.emitter[1].flags = 0;  // the overrun spared two emitters' rows
    reports.push_back(r);
  }
  const protocol::StreamConfig config = test_support::Config(3);
  Write(dir + "/run.candump", test_support::CandumpLog(config, reports, true));
  Write(dir + "/run.bin", test_support::UartStream(config, reports));
  std::cout << reports.size() << "\n";
  return 0;
}
