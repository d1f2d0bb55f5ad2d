// What locate refuses or flags in its inputs: a repeated (window, emitter)
// row, a negative window, an impact point off the PSD, a calibration made for
// another PSD (issue 11).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <sstream>

#include "support/temp_path.h"
#include "vlp/common/error.h"
#include "vlp/locate/impacts_file.h"
#include "vlp/locate/locate_file.h"
#include "vlp/locate/locate_flags.h"
#include "vlp/rows/impact_row_codec.h"

namespace vlp::locate {
namespace {

using test_support::TempPath;

void WriteText(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

calib::Calibration ThreeEmitterCalibration() {
  calib::Calibration c;
  c.intrinsics = {8.0, 0.05, -0.03, 1e-3, 0.0};
  c.misalignment = {0.01, -0.005, 0.02};
  c.emitters = {{"2", {0, 0, 2950}}, {"4", {600, 600, 2950}}, {"6", {-600, 500, 2950}}};
  c.plane_z_mm = 100.0;
  c.psd_length_x_mm = 9.0;
  c.psd_length_y_mm = 9.0;
  return c;
}

TEST(LocateInput, RepeatedWindowAndEmitterRowIsAnErrorNamingBothLines) {
  const std::string path = TempPath("repeated.csv");
  // A comment line in between: the lines named are the file's, not row indexes.
  WriteText(path,
            "window,t_s,emitter,x_mm,y_mm,flags\n0,0.0,2,0.1,0.2,0\n0,0.0,4,0.3,0.2,0\n# note\n"
            "1,0.1,2,0.1,0.2,0\n0,0.0,4,0.3,0.2,0\n");
  EXPECT_EQ(ErrorOf([&] { ReadImpactWindows(path); }),
            path + ": line 6: window 0, emitter 4 repeats line 3 (one row per window and emitter)");
  // The same emitter in other windows, and other emitters in one window, are fine.
  WriteText(path, "window,t_s,emitter,x_mm,y_mm,flags\n0,0.0,2,0.1,0.2,0\n0,0.0,4,0.3,0.2,0\n1,0.1,2,0.1,0.2,0\n");
  const auto windows = ReadImpactWindows(path);
  ASSERT_EQ(windows.size(), 2u);
  EXPECT_EQ(windows[0].rows.size(), 2u);
}

TEST(LocateInput, FindRepeatedRowGivesBothIndexes) {
  std::vector<rows::ImpactRow> rows(4);
  rows[0].window = 3, rows[0].emitter = 1;
  rows[1].window = 3, rows[1].emitter = 2;
  rows[2].window = 4, rows[2].emitter = 1;
  rows[3].window = 3, rows[3].emitter = 2;
  size_t first = 99;
  EXPECT_EQ(FindRepeatedRow(rows, &first), 3u);
  EXPECT_EQ(first, 1u);
  rows.pop_back();
  EXPECT_EQ(FindRepeatedRow(rows, &first), rows.size());
}

TEST(LocateInput, NegativeWindowIsRefusedByTheReader) {
  // The window column is a uint32: "-1" is out of its range, not wrapped.
  const std::string path = TempPath("negative.csv");
  WriteText(path, "window,t_s,emitter,x_mm,y_mm,flags\n-1,0.0,2,0.1,0.2,0\n");
  EXPECT_EQ(ErrorOf([&] { ReadImpactWindows(path); }), path + ": line 2, column 'window': out of range: '-1'");
  WriteText(path, "window,t_s,emitter,x_mm,y_mm,flags\n-0,0.0,2,0.1,0.2,0\n");  // -0 is 0, in range
  EXPECT_EQ(ReadImpactWindows(path).at(0).window, 0u);
}

// Rows of one window seen from `truth`, emitter k's impact replaced by (x, y) if given.
std::vector<ImpactWindow> OneWindow(const calib::Calibration& c, int replaced, double x_mm, double y_mm) {
  const ReceiverModel m = ModelFromCalibration(c);
  const geometry::Pose<double> truth{100, 200, 100, 0.3, 0, 0};
  ImpactWindow w{7, 700000000, {}};
  for (size_t k = 0; k < c.emitters.size(); ++k) {
    double x, y;
    EXPECT_TRUE(geometry::ProjectToPsd(m.intrinsics, m.misalignment, truth, c.emitters[k].xyz_mm, &x, &y));
    if (static_cast<int>(k) == replaced) x = x_mm, y = y_mm;
    rows::ImpactRow row;
    row.window = 7;
    row.emitter = static_cast<uint16_t>(std::stoi(c.emitters[k].id));
    row.x_nm = static_cast<int32_t>(std::lround(x * 1e6));
    row.y_nm = static_cast<int32_t>(std::lround(y * 1e6));
    w.rows.push_back(row);
  }
  return {w};
}

TEST(LocateInput, ImpactOffThePsdIsExcludedAndSaidInTheStatus) {
  const calib::Calibration c = ThreeEmitterCalibration();
  const LocateOptions options = ToLocateOptions(LocateFlags{}, c);
  EXPECT_EQ(options.psd_length_x_mm, 9.0);
  std::vector<std::string> notes;
  // Emitter 4 (index 1) at x = 6 mm on a 9 mm PSD: the reproduction.
  auto fixes = LocateWindows(c, OneWindow(c, 1, 6.0, 0.1), options, &notes);
  ASSERT_EQ(fixes.size(), 1u);
  EXPECT_TRUE(fixes[0].fix.ok) << fixes[0].fix.error;  // 2 emitters left, known height
  EXPECT_EQ(fixes[0].fix.emitters_used, 2);
  EXPECT_EQ(FixStatus(fixes[0]), "excluded:4");
  EXPECT_NEAR(fixes[0].fix.pose.x_mm, 100, 1e-2);
  EXPECT_NE(FixCsvLine(fixes[0]).find(",excluded:4,"), std::string::npos) << FixCsvLine(fixes[0]);
  EXPECT_EQ(fixes[0].detail, "emitter 4 off the PSD (x 6.000 mm y 0.100 mm)");
  // Exactly on the edge is on the PSD; y off it counts too.
  fixes = LocateWindows(c, OneWindow(c, 1, 4.5, 0.1), options, &notes);
  EXPECT_TRUE(fixes[0].off_psd.empty());
  fixes = LocateWindows(c, OneWindow(c, 2, 0.1, -4.6), options, &notes);
  EXPECT_EQ(FixStatus(fixes[0]), "excluded:6");
  // All clean: ok, 3 emitters.
  fixes = LocateWindows(c, OneWindow(c, -1, 0, 0), options, &notes);
  EXPECT_EQ(FixStatus(fixes[0]), "ok");
  EXPECT_EQ(fixes[0].fix.emitters_used, 3);
  // No fix left: the reason, and the excluded emitters.
  calib::Calibration one = c;
  one.emitters.resize(1);
  fixes = LocateWindows(one, OneWindow(one, 0, 2147.0, 0), options, &notes);  // near the int32 nm limit
  EXPECT_EQ(FixStatus(fixes[0]), "no_fix");
  EXPECT_EQ(fixes[0].detail, "emitter 2 off the PSD (x 2147.000 mm y 0.000 mm); no valid emitter in this window");
  EXPECT_EQ(FixCsvLine(fixes[0]).find("nan"), std::string::npos) << FixCsvLine(fixes[0]);
}

TEST(LocateInput, PsdLengthMustMatchTheCalibration) {
  calib::Calibration c = ThreeEmitterCalibration();
  LocateFlags flags;
  flags.psd_length_mm = {9.0, 9.0};
  std::vector<std::string> notes;
  EXPECT_EQ(ToLocateOptions(flags, c, &notes).psd_length_y_mm, 9.0);
  EXPECT_TRUE(notes.empty());
  flags.psd_length_mm = {10.0, 9.0};
  EXPECT_EQ(ErrorOf([&] { ToLocateOptions(flags, c, &notes); }),
            "--psd-length-mm: 10 x 9 mm is not the PSD the calibration was made for (9 x 9 mm, calib.toml "
            "[receiver] psd_length_*_mm)");
  flags.psd_length_mm = {0.0, 9.0};
  EXPECT_EQ(ErrorOf([&] { ToLocateOptions(flags, c, &notes); }), "--psd-length-mm: both lengths must be > 0 mm");
  // An old calib.toml without the keys: no check, a note; the flag still bounds the impacts.
  c.psd_length_x_mm = c.psd_length_y_mm = NAN;
  flags.psd_length_mm = {10.0, 8.0};
  const LocateOptions o = ToLocateOptions(flags, c, &notes);
  EXPECT_EQ(o.psd_length_x_mm, 10.0);
  EXPECT_EQ(o.psd_length_y_mm, 8.0);
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("the PSD check is skipped"), std::string::npos) << notes[0];
  notes.clear();
  EXPECT_TRUE(std::isinf(ToLocateOptions(LocateFlags{}, c, &notes).psd_length_x_mm));
  EXPECT_EQ(notes.size(), 1u);
}

}  // namespace
}  // namespace vlp::locate
