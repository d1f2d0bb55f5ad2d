#include "vlp/frames/frames_file.h"

#include <cmath>
#include <vector>

#include "vlp/common/toml_reader.h"
#include "vlp/geometry/angle_units.h"

namespace vlp::frames {
namespace {

using geometry::kRadiansPerDegree;

// An array of 3 angles in degrees, each within ±360.
std::vector<double> Angles(const TomlTable& t, const char* key) {
  std::vector<double> v = t.Numbers(key, 3);
  for (const double a : v)
    if (!(std::abs(a) <= 360)) t.Fail(key, "every angle must be within ±360 deg");
  return v;
}

}  // namespace

const char* AxesName(Axes axes) { return axes == Axes::kNed ? "ned" : "enu"; }

FrameSetup ReadFrames(const std::string& path) { return ReadFrames(TomlDocument::Load(path)); }

FrameSetup ReadFrames(const TomlDocument& doc) {
  const TomlTable root = doc.Root();
  FrameSetup f;

  const TomlTable output = root.Table("output");
  f.output.axes = output.Choice<Axes>("axes", {{"enu", Axes::kEnu}, {"ned", Axes::kNed}});
  const std::vector<double> origin = output.Numbers("origin_site_mm", 3);
  for (int i = 0; i < 3; ++i) f.output.origin_site_mm[i] = origin[i];
  f.output.yaw_rad = output.Number("yaw_deg", -360, 360) * kRadiansPerDegree;
  output.Finish();

  const TomlTable mount = root.Table("mount");
  const std::vector<double> lever = mount.Numbers("lever_arm_mm", 3);
  for (int i = 0; i < 3; ++i) f.mount.lever_arm_mm[i] = lever[i];
  const std::vector<double> rotation = Angles(mount, "rotation_deg");
  f.mount.yaw_rad = rotation[0] * kRadiansPerDegree;
  f.mount.roll_rad = rotation[1] * kRadiansPerDegree;
  f.mount.pitch_rad = rotation[2] * kRadiansPerDegree;
  mount.Finish();

  if (const auto g = root.OptionalTable("geodetic")) {
    Geodetic geo;
    geo.lat_deg = g->Number("lat_deg", -90, 90);
    geo.lon_deg = g->Number("lon_deg", -180, 180);
    geo.alt_m = g->Number("alt_m", -1e4, 1e5);
    g->Finish();
    f.geodetic = geo;
  }
  root.Finish();
  return f;
}

}  // namespace vlp::frames
