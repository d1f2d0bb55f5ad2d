// Positioning accuracy of `vlp locate` fixes against a simulation's truth:
// per window the horizontal (x, y), 3-D and yaw errors, summarised like the
// weak-calibration paper's Table 2 (mean, std, max).
#pragma once

#include <cstddef>
#include <map>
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

// truth.csv (`vlp simulate`) as the fixes are matched to it: one true pose
// per window (its first row; truth has a row per window and emitter), the
// poses numbered in order of first appearance. `vlp accuracy` and
// `vlp report` both match by window through it.
struct TruePose {
  double x_mm, y_mm, z_mm, yaw_deg;
  size_t position;  // index of the distinct pose, in order of first appearance
};
class TruthPoses {
 public:
  // The columns Read() needs.
  static const std::vector<std::string>& Columns();
  static TruthPoses Read(const std::string& truth_csv);  // throws "TRUTH: no rows" without one
  // The true pose of a fixes CSV's window; throws "FIXES: window N is not in TRUTH".
  const TruePose& OfWindow(long window, const std::string& fixes_csv) const;
  size_t num_positions() const { return num_positions_; }

 private:
  std::string path_;
  std::map<long, TruePose> pose_of_window_;
  size_t num_positions_ = 0;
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
