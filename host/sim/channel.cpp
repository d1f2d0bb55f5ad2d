#include "vlp/sim/channel.h"

#include <cmath>

#include "vlp/geometry/angle_units.h"
#include "vlp/geometry/receiver_model.h"
#include "vlp/sim/lambertian.h"
#include "vlp/sim/pin_cushion.h"

namespace vlp::sim {
namespace {

using vlp::geometry::kRadiansPerDegree;

// Where a world point images on the PSD, its incidence angle and distance.
bool Image(const Receiver& rx, const geometry::Pose<double>& pose, const std::array<double, 3>& p_world,
           double* x, double* y, double* incidence_rad, double* distance_mm) {
  double p[3];
  geometry::EmitterInPsdFrame(rx.misalignment, pose, p_world.data(), p);
  if (!(p[2] > 0.0)) return false;
  *distance_mm = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
  *incidence_rad = std::acos(p[2] / *distance_mm);
  if (!geometry::ProjectToPsd(rx.intrinsics, rx.misalignment, pose, p_world.data(), x, y)) return false;
  return OnPsd(*x, *y, rx.psd_length_x_mm, rx.psd_length_y_mm);
}

}  // namespace

LosGeometry LineOfSight(const Emitter& e, const Receiver& rx, const geometry::Pose<double>& pose) {
  LosGeometry g;
  const std::array<double, 3> to_rx{pose.x_mm - e.position_mm[0], pose.y_mm - e.position_mm[1],
                                    pose.z_mm - e.position_mm[2]};
  g.irradiance_deg = AngleBetweenRad(e.normal, to_rx) / kRadiansPerDegree;
  double incidence = 0.0, d = 0.0;
  g.visible = Image(rx, pose, e.position_mm, &g.x_mm, &g.y_mm, &incidence, &d);
  if (!g.visible) {
    // still report where it would image, if in front of the lens
    double p[3];
    geometry::EmitterInPsdFrame(rx.misalignment, pose, e.position_mm.data(), p);
    const double n = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    g.incidence_deg = std::acos(p[2] / n) / kRadiansPerDegree;
    if (p[2] > 0.0) geometry::ProjectToPsd(rx.intrinsics, rx.misalignment, pose, e.position_mm.data(), &g.x_mm, &g.y_mm);
    return g;
  }
  g.incidence_deg = incidence / kRadiansPerDegree;
  const double m = LambertianOrder(e.half_power_angle_deg * kRadiansPerDegree);
  g.gain = LosGain(m, rx.aperture_area_mm2, d, g.irradiance_deg * kRadiansPerDegree, incidence, M_PI / 2);
  return g;
}

std::optional<Spot> DirectSpot(const Emitter& e, const Receiver& rx, const geometry::Pose<double>& pose) {
  if (e.dark) return std::nullopt;
  const LosGeometry los = LineOfSight(e, rx, pose);
  if (!(los.visible && los.gain > 0.0)) return std::nullopt;
  return Spot{los.x_mm, los.y_mm, los.gain * e.power_w};
}

std::vector<Spot> Spots(const Emitter& e, const Receiver& rx, const geometry::Pose<double>& pose,
                        const std::optional<Wall>& wall) {
  std::vector<Spot> spots;
  if (const auto direct = DirectSpot(e, rx, pose)) spots.push_back(*direct);
  const auto reflected = WallSpots(e, rx, pose, wall);
  spots.insert(spots.end(), reflected.begin(), reflected.end());
  return spots;
}

std::vector<Spot> WallSpots(const Emitter& e, const Receiver& rx, const geometry::Pose<double>& pose,
                            const std::optional<Wall>& wall) {
  std::vector<Spot> spots;
  if (!wall || e.dark) return spots;
  const double m = LambertianOrder(e.half_power_angle_deg * kRadiansPerDegree);
  const auto& w = *wall;
  const std::array<double, 3> nu = w.edge_u_mm, nv = w.edge_v_mm;
  std::array<double, 3> normal{nu[1] * nv[2] - nu[2] * nv[1], nu[2] * nv[0] - nu[0] * nv[2],
                               nu[0] * nv[1] - nu[1] * nv[0]};
  const double cross_norm = std::sqrt(normal[0] * normal[0] + normal[1] * normal[1] + normal[2] * normal[2]);
  const double patch_area = cross_norm / (w.patches_u * w.patches_v);
  // Face the wall's normal towards the emitter.
  const std::array<double, 3> to_e{e.position_mm[0] - w.corner_mm[0], e.position_mm[1] - w.corner_mm[1],
                                   e.position_mm[2] - w.corner_mm[2]};
  if (normal[0] * to_e[0] + normal[1] * to_e[1] + normal[2] * to_e[2] < 0) normal = {-normal[0], -normal[1], -normal[2]};
  for (int iu = 0; iu < w.patches_u; ++iu) {
    for (int iv = 0; iv < w.patches_v; ++iv) {
      const double a = (iu + 0.5) / w.patches_u, b = (iv + 0.5) / w.patches_v;
      const std::array<double, 3> p{w.corner_mm[0] + a * nu[0] + b * nv[0], w.corner_mm[1] + a * nu[1] + b * nv[1],
                                    w.corner_mm[2] + a * nu[2] + b * nv[2]};
      // LED -> patch: eq. 1 with the patch as the receiving area.
      const std::array<double, 3> e_to_p{p[0] - e.position_mm[0], p[1] - e.position_mm[1], p[2] - e.position_mm[2]};
      const double d1 = std::sqrt(e_to_p[0] * e_to_p[0] + e_to_p[1] * e_to_p[1] + e_to_p[2] * e_to_p[2]);
      const double phi1 = AngleBetweenRad(e.normal, e_to_p);
      const double psi1 = AngleBetweenRad(normal, {-e_to_p[0], -e_to_p[1], -e_to_p[2]});
      const double h1 = LosGain(m, patch_area, d1, phi1, psi1, M_PI / 2);
      if (h1 <= 0.0) continue;
      // patch -> receiver: Lambertian (m = 1) re-emission of reflectance * power.
      double x, y, psi2, d2;
      if (!Image(rx, pose, p, &x, &y, &psi2, &d2)) continue;
      const double phi2 = AngleBetweenRad(normal, {pose.x_mm - p[0], pose.y_mm - p[1], pose.z_mm - p[2]});
      const double h2 = LosGain(1.0, rx.aperture_area_mm2, d2, phi2, psi2, M_PI / 2);
      if (h2 > 0.0) spots.push_back({x, y, e.power_w * h1 * w.reflectance * h2});
    }
  }
  return spots;
}

}  // namespace vlp::sim
