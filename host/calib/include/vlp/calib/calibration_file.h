// calib.toml: the result of `vlp calibrate`, read by `vlp locate`.
#pragma once

#include <cmath>
#include <ostream>
#include <string>
#include <vector>

#include "vlp/geometry/receiver_parameters.h"
#include "vlp/optics/wall_reflection.h"

namespace vlp {
class TomlDocument;
}

namespace vlp::calib {

struct EmitterPosition {
  std::string id;  // matches the `emitter` column of impact CSVs
  double xyz_mm[3];
  double sigma_mm[3] = {0, 0, 0};  // 1-sigma from the calibration (0 = not estimated)
  // Its beam's half-power angle (pointing straight down): what the wall
  // model (`walls`) needs of it.
  double half_power_angle_deg = 60.0;
};

struct Calibration {
  geometry::ReceiverIntrinsics<double> intrinsics{8.0, 0.0, 0.0, 0.0, 0.0};
  geometry::Misalignment<double> misalignment{0.0, 0.0, 0.0};
  std::vector<EmitterPosition> emitters;
  double plane_z_mm = 0.0;         // lens height of the receiver's motion plane
  double impact_sigma_mm = 0.002;  // impact-point noise used for fix covariances
  // Active area of the PSD the calibration was made with (site.toml [psd]);
  // NaN: not recorded (a calib.toml written before the keys existed).
  double psd_length_x_mm = NAN, psd_length_y_mm = NAN;
  bool HasPsdLength() const { return std::isfinite(psd_length_x_mm) && std::isfinite(psd_length_y_mm); }
  // 1-sigma of the receiver parameters, in file units (mm, 1/mm^2, deg), 0 = fixed.
  double sigma_f_mm = 0, sigma_cx_mm = 0, sigma_cy_mm = 0, sigma_k1 = 0, sigma_k2 = 0;
  double sigma_alpha_deg = 0, sigma_beta_deg = 0, sigma_gamma_deg = 0;
  double reprojection_rms_um = 0;
  std::vector<std::string> warnings;
  // The estimated parameters' joint covariance (ceres::Covariance), in file
  // units (mm, 1/mm^2, 1/mm^4, deg), row-major over covariance_parameters:
  // f_mm, cx_mm, cy_mm, k1_per_mm2, k2_per_mm4, alpha_deg, beta_deg,
  // gamma_deg, emitter.<id>.x_mm / y_mm / z_mm, emitters.z_mm (the common
  // height); empty: none (held fixed, or the truth). The sigma_* above are
  // its diagonal's roots; locate needs the whole matrix, because the
  // emitters' and the misalignment's errors largely cancel in a fix.
  std::vector<std::string> covariance_parameters;
  std::vector<double> covariance;
  // Reflecting walls of the site (site.toml [[wall]]): locate removes the
  // shift of each impact point they predict (docs/geometry.md "Walls").
  std::vector<optics::WallPanel> walls;

  const EmitterPosition* FindEmitter(const std::string& id) const;
};

Calibration ReadCalibration(const std::string& path);
Calibration ReadCalibration(const TomlDocument& doc);
// Replaces `path` atomically (vlp/common/output_file.h).
void WriteCalibration(const std::string& path, const Calibration& calibration);
// written_by: the header comment's writer (`vlp simulate --true-calib` writes the truth).
void WriteCalibration(std::ostream& out, const Calibration& calibration, const char* written_by = "vlp calibrate");

}  // namespace vlp::calib
