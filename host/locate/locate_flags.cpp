#include "vlp/locate/locate_flags.h"

#include "vlp/common/error.h"

namespace vlp::locate {

void AddLocateFlags(CLI::App* sub, LocateFlags* flags) {
  auto* height = sub->add_option("--height-mm", flags->height_mm, "known lens height z (mm; default plane_z_mm)");
  sub->add_flag("--compute-height", flags->compute_height, "compute the height from 2 emitters")->excludes(height);
  sub->add_option("--yaw-deg", flags->yaw_deg, "known yaw (deg), enables 1-emitter fixes");
  sub->add_flag("--level", flags->level,
                "with >=3 emitters keep roll = pitch = 0 and fit x, y, yaw (+ z with --compute-height)");
  sub->add_option("--max-incidence-deg", flags->max_incidence_deg,
                  "trust only impact points whose ray is within this angle of the optical axis\n"
                  "(the threshold angle of `vlp boundaries`)");
}

LocateOptions ToLocateOptions(const LocateFlags& flags, const calib::Calibration& calibration) {
  LocateOptions o;
  o.height_mode = flags.compute_height ? HeightMode::kComputed : HeightMode::kKnown;
  o.height_mm = std::isnan(flags.height_mm) ? calibration.plane_z_mm : flags.height_mm;
  o.level = flags.level;
  o.yaw_known = !std::isnan(flags.yaw_deg);
  o.yaw_rad = o.yaw_known ? flags.yaw_deg / 57.295779513082320876798 : 0.0;
  if (!std::isnan(flags.max_incidence_deg)) {
    if (!(flags.max_incidence_deg > 0 && flags.max_incidence_deg < 90))
      throw Error("--max-incidence-deg", "must be between 0 and 90 deg");
    o.max_incidence_rad = flags.max_incidence_deg / 57.295779513082320876798;
  }
  return o;
}

}  // namespace vlp::locate
