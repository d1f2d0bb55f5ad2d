// ENU/FLU <-> NED/FRD: the two axis conventions of an output frame
// (docs/frames.md). Position: x_ned = y_enu, y_ned = x_enu, z_ned = -z_enu.
// Attitude: R_ned_from_frd = S · R_enu_from_flu · F with S the axis swap
// above and F = diag(1, -1, -1) the body flip FLU <-> FRD, both their own
// inverse, so the whole map is its own inverse (ENU -> NED and NED -> ENU
// are one function). For a level body: yaw_ned = 90° - yaw_enu (yaw from
// north, clockwise, instead of from east, counter-clockwise), roll_ned =
// roll_enu, pitch_ned = -pitch_enu; angles come out wrapped to (-180°, 180°].
#pragma once

#include "vlp/frames/pose_covariance.h"
#include "vlp/geometry/receiver_parameters.h"
#include "vlp/geometry/rotation.h"

namespace vlp::frames {

// The pose alone, templated on the scalar (works with ceres::Jet).
template <class T>
geometry::Pose<T> SwapEnuNedPose(const geometry::Pose<T>& p) {
  T r[9];
  geometry::RotationZYX(p.yaw_rad, p.pitch_rad, p.roll_rad, r);
  // S·R swaps rows 0 and 1 and negates row 2; ·F negates columns 1 and 2.
  const T q[9] = {r[3], -r[4], -r[5],   //
                  r[0], -r[1], -r[2],   //
                  -r[6], r[7], r[8]};
  geometry::Pose<T> out{p.y_mm, p.x_mm, -p.z_mm, T(0), T(0), T(0)};
  EulerZYXFromRotation(q, &out.yaw_rad, &out.roll_rad, &out.pitch_rad);
  return out;
}

// The pose and its covariance (x, y, z, yaw, roll, pitch; mm, rad) through
// the exact Jacobian: J·C·Jᵀ.
PoseWithCovariance SwapEnuNed(const geometry::Pose<double>& pose, const PoseCovariance& covariance);

}  // namespace vlp::frames
