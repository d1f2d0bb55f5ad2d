#include "vlp/optics/wall_reflection.h"

#include <algorithm>
#include <cmath>

#include "vlp/geometry/angle_units.h"
#include "vlp/geometry/receiver_model.h"
#include "vlp/optics/lambertian.h"
#include "vlp/reference/impact_reference.h"

namespace vlp::optics {
namespace {

using vlp::geometry::kRadiansPerDegree;

Vec3 Normalized(const Vec3& v) {
  const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  return {v[0] / n, v[1] / n, v[2] / n};
}

// Anode currents (per unit emitted power) of a spot: its gain split over the
// corners as the pin-cushion PSD splits it.
void AddCurrents(const Optics& rx, const Spot& s, double scale, double current[kChannels]) {
  double share[kChannels];
  reference::CornerSplit(s.x_mm, s.y_mm, rx.psd_length_x_mm, rx.psd_length_y_mm, share);
  for (size_t c = 0; c < kChannels; ++c) current[c] += scale * s.gain * share[c];
}

}  // namespace

double AngleBetweenRad(const Vec3& a, const Vec3& b) {
  const Vec3 ua = Normalized(a), ub = Normalized(b);
  const double c = ua[0] * ub[0] + ua[1] * ub[1] + ua[2] * ub[2];
  return std::acos(std::clamp(c, -1.0, 1.0));
}

bool OnPsd(double x_mm, double y_mm, double length_x_mm, double length_y_mm) {
  return x_mm >= -length_x_mm / 2 && x_mm <= length_x_mm / 2 && y_mm >= -length_y_mm / 2 &&
         y_mm <= length_y_mm / 2;
}

bool ImageOnPsd(const Optics& rx, const geometry::Pose<double>& pose, const Vec3& p_world, double* x_mm,
                double* y_mm, double* incidence_rad, double* distance_mm) {
  double p[3];
  geometry::EmitterInPsdFrame(rx.misalignment, pose, p_world.data(), p);
  if (!(p[2] > 0.0)) return false;
  *distance_mm = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
  *incidence_rad = std::acos(p[2] / *distance_mm);
  if (!geometry::ProjectToPsd(rx.intrinsics, rx.misalignment, pose, p_world.data(), x_mm, y_mm)) return false;
  return OnPsd(*x_mm, *y_mm, rx.psd_length_x_mm, rx.psd_length_y_mm);
}

std::optional<Spot> DirectSpot(const LambertianSource& e, const Optics& rx, const geometry::Pose<double>& pose) {
  Spot s;
  double incidence = 0, d = 0;
  if (!ImageOnPsd(rx, pose, e.position_mm, &s.x_mm, &s.y_mm, &incidence, &d)) return std::nullopt;
  const Vec3 to_rx{pose.x_mm - e.position_mm[0], pose.y_mm - e.position_mm[1], pose.z_mm - e.position_mm[2]};
  const double m = LambertianOrder(e.half_power_angle_deg * kRadiansPerDegree);
  s.gain = LosGain(m, rx.aperture_area_mm2, d, AngleBetweenRad(e.normal, to_rx), incidence, M_PI / 2);
  if (!(s.gain > 0.0)) return std::nullopt;
  return s;
}

std::vector<Spot> WallSpots(const LambertianSource& e, const Optics& rx, const geometry::Pose<double>& pose,
                            const WallPanel& w) {
  std::vector<Spot> spots;
  const double m = LambertianOrder(e.half_power_angle_deg * kRadiansPerDegree);
  const Vec3 nu = w.edge_u_mm, nv = w.edge_v_mm;
  Vec3 normal{nu[1] * nv[2] - nu[2] * nv[1], nu[2] * nv[0] - nu[0] * nv[2], nu[0] * nv[1] - nu[1] * nv[0]};
  const double cross_norm = std::sqrt(normal[0] * normal[0] + normal[1] * normal[1] + normal[2] * normal[2]);
  const double patch_area = cross_norm / (w.patches_u * w.patches_v);
  // Face the wall's normal towards the emitter.
  const Vec3 to_e{e.position_mm[0] - w.corner_mm[0], e.position_mm[1] - w.corner_mm[1],
                  e.position_mm[2] - w.corner_mm[2]};
  if (normal[0] * to_e[0] + normal[1] * to_e[1] + normal[2] * to_e[2] < 0) normal = {-normal[0], -normal[1], -normal[2]};
  for (int iu = 0; iu < w.patches_u; ++iu) {
    for (int iv = 0; iv < w.patches_v; ++iv) {
      const double a = (iu + 0.5) / w.patches_u, b = (iv + 0.5) / w.patches_v;
      const Vec3 p{w.corner_mm[0] + a * nu[0] + b * nv[0], w.corner_mm[1] + a * nu[1] + b * nv[1],
                   w.corner_mm[2] + a * nu[2] + b * nv[2]};
      // LED -> patch: eq. 1 with the patch as the receiving area.
      const Vec3 e_to_p{p[0] - e.position_mm[0], p[1] - e.position_mm[1], p[2] - e.position_mm[2]};
      const double d1 = std::sqrt(e_to_p[0] * e_to_p[0] + e_to_p[1] * e_to_p[1] + e_to_p[2] * e_to_p[2]);
      const double phi1 = AngleBetweenRad(e.normal, e_to_p);
      const double psi1 = AngleBetweenRad(normal, {-e_to_p[0], -e_to_p[1], -e_to_p[2]});
      const double h1 = LosGain(m, patch_area, d1, phi1, psi1, M_PI / 2);
      if (h1 <= 0.0) continue;
      // patch -> receiver: Lambertian (m = 1) re-emission of reflectance * power.
      Spot s;
      double psi2 = 0, d2 = 0;
      if (!ImageOnPsd(rx, pose, p, &s.x_mm, &s.y_mm, &psi2, &d2)) continue;
      const double phi2 = AngleBetweenRad(normal, {pose.x_mm - p[0], pose.y_mm - p[1], pose.z_mm - p[2]});
      const double h2 = LosGain(1.0, rx.aperture_area_mm2, d2, phi2, psi2, M_PI / 2);
      s.gain = h1 * w.reflectance * h2;
      if (s.gain > 0.0) spots.push_back(s);
    }
  }
  return spots;
}

ReflectionShift WallShift(const LambertianSource& e, const Optics& rx, const geometry::Pose<double>& pose,
                          const std::vector<WallPanel>& walls) {
  ReflectionShift shift;
  const auto direct = DirectSpot(e, rx, pose);
  if (!direct) return shift;
  shift.valid = true;
  double direct_current[kChannels] = {};
  AddCurrents(rx, *direct, 1.0, direct_current);
  // Each wall's currents per unit reflectance: the shift is then a cheap
  // function of the reflectances, differentiated numerically below.
  std::vector<std::array<double, kChannels>> per_wall(walls.size());
  double wall_gain = 0;
  for (size_t j = 0; j < walls.size(); ++j) {
    per_wall[j].fill(0.0);
    WallPanel unit = walls[j];
    unit.reflectance = 1.0;
    for (const Spot& s : WallSpots(e, rx, pose, unit)) {
      AddCurrents(rx, s, 1.0, per_wall[j].data());
      wall_gain += walls[j].reflectance * s.gain;
    }
  }
  const auto impact = [&](size_t moved, double delta) {
    double current[kChannels];
    for (size_t c = 0; c < kChannels; ++c) {
      current[c] = direct_current[c];
      for (size_t j = 0; j < walls.size(); ++j)
        current[c] += (walls[j].reflectance + (j == moved ? delta : 0.0)) * per_wall[j][c];
    }
    return reference::ImpactFromCurrents(current, rx.psd_length_x_mm, rx.psd_length_y_mm);
  };
  const reference::ImpactMm alone = reference::ImpactFromCurrents(direct_current, rx.psd_length_x_mm, rx.psd_length_y_mm);
  const reference::ImpactMm with = impact(walls.size(), 0.0);
  shift.dx_mm = with.x_mm - alone.x_mm;
  shift.dy_mm = with.y_mm - alone.y_mm;
  shift.reflected_fraction = wall_gain / (direct->gain + wall_gain);
  for (size_t j = 0; j < walls.size(); ++j) {
    const double sigma = walls[j].reflectance_sigma;
    if (!(sigma > 0.0)) continue;
    const double h = 1e-4;  // the shift is nearly linear in the reflectance: a central difference is exact enough
    const reference::ImpactMm up = impact(j, h), down = impact(j, -h);
    const double gx = (up.x_mm - down.x_mm) / (2 * h) * sigma, gy = (up.y_mm - down.y_mm) / (2 * h) * sigma;
    shift.sigma_xx_mm2 += gx * gx;
    shift.sigma_xy_mm2 += gx * gy;
    shift.sigma_yy_mm2 += gy * gy;
  }
  return shift;
}

}  // namespace vlp::optics
