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

// The values of a column of a fixes CSV, looked up by its header name.
std::vector<std::string> Column(const std::string& csv, const std::string& name) {
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  size_t index = 0, found = std::string::npos;
  std::istringstream header(line);
  for (std::string h; std::getline(header, h, ','); ++index)
    if (h == name) found = index;
  std::vector<std::string> values;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    size_t start = 0;
    for (size_t comma; (comma = line.find(',', start)) != std::string::npos; start = comma + 1)
      f.push_back(line.substr(start, comma - start));
    f.push_back(line.substr(start));
    values.push_back(found < f.size() ? f[found] : "<missing>");
  }
  return values;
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
  EXPECT_EQ(Column(out, "status"), (std::vector<std::string>{"ok", "ok", "excluded:4", "excluded:4"})) << out;
  EXPECT_EQ(Column(out, "detail")[2], "emitter 4 off the PSD (x 6.000 mm y 0.100 mm)") << out;
  // 3 emitters in full pose: nothing to test (dof 0), said, quality capped at 50.
  EXPECT_EQ(Column(out, "detail")[0], "unchecked: no redundancy (dof 0)") << out;
  EXPECT_LE(std::stoi(Column(out, "quality")[0]), 50) << out;
}

// The other reproductions: an impact 1 mm off but on the PSD, and
// the off-PSD one with a calibration that does not record the PSD's size,
// are found by the chi^2 test and excluded (3 emitters, level: dof 3, 1 once
// one is left out); the fix without them is back at the truth.
TEST(LocateCli, AnImpactOffTheModelIsExcludedByTheChiSquaredTest) {
  for (const bool sized : {true, false}) {
    calib::Calibration c = ThreeEmitters();
    if (!sized) c.psd_length_x_mm = c.psd_length_y_mm = NAN;
    std::istringstream clean(Impacts(c, ""));
    std::string line, extra;
    std::getline(clean, line);
    for (int k = 0; k < 3 && std::getline(clean, line); ++k) {
      std::vector<std::string> f;
      std::istringstream fields(line);
      for (std::string v; std::getline(fields, v, ',');) f.push_back(v);
      char moved[64], off[64];
      std::snprintf(moved, sizeof moved, "%.6f", std::stod(f[3]) + 1.0);  // 1 mm off, still on the PSD
      std::snprintf(off, sizeof off, "%.6f", 6.0);                          // off the 9 mm PSD
      extra += "2,2.0," + f[2] + "," + (k == 1 ? moved : f[3]) + "," + f[4] + ",0\n";
      extra += "3,3.0," + f[2] + "," + (k == 2 ? off : f[3]) + "," + f[4] + ",0\n";
    }
    const Files files = Write(sized ? "chi2_sized" : "chi2_unsized", c, extra);
    std::string err, out;
    ASSERT_EQ(RunVlp("locate " + files.impacts + " --calib " + files.calib + " --level", &err, &out), 0) << err;
    const auto status = Column(out, "status"), detail = Column(out, "detail"), x = Column(out, "x_mm"),
               y = Column(out, "y_mm"), quality = Column(out, "quality");
    EXPECT_EQ(status, (std::vector<std::string>{"ok", "ok", "excluded:4", "excluded:6"})) << out;
    EXPECT_EQ(detail[2].rfind("emitter 4 excluded: chi2 ", 0), 0u) << out;
    EXPECT_EQ(detail[3].rfind(sized ? "emitter 6 off the PSD" : "emitter 6 excluded: chi2 ", 0), 0u) << out;
    for (size_t w = 0; w < 4; ++w) {
      EXPECT_LT(std::hypot(std::stod(x[w]) - 100, std::stod(y[w]) - 200), 1.5) << out;
      EXPECT_GT(std::stoi(quality[w]), 0) << out;
    }
  }
}

TEST(LocateCli, AnImpactBeyondItsColumnIsRefused) {
  // x = 1e20 mm gave a 1.6e59 um residual and status ok before.
  const Files f = Write("huge", ThreeEmitters(), "2,2.0,4,1e20,0.100000,0\n");
  std::string err, out;
  EXPECT_EQ(RunVlp("locate " + f.impacts + " --calib " + f.calib, &err, &out), 2);
  EXPECT_EQ(err.rfind("vlp: error: " + f.impacts + ": line 8, column 'x_mm': ", 0), 0u) << err;
  EXPECT_EQ(out, "");
}

TEST(LocateCli, NoWindowLocatedIsExitTwoAndPoseFieldsAreEmpty) {
  // Only emitter 2's rows and no known yaw: every window is no_fix.
  calib::Calibration c = ThreeEmitters();
  const Files f = Write("none", c, "");
  std::string impacts = ReadFile(f.impacts), kept;
  std::istringstream in(impacts);
  for (std::string line; std::getline(in, line);)
    if (line.rfind("window", 0) == 0 || line.find(",2,") != std::string::npos) kept += line + "\n";
  const std::string one = WriteTempFile("none_one.csv", kept);
  std::string err, out;
  EXPECT_EQ(RunVlp("locate " + one + " --calib " + f.calib, &err, &out), 2);
  EXPECT_EQ(err, "vlp: error: " + one + ": no window could be located (window 0: only 1 valid emitter and no known yaw "
                 "(give --yaw-deg))\n");
  EXPECT_EQ(out, "");
  // Beside windows with a fix, a no_fix window's line has empty pose fields, never nan.
  const std::string row2 = kept.substr(kept.find('\n') + 1);  // window 0's emitter-2 row, as window 2
  const std::string mixed = WriteTempFile("none_mixed.csv", impacts + "2" + row2.substr(row2.find(',')).substr(0, row2.find('\n')));
  ASSERT_EQ(RunVlp("locate " + mixed + " --calib " + f.calib, &err, &out), 0) << err;
  EXPECT_EQ(out.find("nan"), std::string::npos) << out;
  EXPECT_EQ(Column(out, "status"), (std::vector<std::string>{"ok", "ok", "no_fix"})) << out;
  EXPECT_EQ(Column(out, "x_mm")[2], "") << out;
  EXPECT_EQ(Column(out, "residual_um")[2], "") << out;
  EXPECT_EQ(Column(out, "quality")[2], "0") << out;
  EXPECT_NE(err.find("1 of 3 windows without a fix"), std::string::npos) << err;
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
