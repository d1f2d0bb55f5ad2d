#include "vlp/calib/site_file.h"

#include <cstdint>

#include "vlp/common/error.h"
#include "vlp/common/toml_reader.h"
#include "vlp/optics/wall_panel_toml.h"

namespace vlp::calib {

const SiteEmitter* Site::FindEmitter(const std::string& id) const {
  for (const auto& e : emitters)
    if (e.id == id) return &e;
  return nullptr;
}

namespace {

// An emitter id: a TOML integer (as the firmware's frames carry it) or a
// string name.
std::string IdText(const TomlTable& t) {
  return t.IsString("id") ? t.String("id") : std::to_string(t.Integer("id", 0, 65535));
}

}  // namespace

Site ReadSite(const std::string& path) { return ReadSite(TomlDocument::Load(path)); }

Site ReadSite(const TomlDocument& doc) {
  const TomlTable root = doc.Root();
  Site s;
  const TomlTable psd = root.Table("psd");
  // [psd] size_*_mm was this file's name for what receiver.toml and
  // scenario.toml call length_*_mm.
  const char* x_key = psd.Renamed("length_x_mm", "size_x_mm");
  const char* y_key = psd.Renamed("length_y_mm", "size_y_mm");
  s.psd_size_x_mm = psd.Number(x_key ? x_key : "length_x_mm");
  s.psd_size_y_mm = psd.Number(y_key ? y_key : "length_y_mm");
  psd.Finish();

  const TomlTable lens = root.Table("lens");
  s.f_nominal_mm = lens.Number("f_nominal_mm");
  s.f_min_mm = lens.OptionalNumber("f_min_mm").value_or(0.9 * s.f_nominal_mm);
  s.f_max_mm = lens.OptionalNumber("f_max_mm").value_or(1.1 * s.f_nominal_mm);
  s.center_bound_mm = lens.OptionalNumber("center_bound_mm").value_or(s.center_bound_mm);
  s.k1_bound_per_mm2 = lens.OptionalNumber("k1_bound_per_mm2").value_or(s.k1_bound_per_mm2);
  s.fit_k2 = lens.OptionalBool("fit_k2").value_or(s.fit_k2);
  s.k2_bound_per_mm4 = lens.OptionalNumber("k2_bound_per_mm4").value_or(s.k2_bound_per_mm4);
  lens.Finish();
  if (!(s.f_min_mm < s.f_nominal_mm && s.f_nominal_mm < s.f_max_mm))
    lens.Fail("f_nominal_mm", "need f_min_mm < f_nominal_mm < f_max_mm");
  if (!(s.center_bound_mm > 0) || !(s.k1_bound_per_mm2 > 0) || !(s.k2_bound_per_mm4 > 0))
    lens.FailTable("bounds must be > 0");

  if (const auto m = root.OptionalTable("misalignment")) {
    s.misalignment_bound_deg = m->OptionalNumber("bound_deg").value_or(s.misalignment_bound_deg);
    m->Finish();
    if (!(s.misalignment_bound_deg > 0)) m->Fail("bound_deg", "must be > 0");
  }
  if (const auto t = root.OptionalTable("calibration")) {
    s.impact_sigma_mm = t->OptionalNumber("impact_sigma_mm").value_or(s.impact_sigma_mm);
    s.common_emitter_height = t->OptionalBool("common_emitter_height").value_or(s.common_emitter_height);
    s.emitter_prior = t->OptionalBool("emitter_prior").value_or(s.emitter_prior);
    s.fix_emitters = t->OptionalBool("fix_emitters").value_or(s.fix_emitters);
    s.starts = static_cast<int>(t->OptionalInteger("starts", 1, 100000).value_or(s.starts));
    s.seed = static_cast<unsigned>(t->OptionalInteger("seed", 0, UINT32_MAX).value_or(s.seed));
    if (t->Has("robust_loss"))
      s.robust_loss = t->Choice<std::string>("robust_loss", {{"none", "none"}, {"huber", "huber"}, {"cauchy", "cauchy"}});
    s.robust_scale = t->OptionalNumber("robust_scale").value_or(s.robust_scale);
    t->Finish();
    if (!(s.impact_sigma_mm > 0)) t->Fail("impact_sigma_mm", "must be > 0");
  }
  const std::vector<TomlTable> emitters = root.TableArray("emitter");
  if (emitters.empty()) root.FailTable("missing [[emitter]] tables");
  for (const TomlTable& t : emitters) {
    SiteEmitter e;
    e.id = IdText(t);
    e.xyz_mm[0] = t.Number("x_mm");
    e.xyz_mm[1] = t.Number("y_mm");
    e.xyz_mm[2] = t.Number("z_mm");
    e.tolerance_mm = t.Number("tolerance_mm");
    e.half_power_angle_deg = t.OptionalNumber("half_power_angle_deg", 1e-3, 89.999).value_or(e.half_power_angle_deg);
    t.Finish();
    if (!(e.tolerance_mm > 0)) t.Fail("tolerance_mm", "must be > 0");
    if (s.FindEmitter(e.id) != nullptr) t.Fail("id", "emitter id '" + e.id + "' appears twice");
    s.emitters.push_back(e);
  }
  for (const TomlTable& t : root.TableArray("wall")) s.walls.push_back(optics::ReadWallPanel(t, optics::WallKeys::kAsKnown));
  root.Finish();
  return s;
}

}  // namespace vlp::calib
