// Z-Y-X Euler rotations, templated (works with ceres::Jet).
#pragma once

#include <cmath>

namespace vlp::geometry {

// R = Rz(z) * Ry(y) * Rx(x), row-major 3x3. Maps vectors of the rotated frame
// into the parent frame.
template <class T>
void RotationZYX(const T& z_rad, const T& y_rad, const T& x_rad, T r[9]) {
  using std::cos;
  using std::sin;
  const T cz = cos(z_rad), sz = sin(z_rad);
  const T cy = cos(y_rad), sy = sin(y_rad);
  const T cx = cos(x_rad), sx = sin(x_rad);
  r[0] = cz * cy; r[1] = cz * sy * sx - sz * cx; r[2] = cz * sy * cx + sz * sx;
  r[3] = sz * cy; r[4] = sz * sy * sx + cz * cx; r[5] = sz * sy * cx - cz * sx;
  r[6] = -sy;     r[7] = cy * sx;                r[8] = cy * cx;
}

// out = R * v
template <class T>
void Rotate(const T r[9], const T v[3], T out[3]) {
  out[0] = r[0] * v[0] + r[1] * v[1] + r[2] * v[2];
  out[1] = r[3] * v[0] + r[4] * v[1] + r[5] * v[2];
  out[2] = r[6] * v[0] + r[7] * v[1] + r[8] * v[2];
}

// out = R^T * v
template <class T>
void RotateTransposed(const T r[9], const T v[3], T out[3]) {
  out[0] = r[0] * v[0] + r[3] * v[1] + r[6] * v[2];
  out[1] = r[1] * v[0] + r[4] * v[1] + r[7] * v[2];
  out[2] = r[2] * v[0] + r[5] * v[1] + r[8] * v[2];
}

}  // namespace vlp::geometry
