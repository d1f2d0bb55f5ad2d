// Cost functors of the weak calibration (Ceres AutoDiff).
#pragma once

#include <ceres/autodiff_cost_function.h>

#include "vlp/geometry/receiver_model.h"

namespace vlp::calib {

// Eq. 6 residual (undistorted projection minus distortion-corrected
// measurement), in units of the impact-point sigma.
// Blocks: lens[4] = f, cx, cy, k1; k2[1]; misalignment[3] (rad);
// emitter_xy[2]; emitter_z[1]; pose[4] = x, y, z, yaw (rad).
struct ImpactResidual {
  ImpactResidual(double x_mm, double y_mm, double sigma_mm) : x_mm(x_mm), y_mm(y_mm), sigma_mm(sigma_mm) {}

  template <class T>
  bool operator()(const T* lens, const T* k2, const T* mis, const T* exy, const T* ez, const T* pose,
                  T* residuals) const {
    const geometry::ReceiverIntrinsics<T> in{lens[0], lens[1], lens[2], lens[3], k2[0]};
    const geometry::Misalignment<T> m{mis[0], mis[1], mis[2]};
    const geometry::Pose<T> p{pose[0], pose[1], pose[2], pose[3], T(0), T(0)};
    const T e[3] = {exy[0], exy[1], ez[0]};
    T xp, yp, xc, yc;
    if (!geometry::ProjectToPsdUndistorted(in, m, p, e, &xp, &yp)) return false;
    geometry::UndistortImpact(in, T(x_mm), T(y_mm), &xc, &yc);
    residuals[0] = (xp - xc) / sigma_mm;
    residuals[1] = (yp - yc) / sigma_mm;
    return true;
  }

  static ceres::CostFunction* Create(double x_mm, double y_mm, double sigma_mm) {
    return new ceres::AutoDiffCostFunction<ImpactResidual, 2, 4, 1, 3, 2, 1, 4>(
        new ImpactResidual(x_mm, y_mm, sigma_mm));
  }

  double x_mm, y_mm, sigma_mm;
};

// Gaussian prior on a parameter block: (value - measured) / sigma; components
// with sigma == 0 contribute nothing (they are held constant by the caller).
template <int N>
struct GaussianPrior {
  template <class T>
  bool operator()(const T* value, T* residuals) const {
    for (int i = 0; i < N; ++i)
      residuals[i] = inverse_sigma[i] > 0 ? (value[i] - T(measured[i])) * inverse_sigma[i] : T(0);
    return true;
  }

  static ceres::CostFunction* Create(const double* measured, const double* sigma) {
    auto* prior = new GaussianPrior<N>;
    for (int i = 0; i < N; ++i) {
      prior->measured[i] = measured[i];
      prior->inverse_sigma[i] = sigma[i] > 0 ? 1.0 / sigma[i] : 0.0;
    }
    return new ceres::AutoDiffCostFunction<GaussianPrior<N>, N, N>(prior);
  }

  double measured[N];
  double inverse_sigma[N];
};

}  // namespace vlp::calib
