#include "vlp/locate/accuracy.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "vlp/common/error.h"
#include "support/temp_path.h"

namespace vlp::locate {
namespace {

std::string Write(const std::string& name, const std::string& text) {
  return test_support::WriteTempFile(name, text);
}

// Two positions (windows 0-1 and 2-3), truth rows per window and emitter.
const char kTruth[] =
    "window,t_s,emitter,true_x_mm,true_y_mm,incidence_deg,irradiance_deg,rx_x_mm,rx_y_mm,rx_z_mm,rx_yaw_deg,rx_roll_deg,rx_pitch_deg\n"
    "0,0,1,0,0,0,0,100,200,0,10,0,0\n0,0,2,0,0,0,0,100,200,0,10,0,0\n"
    "1,0,1,0,0,0,0,100,200,0,10,0,0\n"
    "2,0,1,0,0,0,0,-50,0,0,-179,0,0\n3,0,1,0,0,0,0,-50,0,0,-179,0,0\n";

TEST(Accuracy, ClosedFormErrors) {
  const std::string truth = Write("truth.csv", kTruth);
  const std::string fixes = Write(
      "fixes.csv",
      "window,t_s,x_mm,y_mm,z_mm,yaw_deg\n"
      "0,0,103,204,0,10.5\n"   // 5 mm, 0.5 deg
      "1,0,100,200,0,10\n"     // 0
      "2,0,-50,0,12,179\n"     // xy 0, xyz 12, yaw wraps to 2 deg
      "3,0,nan,nan,nan,nan\n");
  const AccuracyReport all = EvaluateFixes(fixes, truth, 0);
  EXPECT_EQ(all.windows, 4u);
  EXPECT_EQ(all.without_fix, 1u);
  EXPECT_EQ(all.positions, 2u);
  EXPECT_NEAR(all.xy_mm.mean, 5.0 / 3, 1e-12);
  EXPECT_NEAR(all.xy_mm.max, 5.0, 1e-12);
  EXPECT_NEAR(all.xyz_mm.max, 12.0, 1e-12);
  EXPECT_NEAR(all.yaw_deg.max, 2.0, 1e-9);
  EXPECT_NEAR(all.xy_mm.std, std::sqrt((2 * 25.0 / 9 + (5 - 5.0 / 3) * (5 - 5.0 / 3)) / 2), 1e-12);
  // Leaving out the first position (the calibration one) keeps windows 2-3.
  const AccuracyReport rest = EvaluateFixes(fixes, truth, 1);
  EXPECT_EQ(rest.windows, 2u);
  EXPECT_EQ(rest.skipped_positions, 1u);
  EXPECT_NEAR(rest.xyz_mm.mean, 12.0, 1e-12);
  EXPECT_NE(FormatAccuracy(rest).find("xyz"), std::string::npos);
}

TEST(Accuracy, BadInputNamesTheFile) {
  const std::string truth = Write("truth2.csv", kTruth);
  const std::string unknown = Write("fixes_unknown.csv", "window,t_s,x_mm,y_mm,z_mm,yaw_deg\n9,0,1,2,3,4\n");
  try {
    EvaluateFixes(unknown, truth, 0);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("fixes_unknown.csv"), std::string::npos) << e.what();
  }
  const std::string no_column = Write("fixes_col.csv", "window,t_s,x_mm\n0,0,1\n");
  EXPECT_THROW(EvaluateFixes(no_column, truth, 0), Error);
  EXPECT_THROW(EvaluateFixes(Write("fixes_ok.csv", "window,t_s,x_mm,y_mm,z_mm,yaw_deg\n0,0,1,2,3,4\n"), truth, 5),
               Error);  // nothing left after skipping
}

}  // namespace
}  // namespace vlp::locate
