#include "vlp/calib/site_file.h"

#include "vlp/calib/toml_reading.h"
#include "vlp/common/error.h"

namespace vlp::calib {

const SiteEmitter* Site::FindEmitter(const std::string& id) const {
  for (const auto& e : emitters)
    if (e.id == id) return &e;
  return nullptr;
}

Site ReadSite(const std::string& path) {
  const toml::table root = ParseTomlFile(path);
  RejectUnknownKeys(root, path, "", {"psd", "lens", "misalignment", "calibration", "emitter"});
  Site s;
  const toml::table& psd = RequireTable(root, path, "psd");
  RejectUnknownKeys(psd, path, "psd", {"size_x_mm", "size_y_mm"});
  s.psd_size_x_mm = RequireNumber(psd, path, "psd", "size_x_mm");
  s.psd_size_y_mm = RequireNumber(psd, path, "psd", "size_y_mm");

  const toml::table& lens = RequireTable(root, path, "lens");
  RejectUnknownKeys(lens, path, "lens",
                    {"f_nominal_mm", "f_min_mm", "f_max_mm", "center_bound_mm", "k1_bound_per_mm2", "fit_k2",
                     "k2_bound_per_mm4"});
  s.f_nominal_mm = RequireNumber(lens, path, "lens", "f_nominal_mm");
  s.f_min_mm = NumberOr(lens, path, "lens", "f_min_mm", 0.9 * s.f_nominal_mm);
  s.f_max_mm = NumberOr(lens, path, "lens", "f_max_mm", 1.1 * s.f_nominal_mm);
  s.center_bound_mm = NumberOr(lens, path, "lens", "center_bound_mm", s.center_bound_mm);
  s.k1_bound_per_mm2 = NumberOr(lens, path, "lens", "k1_bound_per_mm2", s.k1_bound_per_mm2);
  s.fit_k2 = BoolOr(lens, path, "lens", "fit_k2", s.fit_k2);
  s.k2_bound_per_mm4 = NumberOr(lens, path, "lens", "k2_bound_per_mm4", s.k2_bound_per_mm4);
  if (!(s.f_min_mm < s.f_nominal_mm && s.f_nominal_mm < s.f_max_mm))
    throw Error(path, "[lens] need f_min_mm < f_nominal_mm < f_max_mm");
  if (!(s.center_bound_mm > 0) || !(s.k1_bound_per_mm2 > 0) || !(s.k2_bound_per_mm4 > 0))
    throw Error(path, "[lens] bounds must be > 0");

  if (const toml::node* m = root.get("misalignment")) {
    if (!m->is_table()) throw Error(path, "[misalignment] must be a table");
    RejectUnknownKeys(*m->as_table(), path, "misalignment", {"bound_deg"});
    s.misalignment_bound_deg = NumberOr(*m->as_table(), path, "misalignment", "bound_deg", s.misalignment_bound_deg);
    if (!(s.misalignment_bound_deg > 0)) throw Error(path, "[misalignment] bound_deg must be > 0");
  }
  if (const toml::node* c = root.get("calibration")) {
    if (!c->is_table()) throw Error(path, "[calibration] must be a table");
    const toml::table& t = *c->as_table();
    RejectUnknownKeys(t, path, "calibration",
                      {"impact_sigma_mm", "common_emitter_height", "emitter_prior", "fix_emitters", "starts", "seed", "robust_loss",
                       "robust_scale"});
    s.impact_sigma_mm = NumberOr(t, path, "calibration", "impact_sigma_mm", s.impact_sigma_mm);
    s.common_emitter_height = BoolOr(t, path, "calibration", "common_emitter_height", s.common_emitter_height);
    s.emitter_prior = BoolOr(t, path, "calibration", "emitter_prior", s.emitter_prior);
    s.fix_emitters = BoolOr(t, path, "calibration", "fix_emitters", s.fix_emitters);
    s.starts = static_cast<int>(NumberOr(t, path, "calibration", "starts", s.starts));
    s.seed = static_cast<unsigned>(NumberOr(t, path, "calibration", "seed", s.seed));
    if (const toml::node* loss = t.get("robust_loss")) {
      const auto text = loss->value<std::string>();
      if (!text || (*text != "none" && *text != "huber" && *text != "cauchy"))
        throw Error(path, "[calibration] robust_loss: expected \"none\", \"huber\" or \"cauchy\"");
      s.robust_loss = *text;
    }
    s.robust_scale = NumberOr(t, path, "calibration", "robust_scale", s.robust_scale);
    if (!(s.impact_sigma_mm > 0)) throw Error(path, "[calibration] impact_sigma_mm must be > 0");
    if (s.starts < 1) throw Error(path, "[calibration] starts must be >= 1");
  }
  const toml::node* emitters = root.get("emitter");
  if (emitters == nullptr || !emitters->is_array_of_tables() || emitters->as_array()->empty())
    throw Error(path, "missing [[emitter]] tables");
  for (const toml::node& node : *emitters->as_array()) {
    const toml::table& t = *node.as_table();
    RejectUnknownKeys(t, path, "emitter", {"id", "x_mm", "y_mm", "z_mm", "tolerance_mm"});
    SiteEmitter e;
    e.id = RequireIdText(t, path, "emitter", "id");
    e.xyz_mm[0] = RequireNumber(t, path, "emitter", "x_mm");
    e.xyz_mm[1] = RequireNumber(t, path, "emitter", "y_mm");
    e.xyz_mm[2] = RequireNumber(t, path, "emitter", "z_mm");
    e.tolerance_mm = RequireNumber(t, path, "emitter", "tolerance_mm");
    if (!(e.tolerance_mm > 0)) throw Error(path, "[emitter] " + e.id + ": tolerance_mm must be > 0");
    if (s.FindEmitter(e.id) != nullptr) throw Error(path, "emitter id '" + e.id + "' appears twice");
    s.emitters.push_back(e);
  }
  return s;
}

}  // namespace vlp::calib
