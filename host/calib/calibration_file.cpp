#include "vlp/calib/calibration_file.h"

#include <cmath>
#include <cstdio>
#include <fstream>

#include "vlp/common/error.h"
#include "vlp/common/output_file.h"
#include "vlp/common/number_format.h"
#include "vlp/common/toml_reader.h"
#include "vlp/geometry/angle_units.h"
#include "vlp/optics/wall_panel_toml.h"

namespace vlp::calib {
namespace {

using vlp::geometry::kDegreesPerRadian;

// Emitter ids are integers in site.toml and in the firmware's frames: written
// as TOML integers so the file reads back as it was given. An id that is not a
// plain decimal integer (a name) stays a string; ReadCalibration reads both.
std::string TomlId(const std::string& id) {
  const bool plain_integer = !id.empty() && id.size() < 19 && (id == "0" || id[0] != '0') &&
                             id.find_first_not_of("0123456789") == std::string::npos;
  if (plain_integer) return id;
  std::string quoted = "\"";
  for (const char ch : id) {
    if (ch == '"' || ch == '\\') quoted += '\\';
    quoted += ch;
  }
  return quoted + "\"";
}

}  // namespace

namespace {
// Receiver parameters of the covariance, in file units.
const char* const kReceiverCovarianceParameters[] = {"f_mm",     "cx_mm",    "cy_mm",    "k1_per_mm2",
                                                      "k2_per_mm4", "alpha_deg", "beta_deg", "gamma_deg"};

bool IsCovarianceParameter(const Calibration& c, const std::string& name) {
  for (const char* p : kReceiverCovarianceParameters)
    if (name == p) return true;
  if (name == "emitters.z_mm") return true;
  const std::string prefix = "emitter.";
  if (name.compare(0, prefix.size(), prefix) != 0) return false;
  const size_t dot = name.rfind('.');
  if (dot <= prefix.size()) return false;
  const std::string coordinate = name.substr(dot + 1);
  return (coordinate == "x_mm" || coordinate == "y_mm" || coordinate == "z_mm") &&
         c.FindEmitter(name.substr(prefix.size(), dot - prefix.size())) != nullptr;
}
}  // namespace

const EmitterPosition* Calibration::FindEmitter(const std::string& id) const {
  for (const auto& e : emitters)
    if (e.id == id) return &e;
  return nullptr;
}

Calibration ReadCalibration(const std::string& path) { return ReadCalibration(TomlDocument::Load(path)); }

Calibration ReadCalibration(const TomlDocument& doc) {
  const TomlTable root = doc.Root();
  Calibration c;
  const TomlTable rx = root.Table("receiver");
  c.intrinsics.f_mm = rx.Number("f_mm");
  c.intrinsics.cx_mm = rx.Number("cx_mm");
  c.intrinsics.cy_mm = rx.Number("cy_mm");
  c.intrinsics.k1 = rx.Number("k1_per_mm2");
  c.intrinsics.k2 = rx.OptionalNumber("k2_per_mm4").value_or(0.0);
  c.misalignment.alpha_rad = rx.Number("alpha_deg") / kDegreesPerRadian;
  c.misalignment.beta_rad = rx.Number("beta_deg") / kDegreesPerRadian;
  c.misalignment.gamma_rad = rx.Number("gamma_deg") / kDegreesPerRadian;
  c.plane_z_mm = rx.Number("plane_z_mm");
  c.impact_sigma_mm = rx.OptionalNumber("impact_sigma_mm").value_or(c.impact_sigma_mm);
  const auto psd_x = rx.OptionalNumber("psd_length_x_mm"), psd_y = rx.OptionalNumber("psd_length_y_mm");
  c.sigma_f_mm = rx.OptionalNumber("sigma_f_mm").value_or(0);
  c.sigma_cx_mm = rx.OptionalNumber("sigma_cx_mm").value_or(0);
  c.sigma_cy_mm = rx.OptionalNumber("sigma_cy_mm").value_or(0);
  c.sigma_k1 = rx.OptionalNumber("sigma_k1_per_mm2").value_or(0);
  c.sigma_k2 = rx.OptionalNumber("sigma_k2_per_mm4").value_or(0);
  c.sigma_alpha_deg = rx.OptionalNumber("sigma_alpha_deg").value_or(0);
  c.sigma_beta_deg = rx.OptionalNumber("sigma_beta_deg").value_or(0);
  c.sigma_gamma_deg = rx.OptionalNumber("sigma_gamma_deg").value_or(0);
  rx.Finish();
  if (!(c.intrinsics.f_mm > 0)) rx.Fail("f_mm", "must be > 0");
  if (!(c.impact_sigma_mm > 0)) rx.Fail("impact_sigma_mm", "must be > 0");
  if (psd_x.has_value() != psd_y.has_value())
    rx.Fail(psd_x ? "psd_length_x_mm" : "psd_length_y_mm", "psd_length_x_mm and psd_length_y_mm go together");
  if (psd_x) {
    if (!(*psd_x > 0)) rx.Fail("psd_length_x_mm", "must be > 0");
    if (!(*psd_y > 0)) rx.Fail("psd_length_y_mm", "must be > 0");
    c.psd_length_x_mm = *psd_x;
    c.psd_length_y_mm = *psd_y;
  }

  const std::vector<TomlTable> emitters = root.TableArray("emitter");
  if (emitters.empty()) root.FailTable("missing [[emitter]] tables");
  for (const TomlTable& t : emitters) {
    EmitterPosition e;
    e.id = t.IsString("id") ? t.String("id") : std::to_string(t.Integer("id", 0, 65535));
    e.xyz_mm[0] = t.Number("x_mm");
    e.xyz_mm[1] = t.Number("y_mm");
    e.xyz_mm[2] = t.Number("z_mm");
    e.sigma_mm[0] = t.OptionalNumber("sigma_x_mm").value_or(0);
    e.sigma_mm[1] = t.OptionalNumber("sigma_y_mm").value_or(0);
    e.sigma_mm[2] = t.OptionalNumber("sigma_z_mm").value_or(0);
    e.half_power_angle_deg = t.OptionalNumber("half_power_angle_deg", 1e-3, 89.999).value_or(e.half_power_angle_deg);
    t.Finish();
    if (c.FindEmitter(e.id) != nullptr) t.Fail("id", "emitter id '" + e.id + "' appears twice");
    c.emitters.push_back(e);
  }
  if (const auto fit = root.OptionalTable("fit")) {
    c.reprojection_rms_um = fit->OptionalNumber("reprojection_rms_um").value_or(0);
    if (auto w = fit->OptionalStrings("warnings")) c.warnings = std::move(*w);
    fit->Finish();
  }
  if (const auto cov = root.OptionalTable("covariance")) {
    auto names = cov->OptionalStrings("parameters");
    if (!names || names->empty()) cov->Fail("parameters", "missing or empty (the matrix's row names)");
    for (size_t i = 0; i < names->size(); ++i) {
      const std::string& n = (*names)[i];
      if (!IsCovarianceParameter(c, n)) cov->Fail("parameters", "'" + n + "' is not a calibrated parameter of this file");
      for (size_t j = 0; j < i; ++j)
        if ((*names)[j] == n) cov->Fail("parameters", "'" + n + "' appears twice");
    }
    const size_t m = names->size();
    const std::vector<std::vector<double>> rows = cov->NumberRows("matrix", m);
    if (rows.size() != m) cov->Fail("matrix", std::to_string(rows.size()) + " rows for " + std::to_string(m) + " parameters");
    for (size_t i = 0; i < m; ++i) {
      if (!(rows[i][i] >= 0)) cov->Fail("matrix", "diagonal entry " + std::to_string(i + 1) + " is negative");
      for (size_t j = 0; j < m; ++j) {
        if (!std::isfinite(rows[i][j])) cov->Fail("matrix", "an entry is not finite");
        if (std::abs(rows[i][j] - rows[j][i]) > 1e-9 * std::sqrt(rows[i][i] * rows[j][j]) + 1e-300)
          cov->Fail("matrix", "not symmetric (row " + std::to_string(i + 1) + ", column " + std::to_string(j + 1) + ")");
        c.covariance.push_back(rows[i][j]);
      }
    }
    c.covariance_parameters = std::move(*names);
    cov->Finish();
  }
  for (const TomlTable& t : root.TableArray("wall")) c.walls.push_back(optics::ReadWallPanel(t, optics::WallKeys::kAsKnown));
  root.Finish();
  return c;
}

void WriteCalibration(const std::string& path, const Calibration& c) {
  OutputFile out(path);
  WriteCalibration(out.stream(), c);
  out.Commit();
}

void WriteCalibration(std::ostream& out, const Calibration& c, const char* written_by) {
  out << "# Written by `" << written_by << "`; read by `vlp locate`. Angles in degrees, lengths in mm.\n"
      << "# sigma_* are 1-sigma uncertainties from ceres::Covariance (0 = held fixed).\n"
      << "[receiver]\n"
      << "f_mm = " << TomlFloat(c.intrinsics.f_mm) << "\n"
      << "cx_mm = " << TomlFloat(c.intrinsics.cx_mm) << "\n"
      << "cy_mm = " << TomlFloat(c.intrinsics.cy_mm) << "\n"
      << "k1_per_mm2 = " << TomlFloat(c.intrinsics.k1) << "\n"
      << "k2_per_mm4 = " << TomlFloat(c.intrinsics.k2) << "\n"
      << "alpha_deg = " << TomlFloat(c.misalignment.alpha_rad * kDegreesPerRadian) << "\n"
      << "beta_deg = " << TomlFloat(c.misalignment.beta_rad * kDegreesPerRadian) << "\n"
      << "gamma_deg = " << TomlFloat(c.misalignment.gamma_rad * kDegreesPerRadian) << "\n"
      << "plane_z_mm = " << TomlFloat(c.plane_z_mm) << "\n"
      << "impact_sigma_mm = " << TomlFloat(c.impact_sigma_mm) << "\n";
  if (c.HasPsdLength()) {
    out << "psd_length_x_mm = " << TomlFloat(c.psd_length_x_mm) << "\n"
        << "psd_length_y_mm = " << TomlFloat(c.psd_length_y_mm) << "\n";
  }
  out << "sigma_f_mm = " << TomlFloat(c.sigma_f_mm) << "\n"
      << "sigma_cx_mm = " << TomlFloat(c.sigma_cx_mm) << "\n"
      << "sigma_cy_mm = " << TomlFloat(c.sigma_cy_mm) << "\n"
      << "sigma_k1_per_mm2 = " << TomlFloat(c.sigma_k1) << "\n"
      << "sigma_k2_per_mm4 = " << TomlFloat(c.sigma_k2) << "\n"
      << "sigma_alpha_deg = " << TomlFloat(c.sigma_alpha_deg) << "\n"
      << "sigma_beta_deg = " << TomlFloat(c.sigma_beta_deg) << "\n"
      << "sigma_gamma_deg = " << TomlFloat(c.sigma_gamma_deg) << "\n";
  for (const auto& e : c.emitters) {
    out << "\n[[emitter]]\nid = " << TomlId(e.id) << "\n"
        << "x_mm = " << TomlFloat(e.xyz_mm[0]) << "\ny_mm = " << TomlFloat(e.xyz_mm[1]) << "\nz_mm = " << TomlFloat(e.xyz_mm[2])
        << "\nsigma_x_mm = " << TomlFloat(e.sigma_mm[0]) << "\nsigma_y_mm = " << TomlFloat(e.sigma_mm[1])
        << "\nsigma_z_mm = " << TomlFloat(e.sigma_mm[2]) << "\nhalf_power_angle_deg = " << TomlFloat(e.half_power_angle_deg) << "\n";
  }
  for (const auto& w : c.walls) {
    out << "\n[[wall]]\n";
    optics::WriteWallPanel(out, w, optics::WallKeys::kAsKnown);
  }
  out << "\n[fit]\nreprojection_rms_um = " << TomlFloat(c.reprojection_rms_um) << "\nwarnings = [";
  for (size_t i = 0; i < c.warnings.size(); ++i) {
    std::string w;
    for (char ch : c.warnings[i]) w += (ch == '"' || ch == '\\') ? ' ' : ch;
    out << (i ? ", " : "") << "\"" << w << "\"";
  }
  out << "]\n";
  const size_t m = c.covariance_parameters.size();
  if (m > 0 && c.covariance.size() == m * m) {
    out << "\n[covariance]\n# The parameters' joint covariance (file units), row-major over `parameters`.\nparameters = [";
    for (size_t i = 0; i < m; ++i) out << (i ? ", " : "") << "\"" << c.covariance_parameters[i] << "\"";
    out << "]\nmatrix = [\n";
    for (size_t i = 0; i < m; ++i) {
      out << "  [";
      for (size_t j = 0; j < m; ++j) out << (j ? ", " : "") << TomlFloat(c.covariance[i * m + j]);
      out << "],\n";
    }
    out << "]\n";
  }
}

}  // namespace vlp::calib
