#include "vlp/optics/wall_panel_toml.h"

#include <cmath>
#include <cstdio>

#include "vlp/common/number_format.h"

namespace vlp::optics {
namespace {

Vec3 ReadVec3(const TomlTable& t, const char* key) {
  const auto v = t.Numbers(key, 3);
  return {v[0], v[1], v[2]};
}


void WriteVec3(std::ostream& out, const char* key, const Vec3& v) {
  out << key << " = [" << TomlFloat(v[0]) << ", " << TomlFloat(v[1]) << ", " << TomlFloat(v[2]) << "]\n";
}

}  // namespace

WallPanel ReadWallPanel(const TomlTable& t, WallKeys keys) {
  WallPanel w;
  w.corner_mm = ReadVec3(t, "corner_mm");
  w.edge_u_mm = ReadVec3(t, "edge_u_mm");
  w.edge_v_mm = ReadVec3(t, "edge_v_mm");
  w.reflectance = t.OptionalNumber("reflectance", 0.0, 1.0).value_or(w.reflectance);
  if (keys == WallKeys::kAsKnown) w.reflectance_sigma = t.OptionalNumber("reflectance_sigma", 0.0, 1.0).value_or(0.0);
  w.patches_u = static_cast<int>(t.OptionalInteger("patches_u", 1, 1000).value_or(w.patches_u));
  w.patches_v = static_cast<int>(t.OptionalInteger("patches_v", 1, 1000).value_or(w.patches_v));
  const Vec3& u = w.edge_u_mm;
  const Vec3& v = w.edge_v_mm;
  const double area = std::hypot(u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]);
  if (!(area > 0.0)) t.Fail("edge_v_mm", "parallel to edge_u_mm (or zero): the wall has no area");
  t.Finish();
  return w;
}

void WriteWallPanel(std::ostream& out, const WallPanel& w, WallKeys keys) {
  WriteVec3(out, "corner_mm", w.corner_mm);
  WriteVec3(out, "edge_u_mm", w.edge_u_mm);
  WriteVec3(out, "edge_v_mm", w.edge_v_mm);
  out << "reflectance = " << TomlFloat(w.reflectance) << "\n";
  if (keys == WallKeys::kAsKnown) out << "reflectance_sigma = " << TomlFloat(w.reflectance_sigma) << "\n";
  out << "patches_u = " << w.patches_u << "\npatches_v = " << w.patches_v << "\n";
}

}  // namespace vlp::optics
