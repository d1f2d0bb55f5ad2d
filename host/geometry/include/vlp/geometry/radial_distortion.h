// Radial lens distortion of the weak-calibration paper (eqs. 2-5), in PSD mm.
// The paper corrects a *measured* impact point (x, y):
//   r^2 = (x-Cx)^2 + (y-Cy)^2,  d = (x-C) (k1 r^2 + k2 r^4),  x'' = x - d.
// Undistort is that closed form; Distort is its inverse (ideal -> measured),
// solved by Newton's method on the radius.
#pragma once

#include <cmath>

#include "vlp/geometry/receiver_parameters.h"

namespace vlp::geometry {

template <class T>
void UndistortImpact(const ReceiverIntrinsics<T>& in, const T& x_mm, const T& y_mm,
                     T* x_undistorted_mm, T* y_undistorted_mm) {
  const T dx = x_mm - in.cx_mm;
  const T dy = y_mm - in.cy_mm;
  const T r2 = dx * dx + dy * dy;
  const T scale = T(1) - (in.k1 * r2 + in.k2 * r2 * r2);
  *x_undistorted_mm = in.cx_mm + dx * scale;
  *y_undistorted_mm = in.cy_mm + dy * scale;
}

// Inverse of UndistortImpact: finds the measured point whose correction is
// (xu, yu). Returns false if the radial map is not invertible there (the
// correction folds over: d(rho (1 - k1 rho^2 - k2 rho^4))/d rho <= 0).
template <class T>
bool DistortImpact(const ReceiverIntrinsics<T>& in, const T& xu_mm, const T& yu_mm,
                   T* x_mm, T* y_mm) {
  using std::sqrt;
  const T dxu = xu_mm - in.cx_mm;
  const T dyu = yu_mm - in.cy_mm;
  const T ru2 = dxu * dxu + dyu * dyu;
  // Solve g(s) = s (1 - k1 ru2 s^2 - k2 ru2^2 s^4) = 1 for the radial scale s = rho / ru.
  T s(1);
  for (int it = 0; it < 8; ++it) {
    const T s2 = s * s;
    const T a = in.k1 * ru2;
    const T b = in.k2 * ru2 * ru2;
    const T g = s * (T(1) - a * s2 - b * s2 * s2) - T(1);
    const T dg = T(1) - T(3) * a * s2 - T(5) * b * s2 * s2;
    if (!(dg > T(0))) return false;
    s = s - g / dg;
  }
  if (!(s > T(0))) return false;
  *x_mm = in.cx_mm + dxu * s;
  *y_mm = in.cy_mm + dyu * s;
  return true;
}

}  // namespace vlp::geometry
