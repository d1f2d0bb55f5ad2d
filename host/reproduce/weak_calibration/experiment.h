// One weak-calibration run of the seed003 experiment and its evaluation on
// the 44 floor positions, plus the rotation test of Table 4.
#pragma once

#include <array>
#include <vector>

#include "scenario.h"
#include "vlp/calib/calibration_file.h"
#include "vlp/locate/locate.h"

namespace vlp::reproduce::weak_calibration {

struct ErrorStats {
  std::vector<double> errors;  // per position (mm) or per orientation (deg)
  int failures = 0;            // positions without a fix
  double mean = 0, std = 0, max = 0;
};
ErrorStats Summarise(std::vector<double> errors, int failures);

// 2-emitter positioning error (Euclidean, x-y) over the 44 floor positions.
ErrorStats EvaluatePositioning(const Scenario& scenario, const calib::Calibration& calibration,
                               const std::array<int, 2>& pair, locate::HeightMode height_mode);

// Receiver under emitter 2 turned through 34 deg in 1-deg steps, yaw from
// emitters 1 and 4, known height: absolute yaw error (deg).
ErrorStats EvaluateRotation(const Scenario& scenario, const calib::Calibration& calibration);

}  // namespace vlp::reproduce::weak_calibration
