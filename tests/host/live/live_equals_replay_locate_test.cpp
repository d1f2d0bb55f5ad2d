// `vlp live` hands the frames' integer rows to locate in memory; `vlp replay
// | vlp locate` goes through the impact CSV. On the bundled golden capture,
// run through the host-board firmware (UART bytes and a candump log), both
// give the same fixes, byte for byte.
#include <gtest/gtest.h>

#include <algorithm>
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
  EXPECT_NE(located.find(",ok\n"), std::string::npos) << located;  // a test of fixes, not of failures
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

}  // namespace
}  // namespace vlp::live
