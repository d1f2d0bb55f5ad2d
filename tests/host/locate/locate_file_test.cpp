#include "vlp/locate/locate_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "markdown_table.h"  // tests/host/rows
#include "vlp/common/error.h"
#include "vlp/impact/impact_point.h"
#include "vlp/locate/locate_flags.h"
#include "vlp/receiver/measurement.h"
#include "vlp/rows/impact_row_codec.h"
#include "support/temp_path.h"

namespace vlp::locate {
namespace {

using test_support::TempPath;

void WriteText(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
}

calib::Calibration TwoEmitterCalibration() {
  calib::Calibration c;
  c.intrinsics = {8.0, 0.05, -0.03, 1e-3, 0.0};
  c.misalignment = {0.01, -0.005, 0.02};
  c.emitters = {{"2", {0, 0, 2950}}, {"4", {600, 600, 2950}}};
  c.plane_z_mm = 100.0;
  return c;
}

TEST(LocateFile, CalibrationRoundTripsThroughToml) {
  const std::string path = TempPath("calib.toml");
  calib::Calibration c = TwoEmitterCalibration();
  c.warnings = {"k1 sits on its bound"};
  calib::WriteCalibration(path, c);
  const calib::Calibration back = calib::ReadCalibration(path);
  EXPECT_DOUBLE_EQ(back.intrinsics.k1, c.intrinsics.k1);
  EXPECT_NEAR(back.misalignment.gamma_rad, c.misalignment.gamma_rad, 1e-15);
  ASSERT_EQ(back.emitters.size(), 2u);
  EXPECT_EQ(back.emitters[1].id, "4");
  EXPECT_DOUBLE_EQ(back.emitters[1].xyz_mm[1], 600.0);
  ASSERT_EQ(back.warnings.size(), 1u);
}

TEST(LocateFile, UnknownCalibrationKeyNamesFileAndKey) {
  const std::string path = TempPath("bad.toml");
  WriteText(path,
            "[receiver]\nf_mm=8.0\ncx_mm=0.0\ncy_mm=0.0\nk1_per_mm2=0.0\nalpha_deg=0.0\nbeta_deg=0.0\n"
            "gamma_deg=0.0\nplane_z_mm=0.0\nfocal=3.0\n[[emitter]]\nid=1\nx_mm=0.0\ny_mm=0.0\nz_mm=1.0\n");
  try {
    calib::ReadCalibration(path);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(path + ":10: [receiver] focal: unknown key"), std::string::npos) << e.what();
  }
}

TEST(LocateFile, LocatesWindowsAndSkipsFlaggedRows) {
  const calib::Calibration c = TwoEmitterCalibration();
  const ReceiverModel m = ModelFromCalibration(c);
  const geometry::Pose<double> truth{200, -150, 100, -1.57, 0, 0};
  double x2, y2, x4, y4;
  ASSERT_TRUE(geometry::ProjectToPsd(m.intrinsics, m.misalignment, truth, c.emitters[0].xyz_mm, &x2, &y2));
  ASSERT_TRUE(geometry::ProjectToPsd(m.intrinsics, m.misalignment, truth, c.emitters[1].xyz_mm, &x4, &y4));
  std::ostringstream csv;
  csv << std::fixed;
  csv.precision(6);  // the rows' resolution: 1 nm
  csv << "window,t_s,emitter,frequency_hz,x_mm,y_mm,amplitude,snr_db,flags,extra\n"
      << "0,0.0,2,50000,"<< x2 << "," << y2 << ",1,60,0,a\n"
      << "0,0.0,4,70000," << x4 << "," << y4 << ",1,60,0,b\n"
      << "1,0.1,2,50000," << x2 << "," << y2 << ",1,60,0,c\n"
      << "1,0.1,4,70000,0,0,1,60,12,d\n"
      << "1,0.1,9,90000,0.1,0.1,1,60,0,e\n";
  const std::string path = TempPath("impacts.csv");
  WriteText(path, csv.str());
  LocateOptions options;
  options.height_mm = 100.0;
  std::vector<std::string> notes;
  const auto fixes = LocateWindows(c, GroupByWindow(rows::ReadImpactRows(path)), options, &notes);
  ASSERT_EQ(fixes.size(), 2u);
  ASSERT_TRUE(fixes[0].fix.ok) << fixes[0].fix.error;
  // Impact points at the rows' 1 nm: about 0.2 um at the receiver per 0.5 nm.
  EXPECT_NEAR(fixes[0].fix.pose.x_mm, 200, 1e-3);
  EXPECT_NEAR(fixes[0].fix.pose.y_mm, -150, 1e-3);
  EXPECT_FALSE(fixes[1].fix.ok);  // emitter 4 flagged, 9 unknown, no yaw given
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("'9'"), std::string::npos);
  std::ostringstream out;
  WriteFixesCsv(out, fixes);
  EXPECT_EQ(out.str().substr(0, 55), "window,t_s,x_mm,y_mm,z_mm,yaw_deg,roll_deg,pitch_deg,em");
}

