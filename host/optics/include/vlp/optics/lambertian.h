// Lambertian line-of-sight channel (optical-boundaries paper, eqs. 1-3):
//   H = (m+1)/(2 pi d^2) A cos^m(phi) Ts g cos(psi)  for psi <= psi_c, else 0,
//   m = ln(1/2) / ln(cos(Phi_1/2)).
// phi: irradiance angle at the LED, psi: incidence angle at the receiver.
#pragma once

#include <cmath>

namespace vlp::optics {

template <class T>
T LambertianOrder(const T& half_power_angle_rad) {
  using std::cos;
  using std::log;
  return T(std::log(0.5)) / log(cos(half_power_angle_rad));
}

// DC gain of eq. 1 with filter transmission Ts and concentrator gain g
// (1 for a plain lens whose aperture is `area`). Lengths in one unit (area in
// that unit squared); angles in radians.
template <class T>
T LosGain(const T& order_m, const T& area, const T& distance, const T& irradiance_rad,
          const T& incidence_rad, const T& field_of_view_rad, const T& ts = T(1), const T& g = T(1)) {
  using std::cos;
  using std::pow;
  if (incidence_rad > field_of_view_rad || !(cos(irradiance_rad) > T(0))) return T(0);
  return (order_m + T(1)) / (T(2.0 * M_PI) * distance * distance) * area *
         pow(cos(irradiance_rad), order_m) * ts * g * cos(incidence_rad);
}

}  // namespace vlp::optics
