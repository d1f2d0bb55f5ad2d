// The sensor pose `vlp locate` solves (the sensor/lens frame in the site
// frame of the calibration) -> the robot body's pose in the output frame
// (docs/frames.md):
//   T_site_body = T_site_sensor · T_body_sensor⁻¹   (the mounting, frames.toml [mount])
//   T_out_body  = T_site_out⁻¹ · T_site_body        (the output frame, [output], ENU form)
// then, for NED, SwapEnuNed. The covariance goes through the exact Jacobian.
#pragma once

#include <string>

#include "vlp/frames/enu_ned.h"
#include "vlp/frames/frames_file.h"
#include "vlp/frames/pose_covariance.h"
#include "vlp/geometry/receiver_parameters.h"
#include "vlp/geometry/rotation.h"

namespace vlp::frames {

// The pose alone, templated on the scalar (works with ceres::Jet).
template <class T>
geometry::Pose<T> BodyPoseInOutput(const FrameSetup& f, const geometry::Pose<T>& sensor_in_site) {
  const auto& s = sensor_in_site;
  T r_site_sensor[9];
  geometry::RotationZYX(s.yaw_rad, s.pitch_rad, s.roll_rad, r_site_sensor);
  double r_body_sensor[9], r_site_out[9];
  geometry::RotationZYX(f.mount.yaw_rad, f.mount.pitch_rad, f.mount.roll_rad, r_body_sensor);
  geometry::RotationZYX(f.output.yaw_rad, 0.0, 0.0, r_site_out);
  // R_site_body = R_site_sensor · R_body_sensorᵀ.
  T r_site_body[9];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      r_site_body[3 * i + j] = r_site_sensor[3 * i + 0] * r_body_sensor[3 * j + 0] +
                               r_site_sensor[3 * i + 1] * r_body_sensor[3 * j + 1] +
                               r_site_sensor[3 * i + 2] * r_body_sensor[3 * j + 2];
  // p_site_body = p_site_sensor - R_site_body · lever arm, relative to the output origin.
  const T lever[3] = {T(f.mount.lever_arm_mm[0]), T(f.mount.lever_arm_mm[1]), T(f.mount.lever_arm_mm[2])};
  T arm[3];
  geometry::Rotate(r_site_body, lever, arm);
  const T d[3] = {s.x_mm - arm[0] - f.output.origin_site_mm[0], s.y_mm - arm[1] - f.output.origin_site_mm[1],
                  s.z_mm - arm[2] - f.output.origin_site_mm[2]};
  // R_out_body = R_site_outᵀ · R_site_body, p_out = R_site_outᵀ · d.
  T r_out_body[9];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      r_out_body[3 * i + j] = r_site_out[0 + i] * r_site_body[0 + j] + r_site_out[3 + i] * r_site_body[3 + j] +
                              r_site_out[6 + i] * r_site_body[6 + j];
  geometry::Pose<T> enu{T(0), T(0), T(0), T(0), T(0), T(0)};
  enu.x_mm = r_site_out[0] * d[0] + r_site_out[3] * d[1] + r_site_out[6] * d[2];
  enu.y_mm = r_site_out[1] * d[0] + r_site_out[4] * d[1] + r_site_out[7] * d[2];
  enu.z_mm = r_site_out[2] * d[0] + r_site_out[5] * d[1] + r_site_out[8] * d[2];
  EulerZYXFromRotation(r_out_body, &enu.yaw_rad, &enu.roll_rad, &enu.pitch_rad);
  return f.output.axes == Axes::kNed ? SwapEnuNedPose(enu) : enu;
}

// The pose and its covariance (x, y, z, yaw, roll, pitch; mm, rad) through
// the exact Jacobian. False, with `why`, when the body's Euler angles are
// undefined in the output frame (pitch within 1e-6 rad of ±90°: yaw and
// roll turn about one axis there, their variance is unbounded) or the
// result is not finite; `out` is then not a pose to use.
bool ToOutputFrame(const FrameSetup& frames, const geometry::Pose<double>& sensor_in_site,
                   const PoseCovariance& covariance, PoseWithCovariance* out, std::string* why);

}  // namespace vlp::frames
