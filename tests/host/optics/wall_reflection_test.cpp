// The wall model against what it claims: the shift eqs. (1)-(2) give is the
// photocurrent-weighted centroid of the spots (the pin-cushion split is
// linear in the spot position), it grows with the reflectance, vanishes
// without light off the wall, and its sigma is the shift's change per unit
// reflectance times reflectance_sigma.
#include "vlp/optics/wall_reflection.h"

#include <gtest/gtest.h>

#include <cmath>

namespace vlp::optics {
namespace {

// The faults bench's geometry (scenarios/faults/wall-reflection.toml): a
// panel beside the emitter at (500, -500, 3000), seen by a receiver near it.
const LambertianSource kEmitter{{500, -500, 3000}, {0, 0, -1}, 60.0};
WallPanel Panel(double reflectance) {
  WallPanel w;
  w.corner_mm = {350, -650, 2300};
  w.edge_u_mm = {400, 0, 0};
  w.edge_v_mm = {0, 0, 650};
  w.reflectance = reflectance;
  return w;
}
const geometry::Pose<double> kNearTheWall{150, -260, 0, 0.3, 0, 0};

TEST(WallShift, IsTheSpotsCentroidMinusTheDirectSpot) {
  const Optics rx;
  const auto direct = DirectSpot(kEmitter, rx, kNearTheWall);
  ASSERT_TRUE(direct.has_value());
  const auto wall = WallSpots(kEmitter, rx, kNearTheWall, Panel(0.5));
  ASSERT_GT(wall.size(), 10u) << "the panel is not in view: the test's geometry is wrong";
  double power = direct->gain, x = direct->gain * direct->x_mm, y = direct->gain * direct->y_mm;
  for (const Spot& s : wall) power += s.gain, x += s.gain * s.x_mm, y += s.gain * s.y_mm;
  const ReflectionShift shift = WallShift(kEmitter, rx, kNearTheWall, {Panel(0.5)});
  ASSERT_TRUE(shift.valid);
  EXPECT_NEAR(shift.dx_mm, x / power - direct->x_mm, 1e-12);
  EXPECT_NEAR(shift.dy_mm, y / power - direct->y_mm, 1e-12);
  EXPECT_NEAR(shift.reflected_fraction, 1 - direct->gain / power, 1e-12);
  EXPECT_GT(std::hypot(shift.dx_mm, shift.dy_mm), 0.005) << "a shift this small would not test anything";
}

TEST(WallShift, GrowsWithTheReflectanceAndVanishesWithout) {
  const Optics rx;
  const ReflectionShift none = WallShift(kEmitter, rx, kNearTheWall, {});
  ASSERT_TRUE(none.valid);
  EXPECT_EQ(none.dx_mm, 0.0);
  EXPECT_EQ(none.dy_mm, 0.0);
  const ReflectionShift black = WallShift(kEmitter, rx, kNearTheWall, {Panel(0.0)});
  EXPECT_EQ(black.dx_mm, 0.0);
  EXPECT_EQ(black.reflected_fraction, 0.0);
  const ReflectionShift quarter = WallShift(kEmitter, rx, kNearTheWall, {Panel(0.25)});
  const ReflectionShift half = WallShift(kEmitter, rx, kNearTheWall, {Panel(0.5)});
  // f / (1 + f) with f proportional to the reflectance: a little under twice.
  const double ratio = half.dx_mm / quarter.dx_mm;
  EXPECT_GT(ratio, 1.8);
  EXPECT_LT(ratio, 2.0);
  // Two panels' shares add (to first order).
  const ReflectionShift two = WallShift(kEmitter, rx, kNearTheWall, {Panel(0.25), Panel(0.25)});
  EXPECT_NEAR(two.dx_mm, half.dx_mm, 1e-12);
}

TEST(WallShift, NoShiftWithoutTheDirectSpotOrFromTheWallsBack) {
  const Optics rx;
  const ReflectionShift far = WallShift(kEmitter, rx, {-2000, 2000, 0, 0, 0, 0}, {Panel(0.5)});
  EXPECT_FALSE(far.valid);  // and the emitter itself is beyond the field of view
  // Behind the panel's plane (y < -650 mm), the receiver sees its unlit back.
  const ReflectionShift behind = WallShift(kEmitter, rx, {500, -900, 0, 0, 0, 0}, {Panel(0.5)});
  ASSERT_TRUE(behind.valid);
  EXPECT_EQ(behind.dx_mm, 0.0);
  EXPECT_EQ(behind.dy_mm, 0.0);
}

TEST(WallShift, SigmaIsTheShiftPerReflectanceTimesItsSigma) {
  const Optics rx;
  WallPanel known = Panel(0.5);
  known.reflectance_sigma = 0.1;
  const ReflectionShift s = WallShift(kEmitter, rx, kNearTheWall, {known});
  const ReflectionShift up = WallShift(kEmitter, rx, kNearTheWall, {Panel(0.6)});
  const ReflectionShift down = WallShift(kEmitter, rx, kNearTheWall, {Panel(0.4)});
  const double gx = (up.dx_mm - down.dx_mm) / 2, gy = (up.dy_mm - down.dy_mm) / 2;
  EXPECT_NEAR(std::sqrt(s.sigma_xx_mm2), std::abs(gx), 0.01 * std::abs(gx));
  EXPECT_NEAR(std::sqrt(s.sigma_yy_mm2), std::abs(gy), 0.01 * std::abs(gy) + 1e-9);
  EXPECT_NEAR(s.sigma_xy_mm2, gx * gy, 0.02 * std::abs(gx * gy) + 1e-15);
  EXPECT_EQ(WallShift(kEmitter, rx, kNearTheWall, {Panel(0.5)}).sigma_xx_mm2, 0.0);
}

}  // namespace
}  // namespace vlp::optics
