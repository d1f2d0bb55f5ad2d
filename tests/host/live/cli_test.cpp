// `vlp live` and `vlp board` through the `vlp` executable: the same fixes as
// `vlp decode` then `vlp locate`, and the one-line errors with exit status 2.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "live_test_data.h"
#include "support/run_command.h"

namespace vlp::live {
namespace {

std::string Read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

int RunVlp(const std::string& args, std::string* err = nullptr, std::string* out = nullptr) {
  return test_support::RunCommand(std::string(VLP_EXE) + " " + args, out, err);
}

TEST(LiveCli, UartFileGivesDecodeThenLocate) {
  const calib::Calibration site = test_support::Site(2);
  const std::string calib = test_support::TempPath("cli_calib.toml");
  calib::WriteCalibration(calib, site);
  const std::string uart =
      test_support::WriteTemp("cli.bin", test_support::UartStream(test_support::Config(2), test_support::Windows(site, 5)));
  const std::string dir = test_support::TempPath("cli_");
  std::string err;
  ASSERT_EQ(RunVlp("live --uart-file " + uart + " --calib " + calib + " --out " + dir + "live.csv", &err), 0) << err;
  EXPECT_NE(err.find("5 windows (5 located"), std::string::npos) << err;
  ASSERT_EQ(RunVlp("decode " + uart + " --out " + dir + "decoded.csv"), 0);
  ASSERT_EQ(RunVlp("locate " + dir + "decoded.csv --calib " + calib + " --out " + dir + "located.csv"), 0);
  EXPECT_EQ(test_support::StripCaptureStamp(Read(dir + "live.csv")), Read(dir + "located.csv"));
  EXPECT_EQ(Read(dir + "live.csv").substr(0, 14), "window,t_s,x_m");
  // A threshold angle no ray is within: nothing is trusted, each emitter is
  // noted once, and, as `vlp locate` does, the run fails (exit 2) naming the
  // first window's reason; the lines with their status are kept.
  ASSERT_EQ(RunVlp("live --uart-file " + uart + " --calib " + calib + " --max-incidence-deg 0.001 --out " + dir +
                       "bounded.csv",
                   &err),
            2)
      << err;
  EXPECT_NE(err.find("5 windows (0 located, 5 without a fix)"), std::string::npos) << err;
  EXPECT_NE(err.find("vlp: error: " + uart + ": no window could be located (window 0: no valid emitter in this window)"),
            std::string::npos) << err;
  const std::string bounded = Read(dir + "bounded.csv");
  EXPECT_EQ(std::count(bounded.begin(), bounded.end(), '\n'), 6) << bounded;  // header + 5 windows
  std::string locate_err;
  EXPECT_EQ(RunVlp("locate " + dir + "decoded.csv --calib " + calib + " --max-incidence-deg 0.001", &locate_err), 2);
  EXPECT_NE(locate_err.find("no window could be located (window 0: no valid emitter in this window)"),
            std::string::npos) << locate_err;
  size_t noted = 0;
  for (size_t at = err.find("deg threshold angle"); at != std::string::npos; at = err.find("deg threshold angle", at + 1))
    ++noted;
  EXPECT_EQ(noted, 2u) << err;  // 2 emitters, 5 windows
  // A calibration for another PSD is refused as by `vlp locate`.
  calib::Calibration sized = site;
  sized.psd_length_x_mm = sized.psd_length_y_mm = 9.0;
  const std::string sized_calib = test_support::TempPath("cli_sized_calib.toml");
  calib::WriteCalibration(sized_calib, sized);
  EXPECT_EQ(RunVlp("live --uart-file " + uart + " --calib " + sized_calib + " --psd-length-mm 10,9", &err), 2);
  EXPECT_EQ(err, "vlp: error: --psd-length-mm: 10 x 9 mm is not the PSD the calibration was made for (9 x 9 mm, "
                 "calib.toml [receiver] psd_length_*_mm)\n");
  // `vlp accuracy` reads it: against the poses the impact points came from.
  std::ostringstream truth;
  truth.precision(17);
  truth << "window,rx_x_mm,rx_y_mm,rx_z_mm,rx_yaw_deg\n";
  const auto poses = test_support::Truth(5);
  for (size_t i = 0; i < poses.size(); ++i)
    truth << i << "," << poses[i].x_mm << "," << poses[i].y_mm << "," << poses[i].z_mm << ","
          << poses[i].yaw_rad * 57.295779513082320876798 << "\n";
  const std::string truth_path = test_support::WriteTemp("truth.csv", truth.str());
  std::string report;
  ASSERT_EQ(RunVlp("accuracy " + dir + "live.csv --truth " + truth_path, &err, &report), 0) << err;
  EXPECT_NE(report.find("5 windows at 5 positions (0 calibration positions left out), 0 without a fix"),
            std::string::npos) << report;
}

TEST(LiveCli, MissingCanInterfaceIsOneLineAndStatus2) {
  const std::string calib = test_support::TempPath("cli_calib2.toml");
  calib::WriteCalibration(calib, test_support::Site(2));
  std::string err;
  EXPECT_EQ(RunVlp("live --can vlpnocan7 --calib " + calib, &err), 2);
  EXPECT_EQ(err, "vlp: error: vlpnocan7: no such CAN interface\n");
  EXPECT_NE(RunVlp("live --calib " + calib, &err), 0);  // no input given
  EXPECT_NE(err.find("Exactly 1 option from [--can,--serial,--candump-file,--uart-file]"), std::string::npos) << err;
}

TEST(BoardCli, MissingChipIsOneLineAndStatus2) {
  std::string err;
  EXPECT_EQ(RunVlp("board reset --chip vlp-no-such-chip --line 3 --active-low", &err), 2);
  EXPECT_EQ(err, "vlp: error: vlp-no-such-chip: no such GPIO chip\n");
  EXPECT_EQ(RunVlp("board sync --chip vlp-no-such-chip --line 3", &err), 2);
  EXPECT_EQ(err, "vlp: error: vlp-no-such-chip: no such GPIO chip\n");
}

}  // namespace
}  // namespace vlp::live
