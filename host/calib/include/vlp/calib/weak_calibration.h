// Weak calibration (the paper's 13 parameters and more) with Ceres:
// lens f, Cx, Cy, k1 (k2 optional), 3 misalignment angles and the emitters'
// positions (bounded around their measured values, optionally one common
// height), from impact points at a few receiver positions whose poses are
// known only to some sigma (they are estimated too, with Gaussian priors).
// LM + DENSE_QR, multi-start over the bounded box, optional robust loss,
// 1-sigma from ceres::Covariance, warnings for parameters on bounds and for
// ill-conditioning.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "vlp/calib/calibration_file.h"
#include "vlp/calib/observations_file.h"
#include "vlp/calib/site_file.h"

namespace vlp::calib {

struct WeakCalibrationResult {
  Calibration calibration;
  std::vector<double> start_costs;  // final cost of every start
  int best_start = 0;
  double scaled_condition_number = 0;  // of the column-normalised Jacobian
  struct EstimatedPose {
    std::string name;
    double x_mm, y_mm, z_mm, yaw_deg;
  };
  std::vector<EstimatedPose> poses;
};

// `obs_path` only names the observations in error messages; `start_done`
// (if set) is called with the number of multi-starts finished (for progress).
WeakCalibrationResult CalibrateWeak(const Site& site, const std::vector<CalibrationPosition>& positions,
                                    const std::string& obs_path = "observations",
                                    const std::function<void(int done)>& start_done = {});

}  // namespace vlp::calib
