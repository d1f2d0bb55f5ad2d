// Builds weak-calibration observations from a simulation: the simulator's
// truth CSV (receiver pose per window) joined with `vlp replay` impact points.
// Windows with the same true receiver pose form one calibration position; a
// position's impact point per emitter is the mean over its valid windows
// (flags == 0). The true pose is written as the "measured" pose with the
// given sigmas (add noise yourself to emulate a tape measure).
#pragma once

#include <string>
#include <vector>

#include "vlp/calib/observations_file.h"

namespace vlp::calib {

struct ObsFromReplayOptions {
  double sigma_xy_mm = 1.0;
  double sigma_z_mm = 1.0;
  double sigma_yaw_deg = 0.5;
  int max_positions = 0;  // use only the first N distinct poses (0 = all)
};

std::vector<CalibrationPosition> ObservationsFromReplay(const std::string& replay_csv, const std::string& truth_csv,
                                                        const ObsFromReplayOptions& options);

}  // namespace vlp::calib