// An impact point off the 9 mm PSD (x = 6 mm, e.g. a reflection's light on
// the anodes' far side) is flagged off_psd by the core and no longer moves a
// fix; the same row unflagged (what the core gave before) pulls it away.
TEST(LocateFile, OffPsdImpactDoesNotMoveTheFix) {
  calib::Calibration c = TwoEmitterCalibration();
  c.emitters.push_back({"7", {-600, 300, 2950}});
  const ReceiverModel m = ModelFromCalibration(c);
  const geometry::Pose<double> truth{200, -150, 100, -1.57, 0, 0};
  double x2, y2, x4, y4;
  ASSERT_TRUE(geometry::ProjectToPsd(m.intrinsics, m.misalignment, truth, c.emitters[0].xyz_mm, &x2, &y2));
  ASSERT_TRUE(geometry::ProjectToPsd(m.intrinsics, m.misalignment, truth, c.emitters[1].xyz_mm, &x4, &y4));
  // The core's impact point and flag for anode currents of a spot at
  // (6, 0) mm: the pin-cushion split (1 +- 2x/L)/4 at y = 0.
  const double u = 2 * 6.0 / 9.0;
  const int64_t w[kChannels] = {std::llround(1e6 * (1 - u)), std::llround(1e6 * (1 + u)),
                                std::llround(1e6 * (1 + u)), std::llround(1e6 * (1 - u))};
  const impact::ImpactPoint off = impact::ImpactFromCurrents(w, 4500000, 4500000);
  ASSERT_TRUE(off.valid);
  ASSERT_TRUE(off.off_psd);
  ASSERT_NEAR(off.x_nm, 6000000, 1);
  auto row = [](uint32_t window, uint16_t emitter, int32_t x_nm, int32_t y_nm, uint16_t flags) {
    rows::ImpactRow r;
    r.window = window;
    r.emitter = emitter;
    r.x_nm = x_nm;
    r.y_nm = y_nm;
    r.flags = flags;
    return r;
  };
  auto nm = [](double mm) { return static_cast<int32_t>(std::lround(mm * 1e6)); };
  std::vector<rows::ImpactRow> rows;
  for (uint32_t window = 0; window < 3; ++window) {
    rows.push_back(row(window, 2, nm(x2), nm(y2), 0));
    rows.push_back(row(window, 4, nm(x4), nm(y4), 0));
  }
  rows.push_back(row(1, 7, off.x_nm, off.y_nm, off.off_psd ? kFlagOffPsd : 0));
  rows.push_back(row(2, 7, off.x_nm, off.y_nm, 0));
  LocateOptions options;
  options.height_mm = 100.0;
  std::vector<std::string> notes;
  const auto fixes = LocateWindows(c, GroupByWindow(rows), options, &notes);
  ASSERT_EQ(fixes.size(), 3u);
  ASSERT_TRUE(fixes[0].fix.ok) << fixes[0].fix.error;
  ASSERT_TRUE(fixes[1].fix.ok) << fixes[1].fix.error;
  EXPECT_NEAR(fixes[0].fix.pose.x_mm, 200, 1e-3);
  EXPECT_EQ(fixes[1].fix.emitters_used, 2);
  EXPECT_EQ(fixes[1].fix.pose.x_mm, fixes[0].fix.pose.x_mm);
  EXPECT_EQ(fixes[1].fix.pose.y_mm, fixes[0].fix.pose.y_mm);
  EXPECT_EQ(fixes[1].fix.pose.yaw_rad, fixes[0].fix.pose.yaw_rad);
  // Unflagged (as before the flag), the same row spoils the window: the solve
  // either fails or lands more than 10 mm away (which one depends on the
  // optimiser's path, so on the build's floating-point code).
  EXPECT_TRUE(!fixes[2].fix.ok || std::hypot(fixes[2].fix.pose.x_mm - 200, fixes[2].fix.pose.y_mm + 150) > 10.0)
      << fixes[2].fix.pose.x_mm << ", " << fixes[2].fix.pose.y_mm;
}

