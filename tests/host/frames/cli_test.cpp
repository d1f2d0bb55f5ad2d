// `vlp locate --frames frames.toml` through the executable: the body pose in
// the output frame for a robot at a known pose, the CSV equal to the library's
// transform of the same fixes, unchanged output without --frames, and a bad
// frames.toml refused in one line with nothing written.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>
#include <sstream>

#include "support/temp_path.h"
#include "support/vlp_command.h"
#include "vlp/calib/calibration_file.h"
#include "vlp/common/csv_table.h"
#include "vlp/frames/frames_file.h"
#include "vlp/frames/pose_covariance.h"
#include "vlp/geometry/angle_units.h"
#include "vlp/locate/impacts_file.h"
#include "vlp/locate/locate_file.h"
#include "vlp/locate/locate_flags.h"

namespace vlp::locate {
namespace {

using geometry::kDegreesPerRadian;
using geometry::kRadiansPerDegree;
using test_support::ReadFile;
using test_support::RunVlp;
using test_support::TempPath;
using test_support::WriteTempFile;

calib::Calibration FourEmitters() {
  calib::Calibration c;
  c.intrinsics = {8.0, 0.05, -0.03, 1e-3, 0.0};
  c.misalignment = {0.01, -0.005, 0.02};
  c.emitters = {{"2", {0, 0, 2950}}, {"4", {900, 800, 2950}}, {"6", {-900, 700, 2900}}, {"8", {300, -900, 2950}}};
  c.plane_z_mm = 100.0;
  c.psd_length_x_mm = c.psd_length_y_mm = 9.0;
  return c;
}

// The sensor's true poses, level (fixes with --level).
std::vector<geometry::Pose<double>> Truth() {
  return {{100, 200, 100, 0.3, 0, 0}, {-250, 80, 100, -2.0, 0, 0}, {400, -300, 100, 1.4, 0, 0}};
}

std::string Impacts(const calib::Calibration& c) {
  std::string csv = "window,t_s,emitter,x_mm,y_mm,flags\n";
  const auto truth = Truth();
  for (size_t w = 0; w < truth.size(); ++w) {
    for (const auto& e : c.emitters) {
      double x = 0, y = 0;
      EXPECT_TRUE(geometry::ProjectToPsd(c.intrinsics, c.misalignment, truth[w], e.xyz_mm, &x, &y));
      char line[128];
      std::snprintf(line, sizeof line, "%zu,%zu.0,%s,%.6f,%.6f,0\n", w, w, e.id.c_str(), x, y);
      csv += line;
    }
  }
  return csv;
}

const char* kFrames = R"([output]
axes = "ned"
origin_site_mm = [1000, -500, 0]
yaw_deg = 30

[mount]
lever_arm_mm = [150, -40, 60]
rotation_deg = [90, 0, 0]
)";

Eigen::Matrix3d Rz(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix(); }

struct Files {
  std::string calib, impacts, frames;
};

Files Write(const std::string& name, const std::string& frames_text = kFrames) {
  const std::string calib = TempPath(name + "_calib.toml");
  calib::WriteCalibration(calib, FourEmitters());
  return {calib, WriteTempFile(name + ".csv", Impacts(FourEmitters())), WriteTempFile(name + "_frames.toml", frames_text)};
}

TEST(FramesCli, LocateWritesTheBodyPoseInTheNedOutputFrame) {
  const Files f = Write("ned");
  const std::string out_path = TempPath("ned_fixes.csv");
  std::string err;
  ASSERT_EQ(RunVlp("locate " + f.impacts + " --calib " + f.calib + " --level --frames " + f.frames + " --out " + out_path,
                   &err),
            0)
      << err;
  EXPECT_EQ(err, "");
  const CsvTable t = CsvTable::Read(out_path);
  const auto truth = Truth();
  ASSERT_EQ(t.num_rows(), truth.size());
  for (size_t row = 0; row < t.num_rows(); ++row) {
    // By hand, from the true sensor pose: sensor turned 90° on the body, its
    // lens at (150, -40, 60) mm in the FLU body; output yaw 30° at (1000, -500, 0).
    const auto& s = truth[row];
    const Eigen::Matrix3d r_site_body = Rz(s.yaw_rad) * Rz(90 * kRadiansPerDegree).transpose();
    const Eigen::Vector3d p_site_body = Eigen::Vector3d(s.x_mm, s.y_mm, s.z_mm) - r_site_body * Eigen::Vector3d(150, -40, 60);
    const Eigen::Vector3d enu = Rz(30 * kRadiansPerDegree).transpose() * (p_site_body - Eigen::Vector3d(1000, -500, 0));
    const double yaw_enu = s.yaw_rad - 90 * kRadiansPerDegree - 30 * kRadiansPerDegree;
    const double yaw_ned_deg = std::remainder(90 * kRadiansPerDegree - yaw_enu, 2 * geometry::kPi) * kDegreesPerRadian;
    EXPECT_NEAR(t.Number(row, t.Column("x_mm")), enu.y(), 2e-3) << row;  // north
    EXPECT_NEAR(t.Number(row, t.Column("y_mm")), enu.x(), 2e-3) << row;  // east
    EXPECT_NEAR(t.Number(row, t.Column("z_mm")), -enu.z(), 2e-3) << row;  // down
    EXPECT_NEAR(t.Number(row, t.Column("yaw_deg")), yaw_ned_deg, 1e-4) << row;
    EXPECT_NEAR(t.Number(row, t.Column("roll_deg")), 0, 1e-9) << row;
    EXPECT_NEAR(t.Number(row, t.Column("pitch_deg")), 0, 1e-9) << row;
    EXPECT_EQ(t.Text(row, t.Column("status")), "ok");
  }
}

TEST(FramesCli, TheCsvIsTheLibrarysTransformOfTheSameFixes) {
  const Files f = Write("library");
  std::string err, with, without;
  ASSERT_EQ(RunVlp("locate " + f.impacts + " --calib " + f.calib + " --level --frames " + f.frames, &err, &with), 0)
      << err;
  ASSERT_EQ(RunVlp("locate " + f.impacts + " --calib " + f.calib + " --level", &err, &without), 0) << err;

  const calib::Calibration c = calib::ReadCalibration(f.calib);
  LocateFlags flags;
  flags.level = true;
  LocateOptions options = ToLocateOptions(flags, c);
  std::vector<std::string> notes;
  auto fixes = LocateWindows(c, ReadImpactWindows(f.impacts), options, &notes);
  std::ostringstream plain, moved;
  WriteFixesCsv(plain, fixes);
  // Without --frames: the sensor pose in the site frame, as before.
  EXPECT_EQ(without, plain.str());
  const frames::FrameSetup setup = frames::ReadFrames(f.frames);
  for (auto& w : fixes) {
    const double sigma_yaw = std::sqrt(w.fix.covariance(3, 3));
    ApplyOutputFrame(setup, &w);
    EXPECT_NEAR(std::sqrt(w.fix.covariance(3, 3)), sigma_yaw, 1e-15);
  }
  WriteFixesCsv(moved, fixes);
  EXPECT_EQ(with, moved.str());
  EXPECT_NE(with, without);
}

TEST(FramesCli, ABadFramesFileIsOneLineAndNothingIsWritten) {
  const Files f = Write("bad", std::string(kFrames).replace(std::string(kFrames).find("\"ned\""), 5, "\"NED\""));
  const std::string out_path = TempPath("bad_fixes.csv");
  std::remove(out_path.c_str());
  std::string err, out;
  EXPECT_EQ(RunVlp("locate " + f.impacts + " --calib " + f.calib + " --frames " + f.frames + " --out " + out_path, &err,
                   &out),
            2);
  EXPECT_EQ(err, "vlp: error: " + f.frames + ":2: [output] axes: 'NED' is not one of enu, ned\n");
  EXPECT_EQ(ReadFile(out_path), "");
  EXPECT_EQ(out, "");

  const Files missing = Write("missing", "[output]\naxes = \"enu\"\norigin_site_mm = [0, 0, 0]\nyaw_deg = 0\n");
  EXPECT_EQ(RunVlp("locate " + missing.impacts + " --calib " + missing.calib + " --frames " + missing.frames, &err), 2);
  EXPECT_EQ(err.rfind("vlp: error: " + missing.frames + ":", 0), 0u) << err;
  EXPECT_NE(err.find("mount"), std::string::npos) << err;
  EXPECT_EQ(err.find('\n'), err.size() - 1) << err;

  // The frames file is an input: --out may not overwrite it.
  EXPECT_EQ(RunVlp("locate " + f.impacts + " --calib " + f.calib + " --frames " + f.frames + " --out " + f.frames, &err),
            2);
  EXPECT_NE(ReadFile(f.frames).find("[mount]"), std::string::npos);
}

TEST(FramesCli, ABodyAtPitch90LosesItsFixAndAWindowWithoutAPoseIsLeftAlone) {
  frames::FrameSetup setup;
  setup.mount.pitch_rad = 90 * kRadiansPerDegree;  // sensor pitched 90° on the body, seen level
  WindowFix w{7, 0.7, {}, {}};
  w.fix.ok = true;
  w.verdict = Verdict::kOk;
  w.fix.quality = 80;
  w.fix.covariance.setIdentity();
  ApplyOutputFrame(setup, &w);
  EXPECT_FALSE(w.fix.ok);
  EXPECT_EQ(w.verdict, Verdict::kNoFix);
  EXPECT_EQ(FixStatus(w), "no_fix");
  EXPECT_NE(w.detail.find("pitch is ±90 deg"), std::string::npos) << w.detail;
  EXPECT_EQ(w.fix.quality, 0);
  EXPECT_NE(w.fix.error.find("pitch is ±90 deg"), std::string::npos) << w.fix.error;
  EXPECT_TRUE(std::isnan(w.fix.pose.x_mm) && std::isnan(w.fix.pose.yaw_rad));
  EXPECT_EQ(w.fix.covariance, frames::PoseCovariance::Zero());

  WindowFix none{8, 0.8, {}, {}};
  const double nan = std::nan("");
  none.fix.error = "fewer than 2 emitters";
  none.fix.pose = {nan, nan, nan, nan, nan, nan};
  ApplyOutputFrame(frames::FrameSetup{}, &none);
  EXPECT_EQ(none.fix.error, "fewer than 2 emitters");
  EXPECT_TRUE(std::isnan(none.fix.pose.x_mm));
}

}  // namespace
}  // namespace vlp::locate
