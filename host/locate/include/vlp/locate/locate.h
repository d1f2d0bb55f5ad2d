// Positioning from impact points of emitters at calibrated positions: the
// method is chosen by the number of emitters (see docs/geometry.md):
//   1 emitter: x, y (yaw and lens height known), closed form + refinement
//   2 emitters: x, y, yaw (height known) or x, y, z, yaw (height computed)
//   >= 3 emitters: full pose x, y, z, yaw, roll, pitch
// Closed-form initial guess from the body-frame rays, then ceres::TinySolver.
#pragma once

#include <Eigen/Core>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "vlp/locate/pose_residual.h"

namespace vlp::locate {

enum class HeightMode { kKnown, kComputed };

struct LocateOptions {
  HeightMode height_mode = HeightMode::kKnown;
  double height_mm = 0.0;  // lens z when height_mode == kKnown (and for 1-emitter fixes)
  bool yaw_known = false;  // required for 1-emitter fixes
  double yaw_rad = 0.0;
  // With >= 3 emitters, keep the receiver level (roll = pitch = 0; the
  // calibrated misalignment already describes the sensor tilt) and solve
  // x, y, yaw (+ z if computed) by least squares instead of the full pose.
  bool level = false;
  // Optical boundary (vlp boundaries): impact points whose ray came in
  // further than this from the optical axis are not trusted, not used.
  double max_incidence_rad = INFINITY;
  // The PSD's active area (calib.toml / --psd-length-mm): an impact point
  // with |x| > L_x/2 or |y| > L_y/2 is not on it and is not used.
  double psd_length_x_mm = INFINITY, psd_length_y_mm = INFINITY;
  // The window taper of the receiver the rows came from (receiver.toml
  // window_taper, permille; its default 0.1): N_eff of the impact-noise model
  // (impact_noise.h). Neither the rows nor the frames carry it.
  uint16_t window_taper_permille = 100;
};

struct Fix {
  bool ok = false;
  std::string error;           // why there is no fix (ok == false)
  geometry::Pose<double> pose{0, 0, 0, 0, 0, 0};
  int emitters_used = 0;
  int free_parameters = 0;
  double residual_um = 0.0;    // RMS reprojection residual (undistorted plane, not whitened)
  // Covariance of (x, y, z, yaw, roll, pitch) in mm and rad, zero rows for
  // parameters that were held fixed: (J^T J)^-1 of the residuals whitened by
  // each impact's noise (EmitterObservation::covariance_mm2), plus the
  // calibration's share (ReceiverModel::calibration; docs/geometry.md).
  Eigen::Matrix<double, 6, 6> covariance = Eigen::Matrix<double, 6, 6>::Zero();
  double chi2 = 0.0;           // sum of the whitened residuals' squares
  int dof = 0;                 // 2 * emitters_used - free_parameters
  // Horizontal dilution of precision: sqrt(C_xx + C_yy) of this fix's
  // geometry with each impact's noise replaced by 1 mm across its ray at the
  // emitter's distance (f / distance mm on the PSD); sqrt(2) for one emitter
  // overhead (docs/geometry.md "Integrity").
  double hdop = 0.0;
  // 0..100, how far the fix can be trusted (docs/fixes-csv.md); 0 without a fix.
  int quality = 0;
};

Fix LocateOneEmitter(const ReceiverModel& model, EmitterObservation observation, double height_mm,
                     double yaw_rad);
Fix LocateTwoEmitters(const ReceiverModel& model, EmitterObservation a, EmitterObservation b,
                      const LocateOptions& options);
Fix LocateFullPose(const ReceiverModel& model, std::vector<EmitterObservation> observations);
Fix LocateLevel(const ReceiverModel& model, std::vector<EmitterObservation> observations,
                const LocateOptions& options);

// Dispatches on the number of observations.
Fix Locate(const ReceiverModel& model, const std::vector<EmitterObservation>& observations,
           const LocateOptions& options);

}  // namespace vlp::locate
