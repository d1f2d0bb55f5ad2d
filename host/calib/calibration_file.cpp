#include "vlp/calib/calibration_file.h"

#include <cstdio>
#include <fstream>

#include "vlp/calib/toml_reading.h"
#include "vlp/common/error.h"

namespace vlp::calib {
namespace {

constexpr double kDegPerRad = 57.295779513082320876798;

std::string Num(double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  std::string s(buffer);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";  // keep TOML floats floats
  return s;
}

}  // namespace

const EmitterPosition* Calibration::FindEmitter(const std::string& id) const {
  for (const auto& e : emitters)
    if (e.id == id) return &e;
  return nullptr;
}

Calibration ReadCalibration(const std::string& path) {
  const toml::table root = ParseTomlFile(path);
  RejectUnknownKeys(root, path, "", {"receiver", "emitter", "fit"});
  Calibration c;
  const toml::table& rx = RequireTable(root, path, "receiver");
  RejectUnknownKeys(rx, path, "receiver",
                    {"f_mm", "cx_mm", "cy_mm", "k1_per_mm2", "k2_per_mm4", "alpha_deg", "beta_deg",
                     "gamma_deg", "plane_z_mm", "impact_sigma_mm", "sigma_f_mm", "sigma_cx_mm",
                     "sigma_cy_mm", "sigma_k1_per_mm2", "sigma_k2_per_mm4", "sigma_alpha_deg",
                     "sigma_beta_deg", "sigma_gamma_deg"});
  c.intrinsics.f_mm = RequireNumber(rx, path, "receiver", "f_mm");
  c.intrinsics.cx_mm = RequireNumber(rx, path, "receiver", "cx_mm");
  c.intrinsics.cy_mm = RequireNumber(rx, path, "receiver", "cy_mm");
  c.intrinsics.k1 = RequireNumber(rx, path, "receiver", "k1_per_mm2");
  c.intrinsics.k2 = NumberOr(rx, path, "receiver", "k2_per_mm4", 0.0);
  c.misalignment.alpha_rad = RequireNumber(rx, path, "receiver", "alpha_deg") / kDegPerRad;
  c.misalignment.beta_rad = RequireNumber(rx, path, "receiver", "beta_deg") / kDegPerRad;
  c.misalignment.gamma_rad = RequireNumber(rx, path, "receiver", "gamma_deg") / kDegPerRad;
  c.plane_z_mm = RequireNumber(rx, path, "receiver", "plane_z_mm");
  c.impact_sigma_mm = NumberOr(rx, path, "receiver", "impact_sigma_mm", c.impact_sigma_mm);
  c.sigma_f_mm = NumberOr(rx, path, "receiver", "sigma_f_mm", 0);
  c.sigma_cx_mm = NumberOr(rx, path, "receiver", "sigma_cx_mm", 0);
  c.sigma_cy_mm = NumberOr(rx, path, "receiver", "sigma_cy_mm", 0);
  c.sigma_k1 = NumberOr(rx, path, "receiver", "sigma_k1_per_mm2", 0);
  c.sigma_k2 = NumberOr(rx, path, "receiver", "sigma_k2_per_mm4", 0);
  c.sigma_alpha_deg = NumberOr(rx, path, "receiver", "sigma_alpha_deg", 0);
  c.sigma_beta_deg = NumberOr(rx, path, "receiver", "sigma_beta_deg", 0);
  c.sigma_gamma_deg = NumberOr(rx, path, "receiver", "sigma_gamma_deg", 0);
  if (!(c.intrinsics.f_mm > 0)) throw Error(path, "[receiver] f_mm must be > 0");
  if (!(c.impact_sigma_mm > 0)) throw Error(path, "[receiver] impact_sigma_mm must be > 0");

  const toml::node* emitters = root.get("emitter");
  if (emitters == nullptr || !emitters->is_array_of_tables() || emitters->as_array()->empty())
    throw Error(path, "missing [[emitter]] tables");
  for (const toml::node& node : *emitters->as_array()) {
    const toml::table& t = *node.as_table();
    RejectUnknownKeys(t, path, "emitter", {"id", "x_mm", "y_mm", "z_mm", "sigma_x_mm", "sigma_y_mm", "sigma_z_mm"});
    EmitterPosition e;
    e.id = RequireIdText(t, path, "emitter", "id");
    e.xyz_mm[0] = RequireNumber(t, path, "emitter", "x_mm");
    e.xyz_mm[1] = RequireNumber(t, path, "emitter", "y_mm");
    e.xyz_mm[2] = RequireNumber(t, path, "emitter", "z_mm");
    e.sigma_mm[0] = NumberOr(t, path, "emitter", "sigma_x_mm", 0);
    e.sigma_mm[1] = NumberOr(t, path, "emitter", "sigma_y_mm", 0);
    e.sigma_mm[2] = NumberOr(t, path, "emitter", "sigma_z_mm", 0);
    if (c.FindEmitter(e.id) != nullptr) throw Error(path, "emitter id '" + e.id + "' appears twice");
    c.emitters.push_back(e);
  }
  if (const toml::node* fit = root.get("fit"); fit != nullptr && fit->is_table()) {
    RejectUnknownKeys(*fit->as_table(), path, "fit", {"reprojection_rms_um", "warnings"});
    c.reprojection_rms_um = NumberOr(*fit->as_table(), path, "fit", "reprojection_rms_um", 0);
    if (const toml::array* w = (*fit->as_table())["warnings"].as_array()) {
      for (const auto& item : *w)
        if (auto s = item.value<std::string>()) c.warnings.push_back(*s);
    }
  }
  return c;
}

void WriteCalibration(const std::string& path, const Calibration& c) {
  std::ofstream out(path);
  if (!out) throw Error(path, "cannot open for writing");
  out << "# Written by `vlp calibrate`; read by `vlp locate`. Angles in degrees, lengths in mm.\n"
      << "# sigma_* are 1-sigma uncertainties from ceres::Covariance (0 = held fixed).\n"
      << "[receiver]\n"
      << "f_mm = " << Num(c.intrinsics.f_mm) << "\n"
      << "cx_mm = " << Num(c.intrinsics.cx_mm) << "\n"
      << "cy_mm = " << Num(c.intrinsics.cy_mm) << "\n"
      << "k1_per_mm2 = " << Num(c.intrinsics.k1) << "\n"
      << "k2_per_mm4 = " << Num(c.intrinsics.k2) << "\n"
      << "alpha_deg = " << Num(c.misalignment.alpha_rad * kDegPerRad) << "\n"
      << "beta_deg = " << Num(c.misalignment.beta_rad * kDegPerRad) << "\n"
      << "gamma_deg = " << Num(c.misalignment.gamma_rad * kDegPerRad) << "\n"
      << "plane_z_mm = " << Num(c.plane_z_mm) << "\n"
      << "impact_sigma_mm = " << Num(c.impact_sigma_mm) << "\n"
      << "sigma_f_mm = " << Num(c.sigma_f_mm) << "\n"
      << "sigma_cx_mm = " << Num(c.sigma_cx_mm) << "\n"
      << "sigma_cy_mm = " << Num(c.sigma_cy_mm) << "\n"
      << "sigma_k1_per_mm2 = " << Num(c.sigma_k1) << "\n"
      << "sigma_k2_per_mm4 = " << Num(c.sigma_k2) << "\n"
      << "sigma_alpha_deg = " << Num(c.sigma_alpha_deg) << "\n"
      << "sigma_beta_deg = " << Num(c.sigma_beta_deg) << "\n"
      << "sigma_gamma_deg = " << Num(c.sigma_gamma_deg) << "\n";
  for (const auto& e : c.emitters) {
    out << "\n[[emitter]]\nid = \"" << e.id << "\"\n"
        << "x_mm = " << Num(e.xyz_mm[0]) << "\ny_mm = " << Num(e.xyz_mm[1]) << "\nz_mm = " << Num(e.xyz_mm[2])
        << "\nsigma_x_mm = " << Num(e.sigma_mm[0]) << "\nsigma_y_mm = " << Num(e.sigma_mm[1])
        << "\nsigma_z_mm = " << Num(e.sigma_mm[2]) << "\n";
  }
  out << "\n[fit]\nreprojection_rms_um = " << Num(c.reprojection_rms_um) << "\nwarnings = [";
  for (size_t i = 0; i < c.warnings.size(); ++i) {
    std::string w;
    for (char ch : c.warnings[i]) w += (ch == '"' || ch == '\\') ? ' ' : ch;
    out << (i ? ", " : "") << "\"" << w << "\"";
  }
  out << "]\n";
  if (!out) throw Error(path, "write failed");
}

}  // namespace vlp::calib
