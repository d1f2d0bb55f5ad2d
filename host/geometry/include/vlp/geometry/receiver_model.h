// The receiver model: world emitter -> impact point on the PSD (and back).
// Pinhole (paper eq. 1) with the lens' image inversion made explicit:
//   p = R_psd_from_world (E - P),   x' = Cx - f p_x / p_z,   y' = Cy - f p_y / p_z,
// then radial distortion (eqs. 2-5, see radial_distortion.h). Eq. 1's R is
// our Rz(pi) * R_psd_from_world, the same model. See docs/geometry.md.
#pragma once

#include "vlp/geometry/radial_distortion.h"
#include "vlp/geometry/receiver_parameters.h"
#include "vlp/geometry/rotation.h"

namespace vlp::geometry {

// Emitter position in the PSD (sensor) frame: R_bm^T R_wb^T (E - P).
template <class T>
void EmitterInPsdFrame(const Misalignment<T>& mis, const Pose<T>& pose, const T emitter_world[3],
                       T p_psd[3]) {
  T r_wb[9], r_bm[9];
  RotationZYX(pose.yaw_rad, pose.pitch_rad, pose.roll_rad, r_wb);
  RotationZYX(mis.gamma_rad, mis.beta_rad, mis.alpha_rad, r_bm);
  const T v[3] = {emitter_world[0] - pose.x_mm, emitter_world[1] - pose.y_mm,
                  emitter_world[2] - pose.z_mm};
  T body[3];
  RotateTransposed(r_wb, v, body);
  RotateTransposed(r_bm, body, p_psd);
}

// Ideal (undistorted) impact point x', y' of eq. 1. False if the emitter is
// not in front of the lens (p_z <= 0).
template <class T>
bool PinholeProject(const ReceiverIntrinsics<T>& in, const T p_psd[3], T* x_mm, T* y_mm) {
  if (!(p_psd[2] > T(0))) return false;
  *x_mm = in.cx_mm - in.f_mm * p_psd[0] / p_psd[2];
  *y_mm = in.cy_mm - in.f_mm * p_psd[1] / p_psd[2];
  return true;
}

// Undistorted impact point of an emitter (what eq. 6 compares with the
// corrected measurement).
template <class T>
bool ProjectToPsdUndistorted(const ReceiverIntrinsics<T>& in, const Misalignment<T>& mis,
                             const Pose<T>& pose, const T emitter_world[3], T* x_mm, T* y_mm) {
  T p[3];
  EmitterInPsdFrame(mis, pose, emitter_world, p);
  return PinholeProject(in, p, x_mm, y_mm);
}

// Measured (distorted) impact point of an emitter, origin at the PSD centre.
// False if the emitter is behind the lens or the distortion is not invertible.
template <class T>
bool ProjectToPsd(const ReceiverIntrinsics<T>& in, const Misalignment<T>& mis, const Pose<T>& pose,
                  const T emitter_world[3], T* x_psd_mm, T* y_psd_mm) {
  T xu, yu;
  if (!ProjectToPsdUndistorted(in, mis, pose, emitter_world, &xu, &yu)) return false;
  return DistortImpact(in, xu, yu, x_psd_mm, y_psd_mm);
}

// Incidence angle of the ray behind a measured impact point, from the
// sensor's optical axis: atan(|x'' - C| / f) of the undistorted point. It
// needs no pose, so a receiver can judge each emitter before it locates
// (optical boundaries: rays beyond the threshold angle are not trusted).
template <class T>
T IncidenceAngle(const ReceiverIntrinsics<T>& in, const T& x_mm, const T& y_mm) {
  using std::atan2;
  using std::sqrt;
  T xu, yu;
  UndistortImpact(in, x_mm, y_mm, &xu, &yu);
  const T dx = xu - in.cx_mm, dy = yu - in.cy_mm;
  return atan2(sqrt(dx * dx + dy * dy), in.f_mm);
}

// Inverse used by positioning: a measured impact point -> direction towards
// the emitter in the receiver *body* frame (not normalised, z component of
// the PSD-frame ray is 1).
template <class T>
void ImpactToBodyRay(const ReceiverIntrinsics<T>& in, const Misalignment<T>& mis, const T& x_mm,
                     const T& y_mm, T ray_body[3]) {
  T xu, yu;
  UndistortImpact(in, x_mm, y_mm, &xu, &yu);
  const T ray_psd[3] = {-(xu - in.cx_mm) / in.f_mm, -(yu - in.cy_mm) / in.f_mm, T(1)};
  T r_bm[9];
  RotationZYX(mis.gamma_rad, mis.beta_rad, mis.alpha_rad, r_bm);
  Rotate(r_bm, ray_psd, ray_body);
}

}  // namespace vlp::geometry
