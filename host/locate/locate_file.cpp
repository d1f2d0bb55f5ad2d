#include "vlp/locate/locate_file.h"

#include <cmath>
#include <cstdio>
#include <set>

namespace vlp::locate {
namespace {
constexpr double kDegPerRad = 57.295779513082320876798;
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
    for (const auto& row : w.rows) {
      if (row.flags != 0 || !std::isfinite(row.x_mm) || !std::isfinite(row.y_mm)) continue;
      const calib::EmitterPosition* e = calibration.FindEmitter(row.emitter);
      if (e == nullptr) {
        unknown.insert(row.emitter);
        continue;
      }
      if (!(geometry::IncidenceAngle(model.intrinsics, row.x_mm, row.y_mm) <= options.max_incidence_rad)) {
        beyond.insert(row.emitter);
        continue;
      }
      obs.push_back({{e->xyz_mm[0], e->xyz_mm[1], e->xyz_mm[2]}, row.x_mm, row.y_mm, 0, 0});
    }
    fixes.push_back({w.window, w.t_s, Locate(model, obs, options)});
  }
  for (const auto& id : unknown) notes->push_back("emitter '" + id + "' is not in the calibration; its rows are ignored");
  for (const auto& id : beyond) {
    char limit[32];
    std::snprintf(limit, sizeof limit, "%.2f", options.max_incidence_rad * kDegPerRad);
    notes->push_back("emitter '" + id + "': rows beyond the " + limit + " deg threshold angle are not used");
  }
  return fixes;
}

void WriteFixesCsv(std::ostream& out, const std::vector<WindowFix>& fixes) {
  out << "window,t_s,x_mm,y_mm,z_mm,yaw_deg,roll_deg,pitch_deg,emitters_used,residual_um,"
         "sigma_x_mm,sigma_y_mm,sigma_z_mm,sigma_yaw_deg,status\n";
  char line[512];
  for (const auto& f : fixes) {
    const auto& p = f.fix.pose;
    const auto& c = f.fix.covariance;
    std::snprintf(line, sizeof line, "%ld,%.6f,%.4f,%.4f,%.4f,%.5f,%.5f,%.5f,%d,%.4f,%.4f,%.4f,%.4f,%.5f,", f.window,
                  f.t_s, p.x_mm, p.y_mm, p.z_mm, p.yaw_rad * kDegPerRad, p.roll_rad * kDegPerRad,
                  p.pitch_rad * kDegPerRad, f.fix.emitters_used, f.fix.ok ? f.fix.residual_um : NAN,
                  std::sqrt(c(0, 0)), std::sqrt(c(1, 1)), std::sqrt(c(2, 2)), std::sqrt(c(3, 3)) * kDegPerRad);
    out << line;
    if (f.fix.ok) {
      out << "ok\n";
    } else {
      std::string why;
      for (char ch : f.fix.error) why += ch == ',' ? ';' : ch;
      out << why << "\n";
    }
  }
}

}  // namespace vlp::locate
