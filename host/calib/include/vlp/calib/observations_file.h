// OBS.csv: the weak calibration's input. One row per receiver position per
// emitter: the receiver pose as measured (with its 1-sigma) and the impact
// point measured for that emitter.
//   position,emitter,rx_x_mm,rx_y_mm,rx_z_mm,rx_yaw_deg,sigma_xy_mm,sigma_z_mm,sigma_yaw_deg,x_mm,y_mm
// A sigma of 0 holds that pose component fixed at the given value.
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace vlp::calib {

struct PsdImpact {
  std::string emitter;
  double x_mm, y_mm;
};

struct CalibrationPosition {
  std::string name;
  double x_mm, y_mm, z_mm, yaw_deg;          // measured lens pose
  double sigma_xy_mm, sigma_z_mm, sigma_yaw_deg;
  std::vector<PsdImpact> impacts;
};

std::vector<CalibrationPosition> ReadObservations(const std::string& path);
// Replaces `path` atomically (vlp/common/output_file.h).
void WriteObservations(const std::string& path, const std::vector<CalibrationPosition>& positions);
void WriteObservations(std::ostream& out, const std::vector<CalibrationPosition>& positions);

}  // namespace vlp::calib
