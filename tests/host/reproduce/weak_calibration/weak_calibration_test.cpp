#include <gtest/gtest.h>

#include "vlp/common/data_dir.h"

#include <cstdlib>
#include <fstream>
#include <string>

#include "experiment.h"
#include "reproduction.h"
#include "scenario.h"
#include "vlp/calib/weak_calibration.h"
#include "support/temp_path.h"

namespace vlp::reproduce::weak_calibration {
namespace {

calib::Calibration TrueCalibration(const Scenario& s) {
  calib::Calibration c;
  c.intrinsics = s.intrinsics();
  c.misalignment = s.misalignment();
  for (int j = 0; j < 4; ++j) c.emitters.push_back({EmitterId(j), {s.emitter(j)[0], s.emitter(j)[1], s.emitter(j)[2]}});
  c.plane_z_mm = s.floor()[0].truth.z_mm;
  return c;
}

TEST(Seed003, NoiseFreeScenarioWithTrueModelLocatesExactly) {
  const Scenario s(ScenarioOptions{0.0, 0.0, 3});
  ASSERT_EQ(s.floor().size(), 44u);
  const calib::Calibration truth = TrueCalibration(s);
  for (auto h : {locate::HeightMode::kKnown, locate::HeightMode::kComputed}) {
    const ErrorStats e = EvaluatePositioning(s, truth, {1, 3}, h);
    EXPECT_EQ(e.errors.size(), 44u);
    EXPECT_EQ(e.failures, 0);
    EXPECT_LT(e.max, 1e-6);
  }
  EXPECT_LT(EvaluateRotation(s, truth).max, 1e-9);
}

TEST(Seed003, WeakCalibrationOfCase1BeatsNominalModel) {
  const Scenario s(ScenarioOptions{});
  std::mt19937 rng(11);
  const WeakInputs in = MakeWeakInputs(s, {1, 3}, Scenario::SixCalibrationPoints(), Cases()[0], rng);
  ASSERT_EQ(in.positions.size(), 6u);
  const calib::Calibration weak = calib::CalibrateWeak(in.site, in.positions).calibration;
  // The nominal model (datasheet f, no distortion/misalignment, measured emitters).
  calib::Calibration nominal;
  nominal.intrinsics = {8.0, 0, 0, 0, 0};
  for (const auto& e : in.site.emitters) nominal.emitters.push_back({e.id, {e.xyz_mm[0], e.xyz_mm[1], e.xyz_mm[2]}});
  nominal.plane_z_mm = 100.0;
  const double weak_error = EvaluatePositioning(s, weak, {1, 3}, locate::HeightMode::kKnown).mean;
  const double nominal_error = EvaluatePositioning(s, nominal, {1, 3}, locate::HeightMode::kKnown).mean;
  EXPECT_LT(weak_error, 15.0);
  EXPECT_LT(weak_error, 0.5 * nominal_error);
}

std::string FirstLine(const std::string& path) {
  std::ifstream f(path);
  std::string line;
  std::getline(f, line);
  return line;
}

TEST(Seed003, SmokeRunWritesTablesWithTheReferenceLayouts) {
  ReproductionOptions o;
  o.runs = 1;
  o.starts = 1;
  o.timing_repeats = 1;
  o.out_dir = test_support::TempPath("seed003_smoke");
  o.reference_dir = vlp::DataPath("reference");
  RunReproduction(o);
  for (const char* name : {"seed003_table2_weak_calibration.csv", "seed003_table3_formal_calibration.csv",
                           "seed003_table4_rotation.csv", "seed003_table5_mean_error_100runs.csv",
                           "seed003_table6_std_error_100runs.csv", "seed003_table7_nine_points.csv"}) {
    const std::string ours = FirstLine(o.out_dir + "/" + name);
    EXPECT_FALSE(ours.empty()) << name;
    EXPECT_EQ(ours, FirstLine(o.reference_dir + "/" + name)) << name;
  }
  EXPECT_EQ(FirstLine(o.out_dir + "/seed003_peers.csv"), "method,mean_error_mm,wall_s");
  EXPECT_FALSE(FirstLine(o.out_dir + "/summary.md").empty());
}

}  // namespace
}  // namespace vlp::reproduce::weak_calibration
