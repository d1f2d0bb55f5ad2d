// The positioning flags `vlp locate` and `vlp live` share: one set of
// command-line options and one mapping to LocateOptions.
#pragma once

#include <CLI/CLI.hpp>

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "vlp/calib/calibration_file.h"
#include "vlp/frames/frames_file.h"
#include "vlp/locate/locate.h"
#include "vlp/locate/locate_file.h"

namespace vlp::locate {

struct LocateFlags {
  double height_mm = NAN;  // NaN: the calibration's plane_z_mm
  bool compute_height = false;
  double yaw_deg = NAN;    // NaN: unknown (no 1-emitter fixes)
  bool level = false;
  double max_incidence_deg = NAN;  // NaN: every incidence is trusted
  std::vector<double> psd_length_mm;  // X, Y of the PSD the rows came from; empty: unknown
  std::string frames;  // frames.toml (docs/frames.md); empty: sensor poses in the site frame
};

// --height-mm | --compute-height, --yaw-deg, --level, --max-incidence-deg,
// --psd-length-mm, --frames on sub.
void AddLocateFlags(CLI::App* sub, LocateFlags* flags);

// Throws if --psd-length-mm differs from the calibration's PSD; a note in
// `notes` when the calibration does not record its PSD (the check is skipped).
LocateOptions ToLocateOptions(const LocateFlags& flags, const calib::Calibration& calibration,
                              std::vector<std::string>* notes = nullptr);

// --frames' file read (its one-line error if bad); nullopt without --frames.
std::optional<frames::FrameSetup> ReadFramesFlag(const LocateFlags& flags);

// A located window's pose and covariance -> the body pose in the output
// frame (docs/frames.md), before its CSV line is written. A window without a
// finite pose is left as it is; one whose body has no Euler angles in the
// output frame (pitch ±90°) loses its fix, the reason in fix.error.
void ApplyOutputFrame(const frames::FrameSetup& frames, WindowFix* fix);

}  // namespace vlp::locate
