// `vlp simulate` -> `vlp replay`: the replayed impact points match the truth
// within the noise (80 dBHz, 10000-sample windows: a few um).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>
#include "support/run_command.h"
#include "support/temp_path.h"
#include "vlp/common/error.h"
#include "vlp/sim/scenario.h"

namespace {

std::vector<std::map<std::string, std::string>> ReadCsv(const std::string& path) {
  std::ifstream f(path);
  std::string line;
  std::vector<std::string> header;
  std::vector<std::map<std::string, std::string>> rows;
  auto split = [](const std::string& l) {
    std::vector<std::string> out;
    std::stringstream ss(l);
    std::string c;
    while (std::getline(ss, c, ',')) out.push_back(c);
    return out;
  };
  if (!std::getline(f, line)) return rows;
  header = split(line);
  while (std::getline(f, line)) {
    const auto cells = split(line);
    std::map<std::string, std::string> row;
    for (size_t i = 0; i < header.size() && i < cells.size(); ++i) row[header[i]] = cells[i];
    rows.push_back(row);
  }
  return rows;
}

TEST(SimulateReplayTest, ReplayRecoversTheTruth) {
  const std::string dir = vlp::test_support::TempPath("vlp_round_trip");
  const std::string scenario = dir + ".toml";
  std::ofstream(scenario) << R"(
sample_rate_hz = 1000000
window_samples = 10000
[adc]
bits = 12
full_scale_ua = 4.0
[ambient]
dc_ua = 0.4
flicker_depth = 0.1
[noise]
snr_dbhz = 80
[[emitter]]
id = 1
position_mm = [-500.0, -500.0, 3000.0]
frequency_hz = 50000
[[emitter]]
id = 2
position_mm = [500.0, -500.0, 3000.0]
frequency_hz = 70000
[[emitter]]
id = 3
position_mm = [500.0, 500.0, 3000.0]
frequency_hz = 90000
[[pose]]
position_mm = [0.0, 0.0, 0.0]
windows = 2
[[pose]]
position_mm = [300.0, -200.0, 0.0]
yaw_deg = 30
windows = 2
)";
  const std::string exe = VLP_EXE;
  ASSERT_EQ(std::system((exe + " simulate " + scenario + " --out-dir " + dir + " > /dev/null").c_str()), 0);
  ASSERT_EQ(std::system((exe + " replay " + dir + "/capture.wav --config " + dir + "/receiver.toml --out " + dir +
                         "/replay.csv").c_str()),
            0);
  const auto truth = ReadCsv(dir + "/truth.csv");
  const auto replay = ReadCsv(dir + "/replay.csv");
  ASSERT_EQ(truth.size(), 12u);
  ASSERT_EQ(replay.size(), truth.size());
  for (const auto& t : truth) {
    bool found = false;
    for (const auto& r : replay) {
      if (r.at("window") != t.at("window") || r.at("emitter") != t.at("emitter")) continue;
      found = true;
      const double dx = std::stod(r.at("x_mm")) - std::stod(t.at("true_x_mm"));
      const double dy = std::stod(r.at("y_mm")) - std::stod(t.at("true_y_mm"));
      EXPECT_LT(std::hypot(dx, dy), 0.02) << "window " << t.at("window") << " emitter " << t.at("emitter");
    }
    EXPECT_TRUE(found);
  }
}

// Replays dir's capture with its receiver.toml into dir/replay.csv; each
// truth row's impact point is within tolerance_mm of the replayed one.
void ExpectReplayWithin(const std::string& dir, double tolerance_mm, size_t expected_rows) {
  const std::string exe = VLP_EXE;
  std::string err;
  ASSERT_EQ(vlp::test_support::RunCommand(exe + " replay " + dir + "/capture.wav --config " + dir +
                                              "/receiver.toml --out " + dir + "/replay.csv",
                                          nullptr, &err),
            0)
      << err;
  const auto truth = ReadCsv(dir + "/truth.csv");
  const auto replay = ReadCsv(dir + "/replay.csv");
  ASSERT_EQ(truth.size(), expected_rows);
  ASSERT_EQ(replay.size(), truth.size());
  for (const auto& t : truth) {
    bool found = false;
    for (const auto& r : replay) {
      if (r.at("window") != t.at("window") || r.at("emitter") != t.at("emitter")) continue;
      found = true;
      const double dx = std::stod(r.at("x_mm")) - std::stod(t.at("true_x_mm"));
      const double dy = std::stod(r.at("y_mm")) - std::stod(t.at("true_y_mm"));
      EXPECT_LT(std::hypot(dx, dy), tolerance_mm) << dir << " window " << t.at("window") << " emitter "
                                                  << t.at("emitter");
    }
    EXPECT_TRUE(found);
  }
}

