#include "vlp/boundaries/threshold_angle.h"

#include <cmath>

#include "vlp/geometry/angle_units.h"
#include "vlp/optics/lambertian.h"

namespace vlp::boundaries {
namespace {

double ConcentratorGain(const LinkBudget& link) {
  if (link.concentrator_index <= 0) return 1.0;
  const double s = std::sin(link.field_of_view_rad);
  return link.concentrator_index * link.concentrator_index / (s * s);
}

}  // namespace

LinkBudget PaperTableTwoLink(double noise_variance, double height_m) {
  LinkBudget l;
  l.half_power_angle_rad = 38 * geometry::kRadiansPerDegree;
  l.transmit_power_w = 0.055;
  l.detector_area_m2 = 1e-4;
  l.responsivity = 1;
  l.concentrator_index = 1.5;
  l.field_of_view_rad = M_PI / 2;
  l.noise_variance = noise_variance;
  l.height_m = height_m;
  return l;
}

double ReceivedPower(const LinkBudget& link, double irradiance_rad, double tilt_rad) {
  const double c = std::cos(irradiance_rad);
  if (!(c > 0)) return 0.0;
  const double m = optics::LambertianOrder(link.half_power_angle_rad);
  const double incidence = std::fabs(irradiance_rad + tilt_rad);
  return link.transmit_power_w * optics::LosGain(m, link.detector_area_m2, link.height_m / c, irradiance_rad, incidence,
                                              link.field_of_view_rad, 1.0, ConcentratorGain(link));
}

double LinkSnr(const LinkBudget& link, double irradiance_rad, double tilt_rad) {
  const double current = link.responsivity * ReceivedPower(link, irradiance_rad, tilt_rad);
  return current * current / link.noise_variance;
}

double ThresholdAngle(const LinkBudget& link, double required_snr, double tilt_rad) {
  // From the strongest point outwards the SNR only falls: cos^(m+2)(phi)
  // and cos(phi + tilt) both decrease there, and beyond the field of view it is 0.
  double lo = tilt_rad < 0 ? -tilt_rad : 0.0;
  if (!(LinkSnr(link, lo, tilt_rad) >= required_snr)) return NAN;
  double hi = M_PI / 2;
  while (hi - lo > 1e-12) {
    const double mid = 0.5 * (lo + hi);
    (LinkSnr(link, mid, tilt_rad) >= required_snr ? lo : hi) = mid;
  }
  return lo;
}

double ThresholdAngleClosedForm(const LinkBudget& link, double required_snr) {
  const double m = optics::LambertianOrder(link.half_power_angle_rad);
  const double h = link.height_m;
  const double rhs = 2 * M_PI * h * h * std::sqrt(link.noise_variance * required_snr) /
                     (link.responsivity * link.transmit_power_w * link.detector_area_m2 * (m + 1) *
                      ConcentratorGain(link));
  if (!(rhs <= 1.0)) return NAN;
  const double phi = std::acos(std::pow(rhs, 1.0 / (m + 3)));
  return phi <= link.field_of_view_rad ? phi : link.field_of_view_rad;
}

double FootprintRadius(const LinkBudget& link, double angle_rad) { return link.height_m * std::tan(angle_rad); }

}  // namespace vlp::boundaries
