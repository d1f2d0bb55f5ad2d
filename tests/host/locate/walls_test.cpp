// calib.toml [[wall]] in vlp locate: impact points shifted by a wall panel
// (the shift vlp_optics predicts for the true pose, the simulator's model)
// are located where the receiver is once the calibration knows the wall;
// without it the same rows give a fix far outside its own sigma, and with a
// guessed reflectance the error stays inside the sigma that the guess's
// uncertainty adds.
#include <gtest/gtest.h>

#include <cmath>

#include "vlp/locate/locate_file.h"
#include "vlp/optics/wall_reflection.h"

namespace vlp::locate {
namespace {

constexpr double kLength = 9.0;

calib::Calibration FourEmitters() {
  calib::Calibration c;
  c.intrinsics = {8.0, 0.05, -0.03, 1e-3, 0.0};
  c.misalignment = {0.01, -0.005, 0.02};
  c.emitters = {{"1", {-500, -500, 3000}}, {"2", {500, -500, 3000}}, {"3", {500, 500, 3000}}, {"4", {-500, 500, 3000}}};
  c.plane_z_mm = 0.0;
  c.psd_length_x_mm = c.psd_length_y_mm = kLength;
  return c;
}

optics::WallPanel Panel(double reflectance, double sigma) {
  optics::WallPanel w;
  w.corner_mm = {350, -650, 2300};
  w.edge_u_mm = {400, 0, 0};
  w.edge_v_mm = {0, 0, 650};
  w.reflectance = reflectance;
  w.reflectance_sigma = sigma;
  return w;
}

// One window of exact impact rows: each emitter's direct spot plus the true
// wall's shift (reflectance 0.5), at 40 dB SNR (an impact sigma of ~0.5 um).
ImpactWindow ShiftedWindow(const calib::Calibration& c, const geometry::Pose<double>& truth, double* largest_shift_mm) {
  const optics::Optics rx{c.intrinsics, c.misalignment, kLength, kLength};
  ImpactWindow w{0, 0, {}, 2000};
  *largest_shift_mm = 0;
  for (const auto& e : c.emitters) {
    const optics::LambertianSource source{{e.xyz_mm[0], e.xyz_mm[1], e.xyz_mm[2]}, {0, 0, -1}, 60.0};
    const auto direct = optics::DirectSpot(source, rx, truth);
    EXPECT_TRUE(direct.has_value()) << e.id;
    if (!direct) continue;
    const optics::ReflectionShift s = optics::WallShift(source, rx, truth, {Panel(0.5, 0)});
    *largest_shift_mm = std::max(*largest_shift_mm, std::hypot(s.dx_mm, s.dy_mm));
    rows::ImpactRow r;
    r.emitter = static_cast<uint16_t>(std::stoi(e.id));
    r.x_nm = static_cast<int32_t>(std::lround((direct->x_mm + s.dx_mm) * 1e6));
    r.y_nm = static_cast<int32_t>(std::lround((direct->y_mm + s.dy_mm) * 1e6));
    r.amplitude_q8 = 256 * 4000;
    r.snr_cb = 4000;
    w.rows.push_back(r);
  }
  return w;
}

struct Outcome {
  WindowFix fix;
  double error_mm, error_sigmas;
};

Outcome LocateWith(const calib::Calibration& c, const ImpactWindow& w, const geometry::Pose<double>& truth) {
  LocateOptions options;
  options.level = true;
  options.height_mm = truth.z_mm;
  options.psd_length_x_mm = options.psd_length_y_mm = kLength;
  std::vector<std::string> notes;
  const std::vector<WindowFix> fixes = LocateWindows(c, {w}, options, &notes);
  EXPECT_EQ(fixes.size(), 1u);
  const WindowFix& f = fixes.at(0);
  const double dx = f.fix.pose.x_mm - truth.x_mm, dy = f.fix.pose.y_mm - truth.y_mm;
  return {f, std::hypot(dx, dy),
          std::sqrt(dx * dx / f.fix.covariance(0, 0) + dy * dy / f.fix.covariance(1, 1))};
}

TEST(LocateWalls, TheKnownWallsShiftIsRemoved) {
  const geometry::Pose<double> truth{150, -260, 0, 0.3, 0, 0};
  calib::Calibration c = FourEmitters();
  double shift = 0;
  const ImpactWindow w = ShiftedWindow(c, truth, &shift);
  ASSERT_EQ(w.rows.size(), 4u);
  ASSERT_GT(shift, 0.005) << "the wall does not shift these impacts: the test's geometry is wrong";

  const Outcome blind = LocateWith(c, w, truth);
  // Unmodelled, the shift is many sigmas: rejected, or (the hazard) a bad fix.
  EXPECT_TRUE(blind.fix.verdict != Verdict::kOk || blind.error_sigmas > 5)
      << FixStatus(blind.fix) << " error " << blind.error_mm << " mm";
  EXPECT_GT(blind.error_mm, 1.0);

  c.walls = {Panel(0.5, 0)};
  const Outcome known = LocateWith(c, w, truth);
  EXPECT_EQ(known.fix.verdict, Verdict::kOk) << WhyNotLocated(known.fix);
  EXPECT_LT(known.error_mm, 0.01);  // what is left is the impacts' 1 nm rounding

  c.walls = {Panel(0.4, 0.15)};
  const Outcome guessed = LocateWith(c, w, truth);
  EXPECT_EQ(guessed.fix.verdict, Verdict::kOk) << WhyNotLocated(guessed.fix);
  EXPECT_LT(guessed.error_sigmas, 3.0) << guessed.error_mm << " mm";
  EXPECT_LT(guessed.error_mm, blind.error_mm / 3);
  EXPECT_GT(guessed.fix.fix.covariance(0, 0), known.fix.fix.covariance(0, 0));  // the guess's uncertainty counts
}

TEST(LocateWalls, WithoutThePsdSizeTheWallsAreNotModelledAndSaySo) {
  calib::Calibration c = FourEmitters();
  c.psd_length_x_mm = c.psd_length_y_mm = NAN;
  c.walls = {Panel(0.5, 0)};
  std::vector<std::string> notes;
  LocateWindows(c, {}, LocateOptions{}, &notes);
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("walls are not modelled"), std::string::npos) << notes[0];
}

}  // namespace
}  // namespace vlp::locate
