#include "vlp/locate/locate_flags.h"

#include <cstdio>

#include "vlp/common/cli_options.h"
#include "vlp/common/error.h"
#include "vlp/frames/output_frame.h"
#include "vlp/geometry/angle_units.h"

namespace vlp::locate {
namespace {

std::string FormatLengths(double x, double y) {
  char text[64];
  std::snprintf(text, sizeof text, "%g x %g", x, y);
  return text;
}

}  // namespace

void AddLocateFlags(CLI::App* sub, LocateFlags* flags) {
  auto* height = sub->add_option("--height-mm", flags->height_mm, "known lens height z (mm; default plane_z_mm)")
                     ->check(vlp::cli::Finite())
                     ->default_str("");
  sub->add_flag("--compute-height", flags->compute_height, "compute the height from 2 emitters")->excludes(height);
  sub->add_option("--yaw-deg", flags->yaw_deg, "known yaw (deg), enables 1-emitter fixes (default: unknown)")
      ->check(vlp::cli::Finite())
      ->default_str("");
  sub->add_flag("--level", flags->level,
                "with >=3 emitters keep roll = pitch = 0 and fit x, y, yaw (+ z with --compute-height)");
  sub->add_option("--max-incidence-deg", flags->max_incidence_deg,
                  "trust only impact points whose ray is within this angle of the optical axis\n"
                  "(the threshold angle of `vlp boundaries`; default: every angle)")
      ->check(vlp::cli::InRange(0, 90, true, true))
      ->default_str("");
  sub->add_option("--psd-length-mm", flags->psd_length_mm,
                  "X,Y: active lengths of the PSD the impact rows came from (receiver.toml [psd]); must match\n"
                  "calib.toml's psd_length_*_mm. Impact points off the PSD are not used (default: calib.toml's)")
      ->delimiter(',')
      ->expected(2)
      ->check(vlp::cli::Finite());
  sub->add_option("--frames", flags->frames,
                  "frames.toml: write the robot body's pose in this output frame (ENU or NED, origin, yaw;\n"
                  "the sensor's lever arm and mounting; docs/frames.md). Default: the sensor's pose in the site frame");
}

LocateOptions ToLocateOptions(const LocateFlags& flags, const calib::Calibration& calibration,
                              std::vector<std::string>* notes) {
  LocateOptions o;
  o.height_mode = flags.compute_height ? HeightMode::kComputed : HeightMode::kKnown;
  o.height_mm = std::isnan(flags.height_mm) ? calibration.plane_z_mm : flags.height_mm;
  o.level = flags.level;
  o.yaw_known = !std::isnan(flags.yaw_deg);
  o.yaw_rad = o.yaw_known ? flags.yaw_deg / geometry::kDegreesPerRadian : 0.0;
  if (!std::isnan(flags.max_incidence_deg)) {
    if (!(flags.max_incidence_deg > 0 && flags.max_incidence_deg < 90))
      throw Error("--max-incidence-deg", "must be between 0 and 90 deg");
    o.max_incidence_rad = flags.max_incidence_deg / geometry::kDegreesPerRadian;
  }
  if (!flags.psd_length_mm.empty()) {
    const double x = flags.psd_length_mm[0], y = flags.psd_length_mm[1];
    if (!(x > 0 && y > 0)) throw Error("--psd-length-mm", "both lengths must be > 0 mm");
    if (calibration.HasPsdLength() && (x != calibration.psd_length_x_mm || y != calibration.psd_length_y_mm)) {
      throw Error("--psd-length-mm", FormatLengths(x, y) + " mm is not the PSD the calibration was made for (" +
                                         FormatLengths(calibration.psd_length_x_mm, calibration.psd_length_y_mm) +
                                         " mm, calib.toml [receiver] psd_length_*_mm)");
    }
    o.psd_length_x_mm = x;
    o.psd_length_y_mm = y;
  } else if (calibration.HasPsdLength()) {
    o.psd_length_x_mm = calibration.psd_length_x_mm;
    o.psd_length_y_mm = calibration.psd_length_y_mm;
  }
  if (!calibration.HasPsdLength() && notes != nullptr) {
    notes->push_back("calib.toml does not record its PSD size (psd_length_*_mm): the PSD check is skipped" +
                     std::string(flags.psd_length_mm.empty() ? "" : "; impacts bounded by --psd-length-mm"));
  }
  return o;
}

std::optional<frames::FrameSetup> ReadFramesFlag(const LocateFlags& flags) {
  if (flags.frames.empty()) return std::nullopt;
  return frames::ReadFrames(flags.frames);
}

void ApplyOutputFrame(const frames::FrameSetup& setup, WindowFix* w) {
  Fix& fix = w->fix;
  if (!w->has_pose()) return;
  const auto& p = fix.pose;
  for (const double v : {p.x_mm, p.y_mm, p.z_mm, p.yaw_rad, p.roll_rad, p.pitch_rad})
    if (!std::isfinite(v)) return;
  frames::PoseWithCovariance out;
  std::string why;
  if (!frames::ToOutputFrame(setup, fix.pose, fix.covariance, &out, &why)) {
    const double nan = std::nan("");
    // No pose in the output frame: the window has no fix (and says why).
    w->verdict = Verdict::kNoFix;
    w->detail = why;
    fix.ok = false;
    fix.error = why;
    fix.pose = {nan, nan, nan, nan, nan, nan};
    fix.covariance.setZero();
    fix.quality = 0;
    return;
  }
  fix.pose = out.pose;
  fix.covariance = out.covariance;
}

}  // namespace vlp::locate
