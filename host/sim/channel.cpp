#include "vlp/sim/channel.h"

#include <cmath>

#include "vlp/geometry/angle_units.h"
#include "vlp/geometry/receiver_model.h"
#include "vlp/optics/lambertian.h"

namespace vlp::sim {
namespace {

using vlp::geometry::kRadiansPerDegree;

optics::LambertianSource Source(const Emitter& e) { return {e.position_mm, e.normal, e.half_power_angle_deg}; }

}  // namespace

LosGeometry LineOfSight(const Emitter& e, const Receiver& rx, const geometry::Pose<double>& pose) {
  LosGeometry g;
  const std::array<double, 3> to_rx{pose.x_mm - e.position_mm[0], pose.y_mm - e.position_mm[1],
                                    pose.z_mm - e.position_mm[2]};
  g.irradiance_deg = optics::AngleBetweenRad(e.normal, to_rx) / kRadiansPerDegree;
  double incidence = 0.0, d = 0.0;
  g.visible = optics::ImageOnPsd(rx, pose, e.position_mm, &g.x_mm, &g.y_mm, &incidence, &d);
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
  const double m = optics::LambertianOrder(e.half_power_angle_deg * kRadiansPerDegree);
  g.gain = optics::LosGain(m, rx.aperture_area_mm2, d, g.irradiance_deg * kRadiansPerDegree, incidence, M_PI / 2);
  return g;
}

std::optional<Spot> DirectSpot(const Emitter& e, const Receiver& rx, const geometry::Pose<double>& pose) {
  if (e.dark) return std::nullopt;
  const auto s = optics::DirectSpot(Source(e), rx, pose);
  if (!s) return std::nullopt;
  return Spot{s->x_mm, s->y_mm, s->gain * e.power_w};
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
  for (const optics::Spot& s : optics::WallSpots(Source(e), rx, pose, *wall))
    spots.push_back({s.x_mm, s.y_mm, s.gain * e.power_w});
  return spots;
}

}  // namespace vlp::sim
