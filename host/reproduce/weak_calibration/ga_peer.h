// The genetic-algorithm peer (tools/ga_peer/ga_calibrate.py, DEAP) run on the
// same weak-calibration inputs as Ceres, in the paper's formulation: receiver
// poses fixed at their measured values, 13 bounded parameters, eq. 6 objective.
#pragma once

#include <string>
#include <vector>

#include "scenario.h"
#include "vlp/calib/calibration_file.h"

namespace vlp::reproduce::weak_calibration {

struct GaPeerResult {
  calib::Calibration calibration;
  double wall_s = 0;      // GA loop time measured inside the script
  double fitness_mm = 0;  // eq. 6 at the result
  int generations = 0;
};

// Writes the script's input and output files into work_dir (neither may be
// one of `run_inputs`, what the whole run reads). Throws vlp::Error if the
// script cannot be run or its output is malformed.
GaPeerResult RunGaPeer(const WeakInputs& inputs, const std::string& script, const std::string& work_dir,
                       const std::vector<std::string>& run_inputs, unsigned seed, int max_generations);

}  // namespace vlp::reproduce::weak_calibration