// A Kasami scenario's receiver.toml (method "cdma" with its codes) replays:
// three codes on one chip rate, told apart by correlation and PIC, at two
// poses; windows of one code period (10230 samples) at 80 dBHz put each
// point within 0.03 mm of the truth (measured: 0.011 at most), unclipped.
TEST(SimulateReplayTest, KasamiScenarioReplaysToTheTruth) {
  const std::string dir = vlp::test_support::TempPath("vlp_round_trip_kasami");
  const std::string scenario = dir + ".toml";
  std::ofstream(scenario) << R"(
sample_rate_hz = 1000000
window_samples = 10230
[adc]
bits = 12
full_scale_ua = 8.0
[ambient]
dc_ua = 0.4
[noise]
snr_dbhz = 80
[[emitter]]
id = 1
position_mm = [-500.0, -500.0, 3000.0]
frequency_hz = 100000
modulation = "kasami"
kasami_index = 1
[[emitter]]
id = 2
position_mm = [500.0, -500.0, 3000.0]
frequency_hz = 100000
modulation = "kasami"
kasami_index = 2
[[emitter]]
id = 3
position_mm = [500.0, 500.0, 3000.0]
frequency_hz = 100000
modulation = "kasami"
kasami_index = 5
[[pose]]
position_mm = [0.0, 0.0, 0.0]
windows = 2
[[pose]]
position_mm = [300.0, -200.0, 0.0]
yaw_deg = 30
windows = 2
)";
  const std::string exe = VLP_EXE;
  ASSERT_EQ(vlp::test_support::RunCommand(exe + " simulate " + scenario + " --out-dir " + dir), 0);
  ExpectReplayWithin(dir, 0.03, 12);
  for (const auto& r : ReadCsv(dir + "/replay.csv")) EXPECT_EQ(r.at("flags"), "0") << "window " << r.at("window");
}

// The bundled Kasami fuzz seed (two codes, 1023-sample windows: a tenth of a
// code period, a few clipped samples) replays within 0.05 mm of the truth
// (measured: 0.025 at most).
TEST(SimulateReplayTest, KasamiFuzzSeedReplaysToTheTruth) {
  const std::string dir = vlp::test_support::TempPath("vlp_round_trip_kasami_seed");
  const std::string exe = VLP_EXE;
  ASSERT_EQ(vlp::test_support::RunCommand(exe + " simulate " VLP_SCENARIO_SEEDS_DIR "/kasami.toml --out-dir " + dir),
            0);
  ExpectReplayWithin(dir, 0.05, 4);
}

// Every scenario in scenarios/ (its subfolders too: scenarios/faults/) and
// every scenario fuzz seed simulate accepts replays with the receiver.toml
// simulate writes: one row per truth row.
TEST(SimulateReplayTest, EveryScenarioAndAcceptedFuzzSeedReplays) {
  const std::string exe = VLP_EXE;
  size_t runs = 0, nested = 0;
  for (const char* folder : {VLP_SCENARIOS_DIR, VLP_SCENARIO_SEEDS_DIR}) {
    for (const auto& e : std::filesystem::recursive_directory_iterator(folder)) {
      const std::string name = e.path().filename().string();
      if (e.path().extension() != ".toml" || name.find("-site") != std::string::npos) continue;  // site files
      try {
        vlp::sim::LoadScenario(e.path().string());
      } catch (const vlp::Error&) {
        continue;  // simulate refuses it: nothing to replay
      }
      // Named by the path under the folder: faults/clean.toml and a clean.toml beside it differ.
      std::string stem = std::filesystem::relative(e.path(), folder).replace_extension().string();
      for (char& c : stem)
        if (c == '/') c = '_';
      const std::string dir = vlp::test_support::TempPath("vlp_round_trip_" + stem);
      ASSERT_EQ(vlp::test_support::RunCommand(exe + " simulate " + e.path().string() + " --out-dir " + dir), 0) << name;
      std::string err;
      ASSERT_EQ(vlp::test_support::RunCommand(exe + " replay " + dir + "/capture.wav --config " + dir +
                                                  "/receiver.toml --out " + dir + "/replay.csv",
                                              nullptr, &err),
                0)
          << name << ": " << err;
      EXPECT_EQ(ReadCsv(dir + "/replay.csv").size(), ReadCsv(dir + "/truth.csv").size()) << name;
      ++runs;
      if (e.path().parent_path() != folder) ++nested;
    }
  }
  EXPECT_GE(runs, 3u);    // scenarios/default and the two seeds
  EXPECT_GE(nested, 1u);  // scenarios/faults/ was walked
}

}  // namespace