TEST(LocateFile, RowsBeyondTheThresholdAngleAreNotUsed) {
  const calib::Calibration c = TwoEmitterCalibration();
  const ReceiverModel m = ModelFromCalibration(c);
  // Under emitter 2: it is near the axis, emitter 4 (600, 600 mm off) at ~16 deg.
  const geometry::Pose<double> truth{0, 0, 100, 0.3, 0, 0};
  double x2, y2, x4, y4;
  ASSERT_TRUE(geometry::ProjectToPsd(m.intrinsics, m.misalignment, truth, c.emitters[0].xyz_mm, &x2, &y2));
  ASSERT_TRUE(geometry::ProjectToPsd(m.intrinsics, m.misalignment, truth, c.emitters[1].xyz_mm, &x4, &y4));
  const double incidence4_deg = geometry::IncidenceAngle(m.intrinsics, x4, y4) * 57.29577951308232;
  ASSERT_GT(incidence4_deg, 15.0);
  ASSERT_LT(geometry::IncidenceAngle(m.intrinsics, x2, y2) * 57.29577951308232, 2.0);
  std::ostringstream csv;
  csv << std::fixed;
  csv.precision(6);  // the rows' resolution: 1 nm
  csv << "window,t_s,emitter,x_mm,y_mm,flags\n"
      << "0,0.0,2," << x2 << "," << y2 << ",0\n"
      << "0,0.0,4," << x4 << "," << y4 << ",0\n";
  const std::string path = TempPath("impacts_boundary.csv");
  WriteText(path, csv.str());
  LocateOptions options;
  options.height_mm = 100.0;
  std::vector<std::string> notes;
  auto fixes = LocateWindows(c, GroupByWindow(rows::ReadImpactRows(path)), options, &notes);
  ASSERT_TRUE(fixes[0].fix.ok) << fixes[0].fix.error;
  EXPECT_EQ(fixes[0].fix.emitters_used, 2);
  EXPECT_TRUE(notes.empty());
  // A threshold angle below emitter 4's incidence: it is left out, and
  // with one emitter and no yaw there is no fix.
  options.max_incidence_rad = (incidence4_deg - 0.5) / 57.29577951308232;
  fixes = LocateWindows(c, GroupByWindow(rows::ReadImpactRows(path)), options, &notes);
  EXPECT_FALSE(fixes[0].fix.ok);
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("emitter '4': rows beyond the"), std::string::npos) << notes[0];
  // With the yaw known, emitter 2 alone places the receiver.
  notes.clear();
  options.yaw_known = true;
  options.yaw_rad = 0.3;
  fixes = LocateWindows(c, GroupByWindow(rows::ReadImpactRows(path)), options, &notes);
  ASSERT_TRUE(fixes[0].fix.ok) << fixes[0].fix.error;
  EXPECT_EQ(fixes[0].fix.emitters_used, 1);
  EXPECT_NEAR(fixes[0].fix.pose.x_mm, 0, 1e-3);
  EXPECT_NEAR(fixes[0].fix.pose.y_mm, 0, 1e-3);
}

TEST(LocateFlags, MaxIncidenceIsCheckedAndConverted) {
  const calib::Calibration c = TwoEmitterCalibration();
  LocateFlags flags;
  EXPECT_TRUE(std::isinf(ToLocateOptions(flags, c).max_incidence_rad));
  flags.max_incidence_deg = 45.0;
  EXPECT_NEAR(ToLocateOptions(flags, c).max_incidence_rad, M_PI / 4, 1e-15);
  for (const double bad : {0.0, -3.0, 90.0, 120.0}) {
    flags.max_incidence_deg = bad;
    try {
      ToLocateOptions(flags, c);
      FAIL() << bad;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("--max-incidence-deg"), std::string::npos) << e.what();
    }
  }
}

TEST(LocateFile, TruncatedImpactFileIsAnError) {
  const std::string path = TempPath("truncated.csv");
  WriteText(path, "window,t_s,emitter,x_mm,y_mm,flags\n0,0.0,2,0.1\n");
  EXPECT_THROW(rows::ReadImpactRows(path), Error);
  WriteText(path, "window,t_s,emitter,x_mm,flags\n0,0.0,2,0.1,0\n");
  try {
    rows::ReadImpactRows(path);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), path + ": missing column 'y_mm'");
  }
  // An integer column beyond its field (found by impacts_fuzzer: UB before), and no exponent form.
  WriteText(path, "window,t_s,emitter,x_mm,y_mm,flags\n4294967296,0.0,2,0.1,0.2,0\n");
  try {
    rows::ReadImpactRows(path);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), path + ": line 2, column 'window': out of range: '4294967296'");
  }
  WriteText(path, "window,t_s,emitter,x_mm,y_mm,flags\n1e41,0.0,2,0.1,0.2,0\n");
  try {
    rows::ReadImpactRows(path);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), path + ": line 2, column 'window': not an integer: '1e41'");
  }
}

}  // namespace
}  // namespace vlp::locate

namespace vlp::locate {
namespace {

// docs/fixes-csv.md's column table is FixColumns(), and the header is built from it.
TEST(FixesCsvDoc, ColumnTableIsTheWriters) {
  const auto table = test_docs::MarkdownTable(VLP_SOURCE_DIR "/docs/fixes-csv.md", "## Columns");
  ASSERT_FALSE(table.empty());
  EXPECT_EQ(table[0], (std::vector<std::string>{"column", "unit", "format", "meaning"}));
  ASSERT_EQ(table.size() - 1, FixColumns().size());
  std::string header;
  for (size_t i = 0; i < FixColumns().size(); ++i) {
    const FixColumn& c = FixColumns()[i];
    const std::vector<std::string> want = {c.name, c.unit, c.printf_format ? c.printf_format : "text", c.meaning};
    EXPECT_EQ(table[i + 1], want) << "docs/fixes-csv.md row " << i + 1;
    header += (i ? "," : "") + table[i + 1][0];
  }
  EXPECT_EQ(FixesCsvHeader(), header + "\n");
  std::ostringstream out;
  WriteFixesCsv(out, {});
  EXPECT_EQ(out.str(), header + "\n");
}

}  // namespace
}  // namespace vlp::locate
