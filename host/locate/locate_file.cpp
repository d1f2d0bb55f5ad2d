#include "vlp/locate/locate_file.h"

#include <cmath>
#include <cstdio>
#include <memory>
#include <set>
#include <utility>

#include "vlp/common/number_format.h"
#include "vlp/geometry/angle_units.h"
#include "vlp/locate/impact_noise.h"
#include "vlp/optics/wall_reflection.h"

namespace vlp::locate {
namespace {
using vlp::geometry::kDegreesPerRadian;
}

ReceiverModel ModelFromCalibration(const calib::Calibration& c) {
  ReceiverModel model;
  model.intrinsics = c.intrinsics;
  model.misalignment = c.misalignment;
  model.impact_sigma_mm = c.impact_sigma_mm;
  const size_t m = c.covariance_parameters.size();
  if (m > 0 && c.covariance.size() == m * m) {
    using Parameter = CalibrationUncertainty::Parameter;
    auto u = std::make_shared<CalibrationUncertainty>();
    std::vector<double> scale;  // file unit -> model unit
    for (const std::string& name : c.covariance_parameters) {
      static const std::pair<const char*, Parameter> kReceiver[] = {
          {"f_mm", Parameter::kF},         {"cx_mm", Parameter::kCx},       {"cy_mm", Parameter::kCy},
          {"k1_per_mm2", Parameter::kK1},  {"k2_per_mm4", Parameter::kK2},  {"alpha_deg", Parameter::kAlpha},
          {"beta_deg", Parameter::kBeta},  {"gamma_deg", Parameter::kGamma}};
      Parameter kind = Parameter::kEmitterCoordinate;
      for (const auto& [key, p] : kReceiver)
        if (name == key) kind = p;
      u->parameter.push_back(kind);
      scale.push_back(kind == Parameter::kAlpha || kind == Parameter::kBeta || kind == Parameter::kGamma
                          ? 1.0 / kDegreesPerRadian
                          : 1.0);
    }
    u->covariance.resize(static_cast<int>(m), static_cast<int>(m));
    for (size_t i = 0; i < m; ++i)
      for (size_t j = 0; j < m; ++j) u->covariance(i, j) = c.covariance[i * m + j] * scale[i] * scale[j];
    model.calibration = std::move(u);
  }
  return model;
}

namespace {
// The rows of the calibration's covariance for an emitter's x, y, z (-1: not estimated).
void CalibratedCoordinates(const calib::Calibration& c, const std::string& id, int out[3]) {
  const char* const kAxis[3] = {".x_mm", ".y_mm", ".z_mm"};
  for (int d = 0; d < 3; ++d) {
    out[d] = -1;
    for (size_t k = 0; k < c.covariance_parameters.size(); ++k) {
      const std::string& name = c.covariance_parameters[k];
      if (name == "emitter." + id + kAxis[d] || (d == 2 && name == "emitters.z_mm")) out[d] = static_cast<int>(k);
    }
  }
}
// The walls' shift of each impact point (calib.toml [[wall]]), predicted at
// the fix's pose and removed, then the fix solved again: the shift varies
// slowly with the pose, so three passes settle it (tests/host/locate/
// walls_test.cpp: within 10 um). Each impact's covariance gains the shift's
// own uncertainty (the walls' reflectance_sigma). Without a pose (no fix)
// nothing is removed. `optics`: the model's lens and the PSD's size.
void RemoveWallShifts(const calib::Calibration& calibration, const ReceiverModel& model,
                      const optics::Optics& optics, const LocateOptions& options,
                      const std::vector<const calib::EmitterPosition*>& emitters,
                      std::vector<EmitterObservation>* obs) {
  const std::vector<EmitterObservation> measured = *obs;
  for (int pass = 0; pass < 3; ++pass) {
    const Fix fix = Locate(model, *obs, options);
    if (!fix.ok) return;
    for (size_t i = 0; i < obs->size(); ++i) {
      const calib::EmitterPosition& e = *emitters[i];
      const optics::LambertianSource source{{e.xyz_mm[0], e.xyz_mm[1], e.xyz_mm[2]}, {0, 0, -1}, e.half_power_angle_deg};
      const optics::ReflectionShift shift = optics::WallShift(source, optics, fix.pose, calibration.walls);
      EmitterObservation& o = (*obs)[i];
      o = measured[i];
      if (!shift.valid) continue;
      o.x_mm -= shift.dx_mm;
      o.y_mm -= shift.dy_mm;
      double* c = o.covariance_mm2;
      if (c[0] == 0 && c[1] == 0 && c[2] == 0) c[0] = c[2] = model.impact_sigma_mm * model.impact_sigma_mm;
      c[0] += shift.sigma_xx_mm2;
      c[1] += shift.sigma_xy_mm2;
      c[2] += shift.sigma_yy_mm2;
    }
  }
}

}  // namespace

std::vector<WindowFix> LocateWindows(const calib::Calibration& calibration,
                                     const std::vector<ImpactWindow>& windows, const LocateOptions& options,
                                     std::vector<std::string>* notes) {
  const ReceiverModel model = ModelFromCalibration(calibration);
  std::set<std::string> unknown, beyond;
  // The wall model needs the PSD's size (where the spots land, eqs. 1-2):
  // the calibration's, else --psd-length-mm.
  optics::Optics wall_optics{model.intrinsics, model.misalignment, calibration.psd_length_x_mm,
                             calibration.psd_length_y_mm};
  if (!calibration.HasPsdLength()) {
    wall_optics.psd_length_x_mm = options.psd_length_x_mm;
    wall_optics.psd_length_y_mm = options.psd_length_y_mm;
  }
  const bool can_model_walls = std::isfinite(wall_optics.psd_length_x_mm) && std::isfinite(wall_optics.psd_length_y_mm);
  if (!calibration.walls.empty() && !can_model_walls)
    notes->push_back("the calibration's walls are not modelled: neither it nor --psd-length-mm gives the PSD's size");
  std::vector<WindowFix> fixes;
  fixes.reserve(windows.size());
  uint32_t n_eff_samples = 0;
  double n_eff = 0;
  for (const auto& w : windows) {
    if (w.window_samples != n_eff_samples) {
      n_eff_samples = w.window_samples;
      n_eff = EffectiveSamples(w.window_samples, options.window_taper_permille);
    }
    std::vector<EmitterObservation> obs;
    std::vector<const calib::EmitterPosition*> emitters;
    std::vector<std::string> ids;
    std::vector<uint16_t> used;
    WindowFix fix;
    fix.window = w.window;
    fix.t_s = static_cast<double>(w.t_ns) / 1e9;
    std::string off_detail;
    for (const auto& row : w.rows) {
      if (row.flags != 0) continue;
      const std::string id = std::to_string(row.emitter);  // calib.toml names emitters by their id's text
      const calib::EmitterPosition* e = calibration.FindEmitter(id);
      if (e == nullptr) {
        unknown.insert(id);
        continue;
      }
      // Divisions, not * 1e-6: the double nearest the printed decimal, as a
      // reader of the CSV text (strtod) gets it.
      const double x_mm = row.x_nm / 1e6, y_mm = row.y_nm / 1e6;
      if (std::abs(x_mm) > options.psd_length_x_mm / 2 || std::abs(y_mm) > options.psd_length_y_mm / 2) {
        fix.off_psd.push_back(row.emitter);
        char text[96];
        std::snprintf(text, sizeof text, "emitter %s off the PSD (x %.3f mm y %.3f mm)", id.c_str(), x_mm, y_mm);
        off_detail += (off_detail.empty() ? "" : "; ") + std::string(text);
        continue;
      }
      if (!(geometry::IncidenceAngle(model.intrinsics, x_mm, y_mm) <= options.max_incidence_rad)) {
        beyond.insert(id);
        continue;
      }
      EmitterObservation o{{e->xyz_mm[0], e->xyz_mm[1], e->xyz_mm[2]}, x_mm, y_mm, 0, 0};
      CalibratedCoordinates(calibration, id, o.calibrated);
      Eigen::Matrix2d c;
      if (RowImpactCovariance(row, options.psd_length_x_mm, options.psd_length_y_mm, n_eff, &c)) {
        o.covariance_mm2[0] = c(0, 0);
        o.covariance_mm2[1] = c(0, 1);
        o.covariance_mm2[2] = c(1, 1);
      }
      obs.push_back(o);
      emitters.push_back(e);
      ids.push_back(id);
      used.push_back(row.emitter);
    }
    if (!calibration.walls.empty() && can_model_walls) RemoveWallShifts(calibration, model, wall_optics, options, emitters, &obs);
    CheckedFix checked = LocateChecked(model, obs, ids, options);
    fix.fix = std::move(checked.fix);
    fix.verdict = checked.verdict;
    for (size_t i : checked.excluded) fix.excluded.push_back(used[i]);
    if (fix.verdict == Verdict::kOk && !fix.off_psd.empty()) fix.verdict = Verdict::kExcluded;
    fix.detail = off_detail;
    if (!checked.detail.empty()) fix.detail += (fix.detail.empty() ? "" : "; ") + checked.detail;
    fixes.push_back(std::move(fix));
  }
  for (const auto& id : unknown) notes->push_back("emitter '" + id + "' is not in the calibration; its rows are ignored");
  for (const auto& id : beyond) {
    char limit[32];
    std::snprintf(limit, sizeof limit, "%.2f", options.max_incidence_rad * kDegreesPerRadian);
    notes->push_back("emitter '" + id + "': rows beyond the " + limit + " deg threshold angle are not used");
  }
  return fixes;
}

std::string FixStatus(const WindowFix& f) {
  switch (f.verdict) {
    case Verdict::kOk:
      return "ok";
    case Verdict::kExcluded: {
      std::string excluded;
      for (const auto* ids : {&f.off_psd, &f.excluded})
        for (const uint16_t id : *ids) excluded += (excluded.empty() ? "excluded:" : "+") + std::to_string(id);
      return excluded;
    }
    case Verdict::kInconsistent:
      return "inconsistent";
    case Verdict::kNoFix:
      break;
  }
  return "no_fix";
}

std::string WhyNotLocated(const WindowFix& f) {
  if (f.verdict == Verdict::kNoFix) return f.detail.empty() ? f.fix.error : f.detail;
  return FixStatus(f) + (f.detail.empty() ? "" : ": " + f.detail);
}

namespace {

// A pose value, or NaN (an empty field) for a window without a pose.
template <class F>
double Pose(const WindowFix& f, F value) {
  return f.has_pose() ? value(f) : NAN;
}

}  // namespace

const std::vector<FixColumn>& FixColumns() {
  using F = WindowFix;
  static const std::vector<FixColumn> columns = {
      {"window", "", "%.0f", [](const F& f) { return double(f.window); }, "window number (the impact rows' window)"},
      {"t_s", "s", "%.6f", [](const F& f) { return f.t_s; }, "window start"},
      {"x_mm", "mm", "%.4f", [](const F& f) { return Pose(f, [](const F& g) { return g.fix.pose.x_mm; }); },
       "lens position x, site frame (with --frames: the body, output frame)"},
      {"y_mm", "mm", "%.4f", [](const F& f) { return Pose(f, [](const F& g) { return g.fix.pose.y_mm; }); },
       "lens position y"},
      {"z_mm", "mm", "%.4f", [](const F& f) { return Pose(f, [](const F& g) { return g.fix.pose.z_mm; }); },
       "lens position z (given or computed height)"},
      {"yaw_deg", "deg", "%.5f",
       [](const F& f) { return Pose(f, [](const F& g) { return g.fix.pose.yaw_rad * kDegreesPerRadian; }); }, "yaw"},
      {"roll_deg", "deg", "%.5f",
       [](const F& f) { return Pose(f, [](const F& g) { return g.fix.pose.roll_rad * kDegreesPerRadian; }); },
       "roll (0 unless a full pose was solved)"},
      {"pitch_deg", "deg", "%.5f",
       [](const F& f) { return Pose(f, [](const F& g) { return g.fix.pose.pitch_rad * kDegreesPerRadian; }); },
       "pitch (0 unless a full pose was solved)"},
      {"emitters_used", "", "%.0f", [](const F& f) { return double(f.fix.emitters_used); },
       "impact points used (unflagged, calibrated, within the threshold angle, on the PSD, not excluded)"},
      {"residual_um", "um", "%.4f", [](const F& f) { return Pose(f, [](const F& g) { return g.fix.residual_um; }); },
       "RMS reprojection residual (undistorted plane)"},
      {"sigma_x_mm", "mm", "%.4f",
       [](const F& f) { return Pose(f, [](const F& g) { return std::sqrt(g.fix.covariance(0, 0)); }); },
       "1-sigma of x, from each impact's noise and the calibration's covariance"},
      {"sigma_y_mm", "mm", "%.4f",
       [](const F& f) { return Pose(f, [](const F& g) { return std::sqrt(g.fix.covariance(1, 1)); }); },
       "1-sigma of y"},
      {"sigma_z_mm", "mm", "%.4f",
       [](const F& f) { return Pose(f, [](const F& g) { return std::sqrt(g.fix.covariance(2, 2)); }); },
       "1-sigma of z (0 if held fixed)"},
      {"sigma_yaw_deg", "deg", "%.5f",
       [](const F& f) {
         return Pose(f, [](const F& g) { return std::sqrt(g.fix.covariance(3, 3)) * kDegreesPerRadian; });
       },
       "1-sigma of yaw (0 if held fixed)"},
      {"status", "", nullptr, nullptr,
       "ok; excluded:ID[+ID] (the fix without those emitters: impact off the PSD, or removed by the chi2 test); "
       "inconsistent (the chi2 test fails and no single emitter explains it); no_fix",
       [](const F& f) { return FixStatus(f); }},
      {"quality", "", "%.0f", [](const F& f) { return double(f.located() ? f.fix.quality : 0); },
       "0..100: round(100 C G) from the chi2 p-value and the HDOP (docs/geometry.md), at least 1; 0 unless ok or excluded"},
      {"detail", "", nullptr, nullptr, "why, when the status is not a plain ok (commas written as ';')",
       [](const F& f) { return f.detail; }},
  };
  return columns;
}

std::string FixesCsvHeader() {
  std::string header;
  for (const FixColumn& c : FixColumns()) header += (header.empty() ? "" : ",") + std::string(c.name);
  return header + "\n";
}

std::string FixCsvLine(const WindowFix& f) {
  std::string line;
  char field[64];
  for (const FixColumn& c : FixColumns()) {
    if (!line.empty()) line += ',';
    if (c.printf_format == nullptr) {
      for (char ch : c.text(f)) line += ch == ',' || ch == '\n' ? ';' : ch;
      continue;
    }
    const double v = c.value(f);
    if (std::isnan(v)) continue;  // no value: an empty field, never "nan"
    std::snprintf(field, sizeof field, c.printf_format, v);
    line += WithoutNegativeZeros(field);
  }
  return line + "\n";
}

void WriteFixesCsv(std::ostream& out, const std::vector<WindowFix>& fixes) {
  out << FixesCsvHeader();
  for (const auto& f : fixes) out << FixCsvLine(f);
}

}  // namespace vlp::locate
