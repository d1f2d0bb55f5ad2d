#include "vlp/sim/scenario.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "vlp/common/error.h"
#include "vlp/sim/simulator.h"
#include "support/temp_path.h"

namespace vlp::sim {
namespace {

std::string WriteTemp(const std::string& name, const std::string& text) {
  return test_support::WriteTempFile(name, text);
}

const char* kMinimal = R"(
sample_rate_hz = 1000000
window_samples = 2000
[adc]
bits = 16
full_scale_ua = 4.0
[psd]
bandwidth_hz = 0
[ambient]
dc_ua = 1.0
[[emitter]]
id = 7
position_mm = [600.0, -300.0, 3000.0]
frequency_hz = 50000
[[pose]]
position_mm = [0.0, 0.0, 0.0]
windows = 3
)";

TEST(ScenarioTest, DefaultScenarioLoads) {
  const Scenario s = LoadScenario(std::string(VLP_SCENARIOS_DIR) + "/default.toml");
  EXPECT_EQ(s.emitters.size(), 4u);
  EXPECT_EQ(WindowPoses(s).size(), 120u);
  EXPECT_EQ(s.receiver.adc_bits, 12);
}

// scenarios/faults/ (tools/bench-integrity): each file loads and holds its
// fault and no other; together at least 10 000 windows (the bench's fixes).
TEST(ScenarioTest, FaultScenariosEachHoldTheirFault) {
  const std::string dir = std::string(VLP_SCENARIOS_DIR) + "/faults/";
  size_t windows = 0;
  for (const char* name : {"clean", "dark-emitter", "occlusion", "wall-reflection", "drift", "clipping"}) {
    const Scenario s = LoadScenario(dir + name + ".toml");
    windows += WindowPoses(s).size();
    const std::string n = name;
    size_t dark = 0, drifting = 0;
    for (const Emitter& e : s.emitters) {
      dark += e.dark;
      drifting += e.drift_hz_per_s != 0.0;
    }
    EXPECT_EQ(dark, n == "dark-emitter" ? 1u : 0u) << n;
    EXPECT_EQ(drifting, n == "drift" ? 1u : 0u) << n;
    EXPECT_EQ(!s.occlusions.empty(), n == "occlusion") << n;
    EXPECT_EQ(s.wall.has_value(), n == "wall-reflection") << n;
    if (s.wall) {
      EXPECT_NEAR(s.wall->reflectance, 0.5, 0.1) << n;
    }
    EXPECT_EQ(s.clipping.has_value(), n == "clipping") << n;
    EXPECT_EQ(s.receiver.adc_bits, 16) << n << ": replay's clip count is the ADC's only with 16 bits";
    EXPECT_GE(s.emitters.size() - dark, 4u) << n;
  }
  EXPECT_GE(windows, 10000u);
}

TEST(ScenarioTest, UnknownKeyIsAnErrorNamingFileAndKey) {
  const std::string path = WriteTemp("unknown.toml", std::string(kMinimal) + "[lens]\nfocal_mm = 8\n");
  try {
    LoadScenario(path);
    FAIL() << "no error";
  } catch (const vlp::Error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
    EXPECT_NE(std::string(e.what()).find(": [lens] focal_mm: unknown key"), std::string::npos) << e.what();
  }
  EXPECT_THROW(LoadScenario(WriteTemp("missing.toml", "window_samples = 10\n")), vlp::Error);
  EXPECT_THROW(LoadScenario(WriteTemp("syntax.toml", "sample_rate_hz = = 3\n")), vlp::Error);
  EXPECT_THROW(LoadScenario(test_support::TempPath("does-not-exist.toml")), vlp::Error);
}

TEST(ScenarioTest, LinePathIsSampledAtWindowCentres) {
  const std::string text = R"(
sample_rate_hz = 1000
window_samples = 100
[[emitter]]
id = 1
position_mm = [0.0, 0.0, 3000.0]
frequency_hz = 50
[path]
kind = "line"
from_mm = [0.0, 0.0, 0.0]
to_mm = [100.0, 0.0, 0.0]
speed_mm_s = 100.0
)";
  const auto poses = WindowPoses(LoadScenario(WriteTemp("line.toml", text)));
  ASSERT_EQ(poses.size(), 10u);
  EXPECT_NEAR(poses[0].x_mm, 5.0, 1e-9);
  EXPECT_NEAR(poses[9].x_mm, 95.0, 1e-9);
}

// The simulated anode amplitudes give back the true impact point (eqs. 1-2)
// and the noise added is the Appendix-A level within 2%.
TEST(SimulatorTest, CaptureEncodesTheTruthAndTheRequestedNoise) {
  const Scenario clean = LoadScenario(WriteTemp("clean.toml", kMinimal));
  std::vector<int16_t> a;
  std::vector<TruthRow> truth;
  Simulate(clean, [&](const int16_t* x, size_t n) { a.insert(a.end(), x, x + 4 * n); }, &truth);
  ASSERT_EQ(truth.size(), 3u);
  ASSERT_EQ(a.size(), 4u * 6000);
  // amplitude of each channel at 50 kHz by IQ over the first window
  double amp[4];
  for (int c = 0; c < 4; ++c) {
    double i_sum = 0, q_sum = 0;
    for (size_t k = 0; k < 2000; ++k) {
      i_sum += a[4 * k + c] * std::sin(2 * M_PI * 0.05 * k);
      q_sum += a[4 * k + c] * std::cos(2 * M_PI * 0.05 * k);
    }
    amp[c] = std::hypot(i_sum, q_sum);
  }
  const double sum = amp[0] + amp[1] + amp[2] + amp[3];
  const double x = 4.5 * ((amp[1] + amp[2]) - (amp[0] + amp[3])) / sum;
  const double y = 4.5 * ((amp[1] + amp[3]) - (amp[0] + amp[2])) / sum;
  EXPECT_NEAR(truth[0].true_x_mm, -8.0 * 600.0 / 3000.0, 1e-9);
  EXPECT_NEAR(x, truth[0].true_x_mm, 2e-3);
  EXPECT_NEAR(y, truth[0].true_y_mm, 2e-3);

  const Scenario noisy = LoadScenario(WriteTemp("noisy.toml", std::string(kMinimal) + "[noise]\nsnr_db = 10\n"));
  std::vector<int16_t> b;
  Simulate(noisy, [&](const int16_t* x, size_t n) { b.insert(b.end(), x, x + 4 * n); }, nullptr);
  // Signal power of the summed channels vs. noise power summed over channels.
  double ps = 0, pn = 0, mean = 0;
  for (size_t k = 0; k < 6000; ++k) mean += a[4 * k] + a[4 * k + 1] + a[4 * k + 2] + a[4 * k + 3];
  mean /= 6000;
  for (size_t k = 0; k < 6000; ++k) {
    const double s = a[4 * k] + a[4 * k + 1] + a[4 * k + 2] + a[4 * k + 3] - mean;
    ps += s * s;
    for (int c = 0; c < 4; ++c) pn += std::pow(double(b[4 * k + c]) - a[4 * k + c], 2);
  }
  EXPECT_NEAR(pn / ps, 0.1, 0.002);
}

}  // namespace
}  // namespace vlp::sim
