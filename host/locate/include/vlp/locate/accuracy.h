// Positioning accuracy of `vlp locate` fixes against a simulation's truth:
// per window the horizontal (x, y), 3-D and yaw errors, summarised like the
// weak-calibration paper's Table 2 (mean, std, max).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "vlp/common/output_table.h"

namespace vlp::locate {

struct ErrorStats {
  double mean = 0, std = 0, max = 0;
  size_t count = 0;
};

struct AccuracyReport {
  ErrorStats xy_mm, xyz_mm, yaw_deg;
  size_t windows = 0;          // windows evaluated
  size_t without_fix = 0;      // windows with no fix (status not ok, NaN)
  size_t positions = 0;        // distinct true poses evaluated
  size_t skipped_positions = 0;
};

// skip_positions: leave out the windows of the first N distinct true poses
// (the calibration positions, when `vlp calibrate --max-positions N` used them).
AccuracyReport EvaluateFixes(const std::string& fixes_csv, const std::string& truth_csv,
                             size_t skip_positions);

// The table for people (the default output of `vlp accuracy`).
std::string FormatAccuracy(const AccuracyReport& r);
// The same numbers for --format csv|json: one row per error (xy, xyz, yaw), the counts as fields.
OutputTable AccuracyTable(const AccuracyReport& r);

}  // namespace vlp::locate
