// `vlp locate` through the executable: issue 11's reproductions of a
// repeated row, a negative window, an impact off the PSD and a calibration
// made for another PSD, each now refused or flagged.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <sstream>

#include "support/temp_path.h"
#include "support/vlp_command.h"
#include "vlp/calib/calibration_file.h"
#include "vlp/locate/locate_file.h"

namespace vlp::locate {
namespace {

using test_support::ReadFile;
using test_support::RunVlp;
using test_support::TempPath;
using test_support::WriteTempFile;

calib::Calibration ThreeEmitters() {
  calib::Calibration c;
  c.intrinsics = {8.0, 0.05, -0.03, 1e-3, 0.0};
  c.emitters = {{"2", {0, 0, 2950}}, {"4", {600, 600, 2950}}, {"6", {-600, 500, 2950}}};
  c.plane_z_mm = 100.0;
  c.psd_length_x_mm = c.psd_length_y_mm = 9.0;
  return c;
}

// Rows of windows 0 and 1 seen from one pose; `extra` lines appended.
std::string Impacts(const calib::Calibration& c, const std::string& extra) {
  const ReceiverModel m = ModelFromCalibration(c);
  const geometry::Pose<double> truth{100, 200, 100, 0.3, 0, 0};
  std::string csv = "window,t_s,emitter,x_mm,y_mm,flags\n";
  for (int w = 0; w < 2; ++w) {
    for (const auto& e : c.emitters) {
      double x, y;
      EXPECT_TRUE(geometry::ProjectToPsd(m.intrinsics, m.misalignment, truth, e.xyz_mm, &x, &y));
      char line[128];
      std::snprintf(line, sizeof line, "%d,%d.0,%s,%.6f,%.6f,0\n", w, w, e.id.c_str(), x, y);
      csv += line;
    }
  }
  return csv + extra;
}

struct Files {
  std::string calib, impacts;
};

Files Write(const std::string& name, const calib::Calibration& c, const std::string& extra) {
  const std::string calib = TempPath(name + "_calib.toml");
  calib::WriteCalibration(calib, c);
  return {calib, WriteTempFile(name + ".csv", Impacts(c, extra))};
}

TEST(LocateCli, ARepeatedRowIsAnErrorNotASecondEmitter) {
  const Files f = Write("repeated", ThreeEmitters(), "1,1.0,4,0.100000,0.200000,0\n");
  std::string err, out;
  EXPECT_EQ(RunVlp("locate " + f.impacts + " --calib " + f.calib, &err, &out), 2);
  EXPECT_EQ(err, "vlp: error: " + f.impacts +
                     ": line 8: window 1, emitter 4 repeats line 6 (one row per window and emitter)\n");
  EXPECT_EQ(out, "");
}

TEST(LocateCli, ANegativeWindowIsRefused) {
  const Files f = Write("negative", ThreeEmitters(), "-1,2.0,2,0.100000,0.200000,0\n");
  std::string err;
  EXPECT_EQ(RunVlp("locate " + f.impacts + " --calib " + f.calib, &err), 2);
  EXPECT_EQ(err, "vlp: error: " + f.impacts + ": line 8, column 'window': out of range: '-1'\n");
}

TEST(LocateCli, AnImpactOffThePsdIsExcludedFromTheFix) {
  // Window 2: emitter 4 at x = 6 mm on the 9 mm PSD (it moved a fix by 420 mm
  // before); window 3: at 2147 mm, the column's limit.
  const calib::Calibration c = ThreeEmitters();
  std::istringstream clean(Impacts(c, ""));
  std::string line, extra;
  std::getline(clean, line);  // header
  for (int k = 0; k < 3 && std::getline(clean, line); ++k) {  // window 0's rows
    const std::string rest = line.substr(line.find(','));     // ",t_s,emitter,x_mm,y_mm,flags"
    extra += "2" + (k == 1 ? ",2.0,4,6.000000,0.100000,0" : rest) + "\n";
    extra += "3" + (k == 1 ? ",3.0,4,2147.000000,0.100000,0" : rest) + "\n";
  }
  const Files f = Write("off_psd", c, extra);
  std::string err, out;
  ASSERT_EQ(RunVlp("locate " + f.impacts + " --calib " + f.calib, &err, &out), 0) << err;
  std::vector<std::string> status;
  std::istringstream fixes(out);
  std::getline(fixes, line);
  while (std::getline(fixes, line)) status.push_back(line.substr(line.rfind(',') + 1));
  EXPECT_EQ(status, (std::vector<std::string>{"ok", "ok", "excluded:4", "excluded:4"})) << out;
}

TEST(LocateCli, ACalibrationForAnotherPsdIsRefusedAndAnOldOneNoted) {
  const Files f = Write("psd_size", ThreeEmitters(), "");
  std::string err;
  EXPECT_EQ(RunVlp("locate " + f.impacts + " --calib " + f.calib + " --psd-length-mm 10,10", &err), 2);
  EXPECT_EQ(err,
            "vlp: error: --psd-length-mm: 10 x 10 mm is not the PSD the calibration was made for (9 x 9 mm, "
            "calib.toml [receiver] psd_length_*_mm)\n");
  EXPECT_EQ(RunVlp("locate " + f.impacts + " --calib " + f.calib + " --psd-length-mm 9,9", &err), 0) << err;
  EXPECT_EQ(err, "");
  calib::Calibration old = ThreeEmitters();
  old.psd_length_x_mm = old.psd_length_y_mm = NAN;  // a calib.toml from before the keys
  const Files o = Write("psd_old", old, "");
  ASSERT_EQ(ReadFile(o.calib).find("psd_length"), std::string::npos);
  EXPECT_EQ(RunVlp("locate " + o.impacts + " --calib " + o.calib + " --psd-length-mm 10,10", &err), 0) << err;
  EXPECT_NE(err.find("vlp locate: note: calib.toml does not record its PSD size (psd_length_*_mm): the PSD check is "
                     "skipped"),
            std::string::npos)
      << err;
}

}  // namespace
}  // namespace vlp::locate
