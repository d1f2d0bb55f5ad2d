// site.toml: what is known about the site before calibrating — emitters'
// measured positions with their tolerance, the PSD, the lens' nominal focal
// length and the bounds of the weak calibration. See docs/site-toml.md.
#pragma once

#include <string>
#include <vector>

#include "vlp/optics/wall_reflection.h"

namespace vlp {
class TomlDocument;
}

namespace vlp::calib {

struct SiteEmitter {
  std::string id;
  double xyz_mm[3];
  double tolerance_mm;  // +- bound of the calibrated position around xyz_mm
  double half_power_angle_deg = 60.0;  // its beam (straight down), for the wall model
};

struct Site {
  std::vector<SiteEmitter> emitters;
  std::vector<optics::WallPanel> walls;  // [[wall]]: copied into calib.toml for locate
  double psd_size_x_mm = 9.0, psd_size_y_mm = 9.0;
  double f_nominal_mm = 8.0, f_min_mm = 7.0, f_max_mm = 9.0;
  double center_bound_mm = 0.5;
  double k1_bound_per_mm2 = 0.01;
  bool fit_k2 = false;
  double k2_bound_per_mm4 = 1e-4;
  double misalignment_bound_deg = 2.0;
  double impact_sigma_mm = 0.002;
  bool common_emitter_height = false;
  bool emitter_prior = true;  // Gaussian prior sigma = tolerance / sqrt(3) besides the bound
  bool fix_emitters = false;  // hold emitters at their measured positions (formal calibration)
  int starts = 8;
  unsigned seed = 1;
  std::string robust_loss = "none";  // none | huber | cauchy
  double robust_scale = 3.0;         // in units of impact_sigma_mm

  const SiteEmitter* FindEmitter(const std::string& id) const;
};

Site ReadSite(const std::string& path);
Site ReadSite(const TomlDocument& doc);

}  // namespace vlp::calib
