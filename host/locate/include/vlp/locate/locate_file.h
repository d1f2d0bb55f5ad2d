// `vlp locate` as a library call: IMPACTS.csv + calib.toml -> fixes CSV.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "vlp/calib/calibration_file.h"
#include "vlp/locate/impacts_file.h"
#include "vlp/locate/locate.h"

namespace vlp::locate {

struct WindowFix {
  long window;
  double t_s;
  Fix fix;
};

ReceiverModel ModelFromCalibration(const calib::Calibration& calibration);

// One fix per window; rows with flags != 0, NaN impacts or emitters unknown
// to the calibration are not used (unknown ids are reported in `notes`), nor
// rows beyond options.max_incidence_rad (their emitters are noted too).
std::vector<WindowFix> LocateWindows(const calib::Calibration& calibration,
                                     const std::vector<ImpactWindow>& windows, const LocateOptions& options,
                                     std::vector<std::string>* notes);

void WriteFixesCsv(std::ostream& out, const std::vector<WindowFix>& fixes);

}  // namespace vlp::locate
