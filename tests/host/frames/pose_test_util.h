// Shared by the frames tests: a pose compared field by field, and a pose's
// rotation built independently with Eigen (Z-Y-X: Rz(yaw)·Ry(pitch)·Rx(roll)).
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "vlp/geometry/receiver_parameters.h"

namespace vlp::frames {

inline void ExpectPose(const geometry::Pose<double>& got, const geometry::Pose<double>& want, double tol) {
  EXPECT_NEAR(got.x_mm, want.x_mm, tol);
  EXPECT_NEAR(got.y_mm, want.y_mm, tol);
  EXPECT_NEAR(got.z_mm, want.z_mm, tol);
  EXPECT_NEAR(got.yaw_rad, want.yaw_rad, tol);
  EXPECT_NEAR(got.roll_rad, want.roll_rad, tol);
  EXPECT_NEAR(got.pitch_rad, want.pitch_rad, tol);
}

inline Eigen::Matrix3d Rotation(double yaw, double roll, double pitch) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

inline Eigen::Matrix3d RotationOf(const geometry::Pose<double>& p) { return Rotation(p.yaw_rad, p.roll_rad, p.pitch_rad); }

}  // namespace vlp::frames
