// Reprojection residual of a receiver pose against impact points of emitters
// at known positions, for ceres::TinySolver. The parameter layout depends on
// how many pose parameters are free (the rest are fixed by the caller):
//   2: x, y              (z and yaw known; 1-emitter fix)
//   3: x, y, yaw         (z known; 2-emitter fix, height known)
//   4: x, y, z, yaw      (2-emitter fix, height computed)
//   6: x, y, z, yaw, roll, pitch (>= 3 emitters, full pose)
// Residuals are differences in the undistorted plane (paper eq. 6), whitened
// per impact by its noise (impact_noise.h): r = W (x''_model - x''_measured)
// with W^T W the inverse of the impact's covariance in that plane, so that
// the sum of squares is the fix's chi^2.
#pragma once

#include <Eigen/Core>

#include <memory>
#include <vector>

#include "vlp/geometry/receiver_model.h"

namespace vlp::locate {

struct EmitterObservation {
  double emitter_mm[3];   // calibrated emitter position (world)
  double x_mm, y_mm;      // measured impact point (PSD frame, distorted)
  double xu_mm, yu_mm;    // the same, distortion corrected (filled by the solver)
  // Covariance of the measured (x, y), mm^2: xx, xy, yy (impact_noise.h).
  // All 0: not known, ReceiverModel::impact_sigma_mm on each axis instead.
  double covariance_mm2[3] = {0, 0, 0};
  // Whitening in the undistorted plane, lower triangular: w00, w10, w11
  // (filled by the solver; all 0: 1 / impact_sigma_mm on each axis).
  double whiten[3] = {0, 0, 0};
  // Which calibrated parameter (CalibrationUncertainty::parameter) each of
  // emitter_mm's coordinates is; -1: taken as exact.
  int calibrated[3] = {-1, -1, -1};
};

// The calibration's joint covariance (calib.toml [covariance]), in the
// model's units (mm, 1/mm^2, 1/mm^4, rad).
struct CalibrationUncertainty {
  enum class Parameter { kF, kCx, kCy, kK1, kK2, kAlpha, kBeta, kGamma, kEmitterCoordinate };
  std::vector<Parameter> parameter;
  Eigen::MatrixXd covariance;
};

struct ReceiverModel {
  geometry::ReceiverIntrinsics<double> intrinsics;
  geometry::Misalignment<double> misalignment;
  double impact_sigma_mm = 0.002;
  // Null: the calibration is taken as exact (fix covariances from the impacts' noise only).
  std::shared_ptr<const CalibrationUncertainty> calibration;
};

template <int kNumResiduals, int kNumParameters>
class PoseResidual {
 public:
  enum { NUM_RESIDUALS = kNumResiduals, NUM_PARAMETERS = kNumParameters };

  PoseResidual(const ReceiverModel& model, const EmitterObservation* observations, int count,
               double fixed_z_mm, double fixed_yaw_rad)
      : model_(model), observations_(observations), count_(count), fixed_z_mm_(fixed_z_mm),
        fixed_yaw_rad_(fixed_yaw_rad) {}

  int NumResiduals() const { return 2 * count_; }

  template <class T>
  geometry::Pose<T> PoseFrom(const T* p) const {
    static_assert(kNumParameters == 2 || kNumParameters == 3 || kNumParameters == 4 || kNumParameters == 6,
                  "unsupported pose layout");
    geometry::Pose<T> pose{p[0], p[1], T(fixed_z_mm_), T(fixed_yaw_rad_), T(0), T(0)};
    if constexpr (kNumParameters == 3) pose.yaw_rad = p[2];
    if constexpr (kNumParameters >= 4) {
      pose.z_mm = p[2];
      pose.yaw_rad = p[3];
    }
    if constexpr (kNumParameters == 6) {
      pose.roll_rad = p[4];
      pose.pitch_rad = p[5];
    }
    return pose;
  }

  // The whitened residuals (what the solver minimises).
  template <class T>
  bool operator()(const T* parameters, T* residuals) const {
    if (!Unwhitened(parameters, residuals)) return false;
    const double isotropic = 1.0 / model_.impact_sigma_mm;
    for (int i = 0; i < count_; ++i) {
      const double* w = observations_[i].whiten;
      const bool known = w[0] != 0 || w[1] != 0 || w[2] != 0;
      const T dx = residuals[2 * i], dy = residuals[2 * i + 1];
      residuals[2 * i] = known ? T(w[0]) * dx : T(isotropic) * dx;
      residuals[2 * i + 1] = known ? T(w[1]) * dx + T(w[2]) * dy : T(isotropic) * dy;
    }
    return true;
  }

  // Model minus measurement in the undistorted plane, mm.
  template <class T>
  bool Unwhitened(const T* parameters, T* residuals) const {
    const geometry::Pose<T> pose = PoseFrom(parameters);
    const geometry::ReceiverIntrinsics<T> in{T(model_.intrinsics.f_mm), T(model_.intrinsics.cx_mm),
                                             T(model_.intrinsics.cy_mm), T(model_.intrinsics.k1),
                                             T(model_.intrinsics.k2)};
    const geometry::Misalignment<T> mis{T(model_.misalignment.alpha_rad), T(model_.misalignment.beta_rad),
                                        T(model_.misalignment.gamma_rad)};
    for (int i = 0; i < count_; ++i) {
      const EmitterObservation& o = observations_[i];
      const T e[3] = {T(o.emitter_mm[0]), T(o.emitter_mm[1]), T(o.emitter_mm[2])};
      T x, y;
      if (!geometry::ProjectToPsdUndistorted(in, mis, pose, e, &x, &y)) return false;
      residuals[2 * i] = x - T(o.xu_mm);
      residuals[2 * i + 1] = y - T(o.yu_mm);
    }
    return true;
  }

 private:
  const ReceiverModel& model_;
  const EmitterObservation* observations_;
  int count_;
  double fixed_z_mm_;
  double fixed_yaw_rad_;
};

}  // namespace vlp::locate
