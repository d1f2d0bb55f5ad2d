// `vlp live` hands the frames' integer rows to locate in memory; `vlp replay
// | vlp locate` goes through the impact CSV. On the bundled golden capture,
// run through the host-board firmware (UART bytes and a candump log), both
// give the same fixes, byte for byte.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "live_test_data.h"
#include "support/run_command.h"

namespace vlp::live {
namespace {

const std::string kData = VLP_REPLAY_DATA_DIR;
// tests/data/replay/golden_3emitters.toml as the firmware's config words.
const std::string kGoldenWords =
    "fs=1000000 window=1000 taper=0 adc_bits=12 psd_mm=9.0 emitter=1:50000 emitter=2:70000 emitter=3:90000 "
    "dma_rate_percent=100";

std::string Read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

int RunShell(const std::string& command, std::string* err = nullptr) {
  std::string out;
  return test_support::RunCommand(command, &out, err);
}

class LiveEqualsReplayLocate : public ::testing::TestWithParam<const char*> {};

TEST_P(LiveEqualsReplayLocate, SameFixesBitForBit) {
  const std::string method = GetParam();
  const std::string dir = test_support::TempPath(method + "_");
  // The golden capture's emitters 1..3 at the test site's positions.
  calib::Calibration site = test_support::Site(3);
  for (size_t k = 0; k < site.emitters.size(); ++k) site.emitters[k].id = std::to_string(k + 1);
  // The test site is not the capture's geometry (residuals of millimetres:
  // with 2 um impacts every window would rightly be inconsistent); this test
  // is of the bytes, so the impacts' sigma (no PSD size: calib.toml's) is wide.
  site.impact_sigma_mm = 10.0;
  const std::string calib = dir + "calib.toml";
  calib::WriteCalibration(calib, site);
  std::string toml = Read(kData + "/golden_3emitters.toml");
  toml.replace(toml.find("method = \"iq\""), 13, "method = \"" + method + "\"");
  std::ofstream(dir + "receiver.toml") << toml;
  const std::string capture = kData + "/golden_3emitters.wav";
  std::string err;
  ASSERT_EQ(RunShell(std::string(VLP_FIRMWARE_HOST) + " capture=" + capture + " out=" + dir + "uart.bin can=fd method=" +
                    method + " " + kGoldenWords,
                &err),
            0)
      << err;
  const std::string vlp = VLP_EXE;
  ASSERT_EQ(RunShell(vlp + " replay " + capture + " --config " + dir + "receiver.toml --out " + dir + "impacts.csv", &err), 0)
      << err;
  ASSERT_EQ(RunShell(vlp + " locate " + dir + "impacts.csv --calib " + calib + " --level --out " + dir + "located.csv", &err),
            0)
      << err;
  const std::string located = Read(dir + "located.csv");
  // A test of fixes, not of failures: some window located.
  EXPECT_TRUE(located.find(",ok,") != std::string::npos || located.find(",excluded:") != std::string::npos) << located;
  for (const std::string input : {"--uart-file " + dir + "uart.bin", "--candump-file " + dir + "uart.bin.candump"}) {
    ASSERT_EQ(RunShell(vlp + " live " + input + " --calib " + calib + " --level --out " + dir + "live.csv", &err), 0) << err;
    // The same windows: the firmware's DMA moves whole 512-frame blocks, 39
    // of them (19968 frames) fit the capture, so its last window is 18 and
    // replay's (20000 frames used of 20437) is 19.
    const std::string live = test_support::StripCaptureStamp(Read(dir + "live.csv"));
    ASSERT_GT(live.size(), 200u);
    EXPECT_EQ(located.substr(0, live.size()), live) << input;
    EXPECT_EQ(located.substr(live.size()).rfind("19,", 0), 0u) << input;
    EXPECT_EQ(std::count(located.begin() + static_cast<long>(live.size()), located.end(), '\n'), 1) << input;
  }
}

INSTANTIATE_TEST_SUITE_P(FixedPointMethods, LiveEqualsReplayLocate, ::testing::Values("iq", "goertzel"));

// Every status (issue 11 item 7): `vlp live` prints the lines `vlp decode |
// vlp locate` prints, counts each status in its summary, and fails (exit 2,
// the same reason) exactly when locate does: no window ok or excluded.
TEST(LiveEqualsLocate, StatusesAndExitCodesAreLocates) {
  const calib::Calibration site = test_support::Site(3);
  const std::string dir = test_support::TempPath("statuses_");
  const std::string calib = dir + "calib.toml";
  calib::WriteCalibration(calib, site);
  std::vector<protocol::WindowReport> windows = test_support::Windows(site, 5);
  // Emitter 4 1 mm off towards emitter 2's impact: the pairs left with it
  // ({2, 4}, {4, 5}) see it (a shift across a pair's baseline is a rotation
  // to it), {2, 5} passes: excluded:4.
  protocol::EmitterReport& e2 = windows[2].emitter[0];
  protocol::EmitterReport& e4 = windows[2].emitter[1];
  const double dx = e2.x_nm - e4.x_nm, dy = e2.y_nm - e4.y_nm, d = std::hypot(dx, dy);
  e4.x_nm += static_cast<int32_t>(std::lround(1e6 * dx / d));
  e4.y_nm += static_cast<int32_t>(std::lround(1e6 * dy / d));
  windows[3].emitter[1].x_nm += 1000000;  // two of three off: inconsistent
  windows[3].emitter[2].y_nm -= 700000;
  windows[4].emitter[1].flags = windows[4].emitter[2].flags = 2;  // one emitter left, no yaw: no_fix
  const std::string vlp = VLP_EXE;
  const auto run = [&](const std::vector<protocol::WindowReport>& w, const std::string& name, std::string* live,
                       std::string* located, std::string* live_err, std::string* locate_err, int* live_rc,
                       int* locate_rc) {
    const std::string uart = test_support::WriteTemp(name + ".bin", test_support::UartStream(test_support::Config(3), w));
    std::string err;
    ASSERT_EQ(RunShell(vlp + " decode " + uart + " --out " + dir + name + "_decoded.csv", &err), 0) << err;
    std::remove((dir + name + "_live.csv").c_str());
    *live_rc = RunShell(vlp + " live --uart-file " + uart + " --calib " + calib + " --level --out " + dir + name +
                            "_live.csv",
                        live_err);
    *locate_rc = RunShell(vlp + " locate " + dir + name + "_decoded.csv --calib " + calib + " --level --out " + dir +
                              name + "_located.csv",
                          locate_err);
    *live = test_support::StripCaptureStamp(Read(dir + name + "_live.csv"));
    *located = Read(dir + name + "_located.csv");
  };
  std::string live, located, live_err, locate_err;
  int live_rc = -1, locate_rc = -1;
  run(windows, "mixed", &live, &located, &live_err, &locate_err, &live_rc, &locate_rc);
  EXPECT_EQ(live_rc, 0) << live_err;
  EXPECT_EQ(locate_rc, 0) << locate_err;
  EXPECT_EQ(live, located);
  for (const char* status : {",ok,", ",excluded:4,", ",inconsistent,", ",no_fix,"})
    EXPECT_NE(located.find(status), std::string::npos) << status << "\n" << located;
  EXPECT_EQ(located.find("nan"), std::string::npos) << located;
  EXPECT_NE(live_err.find("5 windows (3 located, 2 without a fix), statuses: 2 ok, 1 excluded, 1 inconsistent, "
                          "1 no_fix;"),
            std::string::npos)
      << live_err;
  EXPECT_NE(locate_err.find("2 of 5 windows without a fix"), std::string::npos) << locate_err;
  // No window located (inconsistent or no_fix only): both exit 2 naming the first window's reason.
  const std::vector<protocol::WindowReport> bad = {windows[3], windows[4]};
  run(bad, "bad", &live, &located, &live_err, &locate_err, &live_rc, &locate_rc);
  EXPECT_EQ(live_rc, 2) << live_err;
  EXPECT_EQ(locate_rc, 2) << locate_err;
  const std::string reason = "no window could be located (window 3: inconsistent: chi2 ";
  EXPECT_NE(live_err.find(reason), std::string::npos) << live_err;
  EXPECT_NE(locate_err.find(reason), std::string::npos) << locate_err;
  EXPECT_EQ(live_err.substr(live_err.find(reason)), locate_err.substr(locate_err.find(reason)));
  EXPECT_EQ(located, "");  // locate writes nothing; live keeps the lines it streamed
  EXPECT_EQ(std::count(live.begin(), live.end(), '\n'), 3) << live;
}

}  // namespace
}  // namespace vlp::live
