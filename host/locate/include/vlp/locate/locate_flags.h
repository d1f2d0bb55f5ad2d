// The positioning flags `vlp locate` and `vlp live` share: one set of
// command-line options and one mapping to LocateOptions.
#pragma once

#include <CLI/CLI.hpp>

#include <cmath>

#include "vlp/calib/calibration_file.h"
#include "vlp/locate/locate.h"

namespace vlp::locate {

struct LocateFlags {
  double height_mm = NAN;  // NaN: the calibration's plane_z_mm
  bool compute_height = false;
  double yaw_deg = NAN;    // NaN: unknown (no 1-emitter fixes)
  bool level = false;
  double max_incidence_deg = NAN;  // NaN: every incidence is trusted
};

// --height-mm | --compute-height, --yaw-deg, --level, --max-incidence-deg on sub.
void AddLocateFlags(CLI::App* sub, LocateFlags* flags);

LocateOptions ToLocateOptions(const LocateFlags& flags, const calib::Calibration& calibration);

}  // namespace vlp::locate
