// `vlp boundaries` through the `vlp` executable: the library's threshold
// angle in its table, and one-line errors with exit status 2.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>

#include "support/run_command.h"

namespace {

// The paper's LED2 and PD (Table 2) at 1 m, the noise of Table 4 by its Q-factor.
std::string PaperLink(const std::string& power_w = "0.055") {
  return std::string(VLP_EXE) + " boundaries --half-angle-deg 38 --power-w " + power_w +
         " --area-m2 1e-4 --index 1.5 --height-m 1 --q-factor 4.575,0.28128,0.175,10.23e-6";
}

TEST(BoundariesCli, PrintsAThresholdAnglePerPacketSizeAndTilt) {
  std::string out, err;
  ASSERT_EQ(vlp::test_support::RunCommand(PaperLink() + " --packet-bits 4,12 --tilt-deg 0,12", &out, &err), 0)
      << err;
  EXPECT_NE(out.find("noise variance 1.04e-12"), std::string::npos) << out;
  std::istringstream lines(out);
  std::string line;
  std::getline(lines, line);  // the link summary
  std::getline(lines, line);  // the header
  EXPECT_EQ(line.substr(0, 11), "packet_bits");
  int rows = 0;
  double previous_tilt_zero = 0;
  while (std::getline(lines, line)) {
    std::istringstream f(line);
    int bits;
    double tilt, required_db, angle, radius;
    ASSERT_TRUE(f >> bits >> tilt >> required_db >> angle >> radius) << line;
    EXPECT_NEAR(radius, std::tan(angle * M_PI / 180), 2e-3) << line;  // h = 1 m
    if (tilt == 0) {
      if (rows > 0) {
        EXPECT_LT(angle, previous_tilt_zero);  // 12 bits reach less far than 4
      }
      previous_tilt_zero = angle;
    }
    ++rows;
  }
  EXPECT_EQ(rows, 4);
}

TEST(BoundariesCli, BadInputIsOneLineAndExitTwo) {
  std::string err;
  EXPECT_EQ(vlp::test_support::RunCommand(std::string(VLP_EXE) +
                                              " boundaries --half-angle-deg 38 --power-w 0.055 --area-m2 1e-4"
                                              " --height-m 1",
                                          nullptr, &err),
            2);
  EXPECT_NE(err.find("give the noise"), std::string::npos) << err;
  EXPECT_EQ(vlp::test_support::RunCommand(PaperLink() + " --min-pdr 1.5", nullptr, &err), 2);
  EXPECT_NE(err.find("--min-pdr"), std::string::npos) << err;
  EXPECT_EQ(vlp::test_support::RunCommand(PaperLink("nan"), nullptr, &err), 2);
  EXPECT_NE(err.find("--power-w"), std::string::npos) << err;
}

}  // namespace
