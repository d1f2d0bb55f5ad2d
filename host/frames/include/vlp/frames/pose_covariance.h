// A body pose with its 6x6 covariance, and what a change of frames does to
// both: the pose through the map itself, the covariance through its exact
// Jacobian, J·C·Jᵀ (forward-mode ceres::Jet, no finite differences).
// Order x, y, z (mm), yaw, roll, pitch (rad), as locate::Fix::covariance.
// See docs/frames.md.
#pragma once

#include <ceres/jet.h>

#include <Eigen/Core>

#include <cmath>

#include "vlp/geometry/receiver_parameters.h"

namespace vlp::frames {

using PoseCovariance = Eigen::Matrix<double, 6, 6>;

struct PoseWithCovariance {
  geometry::Pose<double> pose{0, 0, 0, 0, 0, 0};
  PoseCovariance covariance = PoseCovariance::Zero();
};

// Z-Y-X Euler angles of a row-major rotation matrix, the inverse of
// geometry::RotationZYX (r = Rz(yaw)·Ry(pitch)·Rx(roll)): yaw and roll in
// (-pi, pi], pitch in [-pi/2, pi/2]. Singular at pitch = ±90° (yaw and roll
// then rotate about the same axis; the Jacobian has no finite value there).
template <class T>
void EulerZYXFromRotation(const T r[9], T* yaw_rad, T* roll_rad, T* pitch_rad) {
  using std::atan2;
  using std::sqrt;
  *yaw_rad = atan2(r[3], r[0]);
  *pitch_rad = atan2(-r[6], sqrt(r[7] * r[7] + r[8] * r[8]));
  *roll_rad = atan2(r[7], r[8]);
}

// Applies `map` (a callable templated on the scalar: Pose<T> -> Pose<T>) to
// `pose`, and the covariance through its Jacobian at `pose`.
template <class Map>
PoseWithCovariance PropagatePose(const Map& map, const geometry::Pose<double>& pose,
                                 const PoseCovariance& covariance) {
  using Jet = ceres::Jet<double, 6>;
  const geometry::Pose<Jet> in{Jet(pose.x_mm, 0),   Jet(pose.y_mm, 1),    Jet(pose.z_mm, 2),
                               Jet(pose.yaw_rad, 3), Jet(pose.roll_rad, 4), Jet(pose.pitch_rad, 5)};
  const geometry::Pose<Jet> out = map(in);
  const Jet* o[6] = {&out.x_mm, &out.y_mm, &out.z_mm, &out.yaw_rad, &out.roll_rad, &out.pitch_rad};
  Eigen::Matrix<double, 6, 6> j;
  for (int row = 0; row < 6; ++row) j.row(row) = o[row]->v.transpose();
  PoseWithCovariance result;
  result.pose = {out.x_mm.a, out.y_mm.a, out.z_mm.a, out.yaw_rad.a, out.roll_rad.a, out.pitch_rad.a};
  result.covariance = j * covariance * j.transpose();
  return result;
}

}  // namespace vlp::frames
