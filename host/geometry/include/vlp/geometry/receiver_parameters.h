// Parameter blocks of the receiver model. Plain aggregates templated on the
// scalar so that Ceres cost functors can build them from Jet arrays.
// Lengths in mm, angles in radians (files and command lines use degrees).
#pragma once

namespace vlp::geometry {

// PSD + lens intrinsics: focal length, optical centre on the PSD (PSD frame,
// origin at the PSD centre) and radial distortion (paper eqs. 2-3, m = 2).
template <class T>
struct ReceiverIntrinsics {
  T f_mm;
  T cx_mm;
  T cy_mm;
  T k1;  // 1/mm^2
  T k2;  // 1/mm^4
};

// Fixed rotation of the PSD (sensor) frame relative to the receiver body frame:
// R_body_from_psd = Rz(gamma) * Ry(beta) * Rx(alpha).
template <class T>
struct Misalignment {
  T alpha_rad;
  T beta_rad;
  T gamma_rad;
};

// Receiver body pose in the world: lens centre position and
// R_world_from_body = Rz(yaw) * Ry(pitch) * Rx(roll). A level receiver has
// roll = pitch = 0 and its optical axis along world +z (looking up).
template <class T>
struct Pose {
  T x_mm;
  T y_mm;
  T z_mm;
  T yaw_rad;
  T roll_rad;
  T pitch_rad;
};

}  // namespace vlp::geometry
