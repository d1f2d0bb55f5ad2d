#include "vlp/locate/locate_file.h"

#include <cmath>
#include <cstdio>
#include <set>

#include "vlp/common/number_format.h"
#include "vlp/geometry/angle_units.h"

namespace vlp::locate {
namespace {
using vlp::geometry::kDegreesPerRadian;
}

ReceiverModel ModelFromCalibration(const calib::Calibration& c) {
  ReceiverModel model;
  model.intrinsics = c.intrinsics;
  model.misalignment = c.misalignment;
  model.impact_sigma_mm = c.impact_sigma_mm;
  return model;
}

std::vector<WindowFix> LocateWindows(const calib::Calibration& calibration,
                                     const std::vector<ImpactWindow>& windows, const LocateOptions& options,
                                     std::vector<std::string>* notes) {
  const ReceiverModel model = ModelFromCalibration(calibration);
  std::set<std::string> unknown, beyond;
  std::vector<WindowFix> fixes;
  fixes.reserve(windows.size());
  for (const auto& w : windows) {
    std::vector<EmitterObservation> obs;
    std::vector<uint16_t> off_psd;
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
        off_psd.push_back(row.emitter);
        continue;
      }
      if (!(geometry::IncidenceAngle(model.intrinsics, x_mm, y_mm) <= options.max_incidence_rad)) {
        beyond.insert(id);
        continue;
      }
      obs.push_back({{e->xyz_mm[0], e->xyz_mm[1], e->xyz_mm[2]}, x_mm, y_mm, 0, 0});
    }
    fixes.push_back({w.window, static_cast<double>(w.t_ns) / 1e9, Locate(model, obs, options), off_psd});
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
  std::string excluded;
  for (const uint16_t id : f.off_psd) excluded += (excluded.empty() ? "excluded:" : "+") + std::to_string(id);
  if (f.fix.ok) return excluded.empty() ? "ok" : excluded;
  return excluded.empty() ? f.fix.error : f.fix.error + " (" + excluded + " off the PSD)";
}

const std::vector<FixColumn>& FixColumns() {
  using F = WindowFix;
  static const std::vector<FixColumn> columns = {
      {"window", "", "%.0f", [](const F& f) { return double(f.window); }, "window number (the impact rows' window)"},
      {"t_s", "s", "%.6f", [](const F& f) { return f.t_s; }, "window start"},
      {"x_mm", "mm", "%.4f", [](const F& f) { return f.fix.pose.x_mm; }, "lens position x, site frame"},
      {"y_mm", "mm", "%.4f", [](const F& f) { return f.fix.pose.y_mm; }, "lens position y"},
      {"z_mm", "mm", "%.4f", [](const F& f) { return f.fix.pose.z_mm; }, "lens position z (given or computed height)"},
      {"yaw_deg", "deg", "%.5f", [](const F& f) { return f.fix.pose.yaw_rad * kDegreesPerRadian; }, "yaw"},
      {"roll_deg", "deg", "%.5f", [](const F& f) { return f.fix.pose.roll_rad * kDegreesPerRadian; },
       "roll (0 unless a full pose was solved)"},
      {"pitch_deg", "deg", "%.5f", [](const F& f) { return f.fix.pose.pitch_rad * kDegreesPerRadian; },
       "pitch (0 unless a full pose was solved)"},
      {"emitters_used", "", "%.0f", [](const F& f) { return double(f.fix.emitters_used); },
       "impact points used (unflagged, calibrated, within the threshold angle, on the PSD)"},
      {"residual_um", "um", "%.4f", [](const F& f) { return f.fix.ok ? f.fix.residual_um : NAN; },
       "RMS reprojection residual; nan without a fix"},
      {"sigma_x_mm", "mm", "%.4f", [](const F& f) { return std::sqrt(f.fix.covariance(0, 0)); }, "1-sigma of x"},
      {"sigma_y_mm", "mm", "%.4f", [](const F& f) { return std::sqrt(f.fix.covariance(1, 1)); }, "1-sigma of y"},
      {"sigma_z_mm", "mm", "%.4f", [](const F& f) { return std::sqrt(f.fix.covariance(2, 2)); },
       "1-sigma of z (0 if held fixed)"},
      {"sigma_yaw_deg", "deg", "%.5f", [](const F& f) { return std::sqrt(f.fix.covariance(3, 3)) * kDegreesPerRadian; },
       "1-sigma of yaw (0 if held fixed)"},
      {"status", "", nullptr, nullptr, "ok; excluded:ID[+ID] (fix without those emitters: impact off the PSD); or why there is no fix (commas written as ';')"},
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
      for (char ch : FixStatus(f)) line += ch == ',' ? ';' : ch;
      continue;
    }
    std::snprintf(field, sizeof field, c.printf_format, c.value(f));
    line += WithoutNegativeZeros(field);
  }
  return line + "\n";
}

void WriteFixesCsv(std::ostream& out, const std::vector<WindowFix>& fixes) {
  out << FixesCsvHeader();
  for (const auto& f : fixes) out << FixCsvLine(f);
}

}  // namespace vlp::locate
