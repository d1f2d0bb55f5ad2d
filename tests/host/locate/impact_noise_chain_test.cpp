// The impact-noise model (impact_noise.h) against the real chain: `vlp
// simulate` + `vlp replay` (iq, the firmware's fixed-point code) at one
// static pose over 200 windows; each emitter's measured impact scatter is
// within 20 % of the model's sigma from the rows' SNR (issue 11 item 3).
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

#include "support/temp_path.h"
#include "support/vlp_command.h"
#include "vlp/locate/impact_noise.h"
#include "vlp/locate/impacts_file.h"
#include "vlp/rows/impact_row_codec.h"

namespace vlp::locate {
namespace {

using test_support::RunVlp;
using test_support::TempPath;
using test_support::WriteTempFile;

// scenarios/default.toml (4 emitters at 3 m, 80 dBHz, ambient flicker) at
// one pose held 200 windows of 2000 samples.
std::string Scenario() {
  std::string s = test_support::ReadFile(VLP_SOURCE_DIR "/scenarios/default.toml");
  s = s.substr(0, s.find("[[pose]]"));
  const std::string window = "window_samples = 10000";
  EXPECT_NE(s.find(window), std::string::npos);
  s.replace(s.find(window), window.size(), "window_samples = 2000");
  return s + "[[pose]]\nposition_mm = [150.0, -100.0, 0.0]\nyaw_deg = 20\nwindows = 200\n";
}

struct Moments {
  double n = 0, sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
  double model_xx = 0, model_yy = 0, model_xy = 0;
};

TEST(ImpactNoiseChain, MeasuredScatterIsTheModelsWithin20Percent) {
  const std::string dir = TempPath("noise_chain_");
  const std::string scenario = WriteTempFile("noise_chain.toml", Scenario());
  std::string err;
  ASSERT_EQ(RunVlp("simulate " + scenario + " --out-dir " + dir + " --quiet", &err), 0) << err;
  ASSERT_EQ(RunVlp("replay " + dir + "/capture.wav --config " + dir + "/receiver.toml --out " + dir + "/impacts.csv",
                   &err),
            0)
      << err;
  const auto windows = GroupByWindow(rows::ReadImpactRows(dir + "/impacts.csv"));
  ASSERT_EQ(windows.size(), 200u);
  ASSERT_EQ(windows[0].window_samples, 2000u);
  const double n_eff = EffectiveSamples(2000, 100);  // receiver.toml's default taper
  std::map<uint16_t, Moments> by_emitter;
  for (const auto& w : windows) {
    for (const auto& row : w.rows) {
      ASSERT_EQ(row.flags, 0) << "window " << w.window << " emitter " << row.emitter;
      Eigen::Matrix2d c;
      ASSERT_TRUE(RowImpactCovariance(row, 9.0, 9.0, n_eff, &c));
      Moments& m = by_emitter[row.emitter];
      const double x = row.x_nm / 1e6, y = row.y_nm / 1e6;
      m.n += 1, m.sx += x, m.sy += y, m.sxx += x * x, m.syy += y * y, m.sxy += x * y;
      m.model_xx += c(0, 0), m.model_yy += c(1, 1), m.model_xy += c(0, 1);
    }
  }
  ASSERT_EQ(by_emitter.size(), 4u);
  for (const auto& [id, m] : by_emitter) {
    const double vx = (m.sxx - m.sx * m.sx / m.n) / (m.n - 1), vy = (m.syy - m.sy * m.sy / m.n) / (m.n - 1);
    const double mx = m.model_xx / m.n, my = m.model_yy / m.n;
    std::printf("emitter %u at (%.3f, %.3f) mm: sigma x %.3f um (model %.3f), y %.3f um (model %.3f)\n", id,
                m.sx / m.n, m.sy / m.n, 1e3 * std::sqrt(vx), 1e3 * std::sqrt(mx), 1e3 * std::sqrt(vy),
                1e3 * std::sqrt(my));
    EXPECT_NEAR(std::sqrt(vx / mx), 1.0, 0.2) << "emitter " << id;
    EXPECT_NEAR(std::sqrt(vy / my), 1.0, 0.2) << "emitter " << id;
  }
}

}  // namespace
}  // namespace vlp::locate
