// The positioning flags `vlp locate` and `vlp live` share: one set of
// command-line options and one mapping to LocateOptions.
#pragma once

#include <CLI/CLI.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "vlp/calib/calibration_file.h"
#include "vlp/locate/locate.h"

namespace vlp::locate {

struct LocateFlags {
  double height_mm = NAN;  // NaN: the calibration's plane_z_mm
  bool compute_height = false;
  double yaw_deg = NAN;    // NaN: unknown (no 1-emitter fixes)
  bool level = false;
  double max_incidence_deg = NAN;  // NaN: every incidence is trusted
  std::vector<double> psd_length_mm;  // X, Y of the PSD the rows came from; empty: unknown
};

// --height-mm | --compute-height, --yaw-deg, --level, --max-incidence-deg on sub.
void AddLocateFlags(CLI::App* sub, LocateFlags* flags);

// Throws if --psd-length-mm differs from the calibration's PSD; a note in
// `notes` when the calibration does not record its PSD (the check is skipped).
LocateOptions ToLocateOptions(const LocateFlags& flags, const calib::Calibration& calibration,
                              std::vector<std::string>* notes = nullptr);

}  // namespace vlp::locate
