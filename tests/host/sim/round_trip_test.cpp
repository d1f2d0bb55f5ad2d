// `vlp simulate` -> `vlp replay`: the replayed impact points match the truth
// within the noise (80 dBHz, 10000-sample windows: a few um).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>
#include "support/temp_path.h"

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

}  // namespace
