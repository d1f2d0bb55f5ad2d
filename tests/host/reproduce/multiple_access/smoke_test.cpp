// Short CI smoke test of the seed000 reproduction: few trials, few cells,
// compared with the paper's numbers (wide tolerance for the small sample).
#include <gtest/gtest.h>

#include "vlp/common/data_dir.h"

#include <cstdlib>
#include <string>

#include "experiments.h"
#include "tables.h"

namespace vlp::reproduce::multiple_access {
namespace {

std::string Reference(const std::string& name) {
  return vlp::DataPath("reference/" + name);
}

TEST(Seed000SmokeTest, NoiseTableCellsTrackThePaper) {
  const Table paper = ReadTable(Reference("seed000_tableA1_fdma_iq_8bit.csv"));
  for (Technique t : {Technique::kIq, Technique::kCdma}) {
    NoiseExperimentConfig cfg;
    cfg.technique = t;
    cfg.bits = 8;
    cfg.snr_dbhz = {77.0, 97.0};
    cfg.trials = 40;
    const auto res = RunNoiseExperiment(cfg);
    ASSERT_EQ(res.cells.size(), 10u);
    double ours77 = 0, ours97 = 0;
    for (const auto& row : res.cells) {
      ours77 += row[0].mean / 10;
      ours97 += row[1].mean / 10;
    }
    // paper, position-averaged: 77 dBHz is column 4, 97 dBHz column 8 of the mean rows
    double p77 = 0, p97 = 0;
    for (size_t r = 0; r < paper.keys.size(); ++r)
      if (paper.statistic[r] == "mean") {
        p77 += paper.values[r][4] / 10;
        p97 += paper.values[r][8] / 10;
      }
    EXPECT_NEAR(ours77 / p77, 1.0, 0.35);
    EXPECT_NEAR(ours97 / p97, 1.0, 0.35);
    EXPECT_NEAR(ours77 / ours97, 10.0, 2.5);  // 20 dB -> 10x
  }
}

TEST(Seed000SmokeTest, PicReducesMaiAndFdmaHasNone) {
  const auto res = RunMaiExperiment(2, 1, 0, 0);
  ASSERT_EQ(res.rows.size(), 9u);
  for (const auto& r : res.rows) {
    EXPECT_GT(r.bias_no_pic_um_mean, 0.05) << r.emitters;
    EXPECT_LT(r.bias_pic_um_mean, r.bias_no_pic_um_mean) << r.emitters;
  }
  EXPECT_LT(res.fdma_three_emitter_bias_um, 0.01);
}

}  // namespace
}  // namespace vlp::reproduce::multiple_access
